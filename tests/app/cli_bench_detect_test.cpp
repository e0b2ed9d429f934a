// `stria bench detect`: usage, help and the JSON keys scripts read.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace stria {
namespace {

using test::runStria;

TEST(CliBenchDetect, JsonKeysAndBothDetectorsFindTheBoards) {
  auto r = runStria("bench detect --images 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"images", "seconds_per_image", "reference_seconds_per_image", "ratio",
                        "found", "reference_found", "rms_px", "reference_rms_px", "method"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["images"], 2);
  EXPECT_EQ(j["found"], 2);
  EXPECT_EQ(j["reference_found"], 2);
  EXPECT_EQ(j["method"], "classic");
  EXPECT_GT(j["seconds_per_image"].get<double>(), 0);
  EXPECT_GT(j["reference_seconds_per_image"].get<double>(), 0);
  EXPECT_NEAR(j["ratio"].get<double>(),
              j["seconds_per_image"].get<double>() / j["reference_seconds_per_image"].get<double>(),
              1e-9);
  EXPECT_LT(j["rms_px"].get<double>(), 0.1);
  // Text output names both detectors.
  r = runStria("bench detect --images 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("OpenCV classic"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ratio"), std::string::npos) << r.out;
}

TEST(CliBenchDetect, HelpAndBadUsage) {
  auto r = runStria("--help");
  EXPECT_NE(r.out.find("bench detect"), std::string::npos);
  r = runStria("bench detect --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("reference_seconds_per_image"), std::string::npos);
  r = runStria("bench detect --images 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("images"), std::string::npos) << r.err;
  r = runStria("bench detect --bogus");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace stria
