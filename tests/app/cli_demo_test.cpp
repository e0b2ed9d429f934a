// `stria demo --json` with the positioning experiments: the keys scripts read.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace stria {
namespace {

using test::runStria;

TEST(CliDemo, PositioningJsonKeys) {
  test::TempDir tmp;
  // A small run (few views, a short galvo set, no full-field scan): only the report's shape is
  // under test here; positioning_accuracy_test.cpp checks the figures on the full demo.
  const auto r = runStria(
      "demo --views 8 --galvo-poses 2 --galvo-voltages 5 --handeye-poses 8 "
      "--scan-steps 0 --no-loo --json --work '" +
      (tmp / "d").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"multi_position", "multi_angle", "touch_error_mm", "summary", "handeye"})
    EXPECT_TRUE(j.contains(k)) << k;
  ASSERT_EQ(j["multi_position"].size(), 6u);
  ASSERT_EQ(j["multi_angle"].size(), 6u);
  for (const auto& c : j["multi_position"]) EXPECT_TRUE(c.contains("error_mm")) << c.dump();
  EXPECT_TRUE(j["summary"].contains("max_error_mm"));
  EXPECT_TRUE(j["summary"].contains("mean_error_mm"));
  EXPECT_TRUE(j["handeye"]["methods"].contains("refined"));
  // Issue 17: every case with the error the calibration predicts, the summary with the ratio.
  // Known gap (open in issue 17): some cases get no figure ("no laser plane of the galvo model
  // passes through the target"); such a case must say why, and the summary counts only the
  // cases with a figure.
  int predicted = 0;
  for (const char* list : {"multi_position", "multi_angle"})
    for (const auto& c : j[list]) {
      ASSERT_TRUE(c.contains("predicted_error_mm")) << c.dump();
      EXPECT_TRUE(c.contains("predicted_error_largest")) << c.dump();
      if (c["predicted_error_mm"].is_number()) {
        EXPECT_GT(c["predicted_error_mm"].get<double>(), 0);
        ++predicted;
      } else {
        EXPECT_FALSE(c.value("predicted_error_reason", std::string()).empty()) << c.dump();
      }
    }
  EXPECT_GE(predicted, 6);
  ASSERT_TRUE(j["summary"].contains("prediction_ratio"));
  EXPECT_GT(j["summary"]["prediction_ratio"].get<double>(), 0);
  EXPECT_EQ(j["summary"]["predicted_cases"].get<int>(), predicted);

  const auto bad =
      runStria("demo --no-positioning --error-budget --work '" + (tmp / "e").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--error-budget"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace stria
