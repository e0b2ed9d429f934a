// `stria bench render`: usage, help and the JSON keys scripts read (not the speed).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace stria {
namespace {

using test::runStria;

TEST(CliBenchRender, JsonKeysAndSaneValues) {
  auto r = runStria("bench render --frames 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"fps", "board_fps", "fps_1_thread", "limit_fps", "ratio", "width", "height",
                        "threads", "frames", "rig"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["width"], 1280);
  EXPECT_EQ(j["height"], 1024);
  EXPECT_EQ(j["threads"], 2);
  EXPECT_EQ(j["frames"], 1);
  EXPECT_EQ(j["rig"], "paper");
  for (const char* k : {"fps", "board_fps", "fps_1_thread", "limit_fps"}) {
    EXPECT_GT(j[k].get<double>(), 0) << k;
    EXPECT_LT(j[k].get<double>(), 1e5) << k;
  }
  // The floor does less than the frame; the board alone less than board, table and prism.
  EXPECT_GT(j["limit_fps"].get<double>(), j["fps"].get<double>());
  EXPECT_NEAR(j["ratio"].get<double>(), j["fps"].get<double>() / j["limit_fps"].get<double>(),
              1e-9);
  // Text output names the measurements.
  r = runStria("bench render --frames 1 --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("floor"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 thread"), std::string::npos) << r.out;
}

TEST(CliBenchRender, HelpAndBadUsage) {
  auto r = runStria("--help");
  EXPECT_NE(r.out.find("bench render"), std::string::npos);
  r = runStria("bench render --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("limit_fps"), std::string::npos);
  r = runStria("bench render --frames 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("frames"), std::string::npos) << r.err;
  r = runStria("bench render --threads 0");
  EXPECT_EQ(r.exit_code, 2);
  r = runStria("bench render --bogus");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace stria
