// `stria calibrate handeye --pairs` on pose files as people write them: the JSON keys and the log
// lines on stderr for a rounded file, a file in metres that says mm, and a likely mistake.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "support/test_support.h"
#include "tests/handeye/handeye_synth.h"

namespace stria {
namespace {

using test::runStria;
namespace fs = std::filesystem;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

std::string row(const Pose& T, double scale) {
  auto m = toRowMajor(T);
  for (int r = 0; r < 3; ++r) m[r * 4 + 3] *= scale;
  std::string s = "[";
  for (int k = 0; k < 16; ++k) {
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.6g", m[k]);
    s += std::string(k ? ", " : "") + buf;
  }
  return s + "]";
}

// 15 stations of a synthetic eye-to-hand rig, 6 significant digits; the camera poses inverted
// and / or every translation scaled when asked.
void writePairs(const fs::path& path, bool invert_camera, double scale, int wrong_pose = -1) {
  std::mt19937 rng(12);
  const auto rig = handeye::test::opencvRig(rng, 15);
  std::ofstream out(path);
  out << "units: mm\nsetup: eye-to-hand\npairs:\n";
  for (size_t k = 0; k < rig.A.size(); ++k) {
    Pose B = handeye::test::addNoise(rng, rig.B[k], 1e-4, 0.05);
    // A robot pose off by 6 mm, as a stale or mistyped line would be.
    if (static_cast<int>(k) == wrong_pose) B.translation() += Eigen::Vector3d(0, 6, 0);
    Pose A = handeye::test::addNoise(rng, rig.A[k], 1e-4, 0.05);
    if (invert_camera) A = A.inverse();
    out << "  - {T_base_flange: " << row(B, scale) << ", T_cam_board: " << row(A, scale) << "}\n";
  }
}

TEST(CliPoseFiles, CorrectionsUnitWarningAndLikelyMistakeInJsonAndOnStderr) {
  test::TempDir tmp;
  writePairs(tmp / "rounded.yaml", false, 1);
  auto r = runStria("calibrate handeye --pairs " + q(tmp / "rounded.yaml") + " --out " +
                    q(tmp / "c.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("rotation_corrections_max")) << j.dump();
  EXPECT_GT(j["rotation_corrections_max"].get<double>(), 0.0);
  EXPECT_LT(j["rotation_corrections_max"].get<double>(), 1e-5);
  EXPECT_FALSE(j.contains("unit_warning"));
  EXPECT_FALSE(j.contains("likely_mistake"));
  EXPECT_NE(r.err.find("re-orthonormalized"), std::string::npos) << r.err;

  writePairs(tmp / "metres.yaml", false, 0.001);
  r = runStria("calibrate handeye --pairs " + q(tmp / "metres.yaml") + " --out " +
               q(tmp / "c.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("unit_warning")) << j.dump();
  EXPECT_NE(j["unit_warning"].get<std::string>().find("look like metres"), std::string::npos);
  EXPECT_NE(r.err.find("look like metres"), std::string::npos) << r.err;

  writePairs(tmp / "inverted.yaml", true, 1);
  r = runStria("calibrate handeye --pairs " + q(tmp / "inverted.yaml") + " --out " +
               q(tmp / "c.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("likely_mistake")) << j.dump();
  EXPECT_EQ(j["likely_mistake"]["name"], "camera-poses-inverted");
  EXPECT_GT(j["likely_mistake"]["residual_before_mm"].get<double>(),
            5 * j["likely_mistake"]["residual_after_mm"].get<double>());
  EXPECT_TRUE(j["likely_mistake"].contains("also_fits"));
  EXPECT_NE(r.err.find("camera poses look inverted"), std::string::npos) << r.err;
}

// --cross-validate: each station predicted from the others; the one wrong pose is named, in the
// JSON and as a warning.
TEST(CliPoseFiles, CrossValidationNamesTheWrongPose) {
  test::TempDir tmp;
  writePairs(tmp / "one_wrong.yaml", false, 1, 9);
  auto r = runStria("calibrate handeye --pairs " + q(tmp / "one_wrong.yaml") + " --out " +
                    q(tmp / "c.yaml") + " --cross-validate --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("cross_validation")) << j.dump();
  const auto& cv = j["cross_validation"];
  EXPECT_EQ(cv["outlier_poses"], nlohmann::json::array({"pair_009"})) << cv.dump();
  ASSERT_EQ(cv["per_pose"].size(), 15u);
  EXPECT_GT(cv["per_pose"][9]["trans_mm"].get<double>(), 3.0);
  EXPECT_FALSE(cv.contains("rms_px"));  // pairs: no images
  for (const char* key : {"trans_mm", "rot_deg", "X_std_mm", "X_std_deg", "Y_std_mm", "Y_std_deg"})
    EXPECT_TRUE(cv.contains(key)) << key;
  r = runStria("calibrate handeye --pairs " + q(tmp / "one_wrong.yaml") + " --out " +
               q(tmp / "c2.yaml") + " --cross-validate");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("do not predict"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pair_009"), std::string::npos) << r.out;
  // Without the flag: no cross_validation key.
  r = runStria("calibrate handeye --pairs " + q(tmp / "one_wrong.yaml") + " --out " +
               q(tmp / "c3.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(r.out).contains("cross_validation"));
}

}  // namespace
}  // namespace stria
