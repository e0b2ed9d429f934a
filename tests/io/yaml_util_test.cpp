#include "core/io/yaml_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

#include "core/io/atomic_write.h"
#include "io/io_test_util.h"
#include "support/test_support.h"

namespace stria {
namespace {

using test::contains;
using test::errorOf;

TEST(FormatReal, ExactShortAndAlwaysReal) {
  EXPECT_EQ(formatReal(0.1), "0.1");
  EXPECT_EQ(formatReal(500), "500.0");
  EXPECT_EQ(formatReal(0), "0.0");
  EXPECT_EQ(formatReal(-0.0), "-0.0");
  EXPECT_EQ(formatReal(1e300), "1e+300");
  EXPECT_EQ(formatReal(std::nan("")), ".nan");
  EXPECT_EQ(formatReal(-HUGE_VAL), "-.inf");
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string s = formatReal(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
    EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s;
  }
  for (double v : {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
                   std::nextafter(1.0, 2.0), 0.1 + 0.2, 12345678901.0})
    EXPECT_EQ(std::strtod(formatReal(v).c_str(), nullptr), v);
}

TEST(YamlMap, ErrorsNameFileAndKeyPath) {
  test::TempDir dir("io");
  const auto path = dir / "m.yml";
  test::writeText(path,
                  "top: 1\nsec:\n  i: 2.5\n  s: 3\n  r: .nan\n  q: [1, x]\n  big: 1e3\n"
                  "  m: !!opencv-matrix\n    rows: 1\n    cols: 2\n    dt: d\n    data: [1, 2]\n");
  cv::FileStorage fs = openYamlForRead(path);
  const YamlMap top(fs.root(), path);
  EXPECT_EQ(top.getInt("top"), 1);
  const YamlMap sec = top.getMap("sec");
  EXPECT_EQ(sec.getInt("big"), 1000);  // an integral real is an integer
  auto check = [&](const std::function<void()>& f, const std::string& key) {
    const std::string msg = errorOf(f);
    EXPECT_TRUE(contains(msg, "m.yml") && contains(msg, "'" + key + "'")) << msg;
  };
  check([&] { sec.getInt("i"); }, "sec.i");
  check([&] { sec.getReal("s2"); }, "sec.s2");
  check([&] { sec.getString("s"); }, "sec.s");
  check([&] { sec.getReal("r"); }, "sec.r");
  check([&] { sec.getReals("q"); }, "sec.q[1]");
  check([&] { sec.getReals("q", 3); }, "sec.q[1]");
  check([&] { sec.getMatrix("m", 2, 1); }, "sec.m");
  check([&] { sec.getMatrix("i", 1, 2); }, "sec.i");
  check([&] { top.getMap("top"); }, "top");
  EXPECT_EQ(sec.getMatrix("m", 1, 2).at<double>(0, 1), 2.0);
  EXPECT_EQ(sec.getString("absent", "dflt"), "dflt");
  EXPECT_TRUE(contains(errorOf([&] { sec.getReal("r"); }), "finite"));
}

TEST(WriteYamlString, RoundTripsAwkwardText) {
  test::TempDir dir("io");
  const std::vector<std::string> texts = {"[x]",  "{a}", "chessboard:9x6:25", "a # b", "123",
                                          "true", "",    "x\"y\\z",           " lead", "ü"};
  writeYamlAtomic(dir / "s.yml", [&](cv::FileStorage& fs) {
    for (std::size_t i = 0; i < texts.size(); ++i)
      writeYamlString(fs, "k" + std::to_string(i), texts[i]);
  });
  cv::FileStorage fs = openYamlForRead(dir / "s.yml");
  const YamlMap top(fs.root(), dir / "s.yml");
  for (std::size_t i = 0; i < texts.size(); ++i)
    EXPECT_EQ(top.getString("k" + std::to_string(i)), texts[i]);
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  EXPECT_THROW(writeYamlString(out, "k", "trailing "), std::invalid_argument);
  EXPECT_THROW(writeYamlString(out, "k", "'quoted'"), std::invalid_argument);
}

}  // namespace
}  // namespace stria
