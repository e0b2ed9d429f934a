// The hand-eye issue's commands as a user chains them: simulate -> calibrate camera, galvo,
// handeye -> scan in base -> locate -> move, with the exit codes and JSON keys scripts rely on.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/test_support.h"

namespace stria {
namespace {

using test::runStria;

void expectKeys(const nlohmann::json& j, std::initializer_list<const char*> keys) {
  for (const char* k : keys) EXPECT_TRUE(j.contains(k)) << k << " missing in " << j.dump();
}

std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

TEST(CliPositioning, CalibrateHandEyeScanLocateMove) {
  test::TempDir tmp;
  const std::string s = q(tmp / "s"), c = q(tmp / "c.yaml");
  auto r = runStria("simulate --out " + s +
                    " --views 12 --galvo-voltages 7 --handeye-poses 12 --scan-steps 240 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["handeye_poses"], 12);
  r = runStria("calibrate camera --board chessboard:11x8:25 --images '" +
               (tmp / "s/camera/*.png").string() + "' --out " + c);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runStria("calibrate galvo --calib " + c + " --session " + s + " --out " + c);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  r = runStria("calibrate handeye --session " + s + " --calib " + c + " --out " + c + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  expectKeys(j, {"X", "Y", "setup", "method", "methods", "std", "inconsistent_pairs",
                 "T_flange_tool", "residuals"});
  EXPECT_EQ(j["X"].size(), 16u);
  EXPECT_EQ(j["Y"].size(), 16u);
  EXPECT_EQ(j["setup"], "eye-to-hand");
  EXPECT_EQ(j["method"], "refined");
  for (const char* m : {"linear", "shah", "li", "refined"}) {
    ASSERT_TRUE(j["methods"].contains(m)) << m;
    expectKeys(j["methods"][m], {"X", "Y", "rot_deg", "trans_mm"});
  }
  expectKeys(j["std"], {"X", "Y", "tool"});
  expectKeys(j["noise"], {"image_px", "robot_rot_deg", "robot_trans_mm"});
  EXPECT_GT(j["noise"]["robot_trans_mm"].get<double>(), 0);
  EXPECT_EQ(j["residuals"].size(), 12u);
  // The pairs route, and bad usage.
  r = runStria("calibrate handeye --pairs " + q(tmp / "s/handeye/pairs.yaml") +
               " --method shah --out " + q(tmp / "p.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["method"], "shah");
  r = runStria("calibrate handeye --pairs " + q(tmp / "s/handeye/pairs.yaml") +
               " --method tsai --out " + q(tmp / "p.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--method"), std::string::npos) << r.err;

  r = runStria("scan --calib " + c + " --session " + s + " --frame base --out " +
               q(tmp / "base.ply"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runStria("locate --calib " + c + " --cloud " + q(tmp / "base.ply") +
               " --target prism --out " + q(tmp / "target.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  expectKeys(j, {"vertex_cam_mm", "vertex_base_mm", "T_base_target", "planes"});
  EXPECT_EQ(j["T_base_target"].size(), 16u);
  ASSERT_EQ(j["planes"].size(), 3u);
  expectKeys(j["planes"][0], {"rms_mm", "inliers"});
  // The rig's prism (60 x 40 x 80 at (760, 20), yaw 25): its apex is 40 mm above the table.
  EXPECT_NEAR(j["vertex_base_mm"][2].get<double>(), 40.0, 1.0);
  // The target's expected error from the calibration's covariances (issue 17).
  ASSERT_TRUE(j["predicted_error_mm"].is_number()) << j.dump();
  EXPECT_GT(j["predicted_error_mm"].get<double>(), 0.001);
  EXPECT_LT(j["predicted_error_mm"].get<double>(), 2.0);
  EXPECT_TRUE(j["predicted_error_largest"].is_string());
  expectKeys(j["predicted_error_contributions"], {"camera", "laser_planes", "handeye"});

  r = runStria("move --calib " + c + " --target " + q(tmp / "target.yaml") +
               " --orientation kuka-abc:0,0,180 --robot virtual --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  expectKeys(j, {"T_base_flange", "flange_pose", "joints_deg", "executed"});
  EXPECT_TRUE(j["executed"].get<bool>());
  EXPECT_EQ(j["joints_deg"].size(), 6u);
  // Tool pointing down 150 mm: the flange is 150 mm above the vertex.
  EXPECT_NEAR(j["T_base_flange"][11].get<double>(), 40.0 + 150.0, 1.5);
  ASSERT_TRUE(j["predicted_error_mm"].is_number()) << j.dump();
  expectKeys(j["predicted_error_contributions"],
             {"camera", "laser_planes", "handeye", "tool", "robot"});
  EXPECT_TRUE(j["predicted_error_largest"].is_string());
  EXPECT_FALSE(j.contains("predicted_error_reason"));
  // A calibration file without the covariances (as written before issue 17): null + the reason.
  {
    std::ifstream in(tmp / "c.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    // Drop the tool section's covariance (the last section; one sequence of 36 numbers).
    const auto at = yaml.rfind("   covariance:");
    ASSERT_NE(at, std::string::npos);
    const auto end = yaml.find(']', at);
    yaml.erase(at, end + 2 - at);
    std::ofstream(tmp / "old.yaml") << yaml;
  }
  r = runStria("move --calib " + q(tmp / "old.yaml") + " --target " + q(tmp / "target.yaml") +
               " --orientation kuka-abc:0,0,180 --dry-run --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["predicted_error_mm"].is_null()) << j.dump();
  EXPECT_TRUE(j["predicted_error_largest"].is_null());
  ASSERT_TRUE(j.contains("predicted_error_reason"));
  EXPECT_NE(j["predicted_error_reason"].get<std::string>().find("tool section has no covariance"),
            std::string::npos)
      << j.dump();
  r = runStria("move --calib " + c +
               " --vertex 3000,0,40 --frame base --orientation "
               "kuka-abc:0,0,180 --dry-run");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot reach"), std::string::npos) << r.err;
  r = runStria("move --calib " + c +
               " --vertex 700,0,40 --frame base --orientation "
               "kuka-abc:0,0,180 --workspace 0,-500,200,1500,500,1500");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("workspace box"), std::string::npos) << r.err;
  r = runStria("move --calib " + c + " --vertex 700,0,40 --orientation rpy:0,0,180");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("kuka-abc"), std::string::npos) << r.err;
  r = runStria("move --calib " + c + " --vertex 700,0 --orientation kuka-abc:0,0,180");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace stria
