// The scanner's commands as scripts use them: exit codes and the JSON keys the issue names.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace stria {
namespace {

using test::runStria;

void expectKeys(const nlohmann::json& j, std::initializer_list<const char*> keys) {
  for (const char* k : keys) EXPECT_TRUE(j.contains(k)) << k << " missing in " << j.dump();
}

TEST(CliScanner, SimulateCalibrateGalvoScanExtract) {
  test::TempDir tmp;
  const std::string s = "'" + (tmp / "s").string() + "'";
  const std::string c = "'" + (tmp / "c.yaml").string() + "'";
  auto r = runStria("simulate --out " + s +
                    " --views 10 --galvo-voltages 6 --handeye-poses 0 --scan-steps 12 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["scan_frames"], 12);
  EXPECT_EQ(j["galvo_images"], 4 * 7);
  r = runStria("calibrate camera --board chessboard:11x8:25 --images '" +
               (tmp / "s/camera/*.png").string() + "' --out " + c + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  r = runStria("calibrate galvo --calib " + c + " --session " + s + " --out " + c + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  expectKeys(j, {"model", "axis_dir", "axis_point_mm", "phi_coeffs", "plane_rms_mm", "rms_mm",
                 "holdout_rms_mm", "comparison", "voltages"});
  EXPECT_EQ(j["model"], "paper");
  EXPECT_EQ(j["axis_dir"].size(), 3u);
  EXPECT_EQ(j["plane_rms_mm"].size(), j["voltages"].size());
  EXPECT_LT(j["rms_mm"].get<double>(), 0.1);
  r = runStria("calibrate galvo --calib " + c + " --session " + s + " --out " + c +
               " --model mirror --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["model"], "mirror");
  r = runStria("calibrate galvo --calib " + c + " --session " + s + " --out " + c +
               " --model cone");
  EXPECT_EQ(r.exit_code, 2);

  r = runStria("scan --calib " + c + " --session " + s + " --out '" + (tmp / "cloud.pcd").string() +
               "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  expectKeys(j, {"points", "valid_points", "frames", "seconds", "frames_per_second"});
  EXPECT_EQ(j["frames"], 12);
  EXPECT_EQ(j["points"].get<int>(), 12 * 1024);
  EXPECT_GT(j["valid_points"].get<int>(), 0);
  r = runStria("scan --calib " + c + " --session " + s + " --out '" + (tmp / "cloud.ply").string() +
               "' --frame base");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("hand-eye"), std::string::npos) << r.err;

  r = runStria("extract-stripe --image '" + (tmp / "s/scan/scan_000/frame_0006.png").string() +
               "' --method steger --direction rows --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  expectKeys(j, {"points", "count"});
  ASSERT_GT(j["count"].get<int>(), 100);
  expectKeys(j["points"][0], {"u", "v", "width", "peak"});
  r = runStria("extract-stripe --image '" + (tmp / "s/scan/scan_000/frame_0006.png").string() +
               "' --method magic");
  EXPECT_EQ(r.exit_code, 2);
  r = runStria("extract-stripe --image /nonexistent.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent.png"), std::string::npos);
}

TEST(CliScanner, BenchJson) {
  auto r = runStria("bench stripe --seconds 0.1 --width 512 --height 384 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  expectKeys(j, {"fps", "reference_fps", "ratio", "limit_fps", "width", "height"});
  EXPECT_EQ(j["width"], 512);
  EXPECT_GT(j["fps"].get<double>(), 0);
  r = runStria("bench scan --frames 20 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  expectKeys(j, {"fps", "width", "height"});
  EXPECT_GT(j["valid_fraction"].get<double>(), 0.9);
}

}  // namespace
}  // namespace stria
