// The foundation's accuracy targets on the virtual rig, from rendered images only.
#include <gtest/gtest.h>

#include <cmath>

#include "core/ops/demo.h"
#include "support/test_support.h"

namespace stria::ops {
namespace {

TEST(DemoAccuracy, CameraOnPaperRigWithDefaultNoise) {
  test::TempDir tmp;
  DemoOptions o;
  o.rig = sim::builtinPaperRig();
  o.camera_views = 20;
  o.seed = 1;
  o.handeye_poses = 0;  // positioning_accuracy_test.cpp runs the rest of the pipeline
  o.work_dir = tmp / "demo";
  const DemoResult r = runDemo(o);
  const CameraAccuracy& a = r.camera;
  std::printf("fx %+.4f%% fy %+.4f%% cx %+.3f px cy %+.3f px rms %.4f px loo %.4f px\n",
              a.fx_error_pct, a.fy_error_pct, a.cx_error_px, a.cy_error_px, a.rms_px, a.loo_rms_px);
  EXPECT_EQ(a.views_used, 20);
  EXPECT_LE(std::abs(a.fx_error_pct), 0.1);
  EXPECT_LE(std::abs(a.fy_error_pct), 0.1);
  EXPECT_LE(std::abs(a.cx_error_px), 0.5);
  EXPECT_LE(std::abs(a.cy_error_px), 0.5);
  EXPECT_LT(a.rms_px, 0.2);
  // The images and the calibration are on disk for a re-solve.
  EXPECT_TRUE(std::filesystem::exists(r.calibration_file));
  EXPECT_TRUE(std::filesystem::exists(r.session_dir / "camera" / "view_019.png"));
  EXPECT_TRUE(std::filesystem::exists(r.session_dir / "camera" / "view_019.yaml"));
}

TEST(DemoAccuracy, SeveralSeedsStayWithinTargets) {
  // One lucky seed proves little: three more, 20 views each.
  for (uint64_t seed : {2, 3, 4}) {
    test::TempDir tmp;
    DemoOptions o;
    o.rig = sim::builtinPaperRig();
    o.seed = seed;
    o.cross_validate = false;
    o.galvo_poses = 0;  // the camera only
    o.handeye_poses = 0;
    o.work_dir = tmp / "demo";
    const CameraAccuracy a = runDemo(o).camera;
    std::printf("seed %llu: fx %+.4f%% cx %+.3f cy %+.3f px\n",
                static_cast<unsigned long long>(seed), a.fx_error_pct, a.cx_error_px,
                a.cy_error_px);
    EXPECT_LE(std::abs(a.fx_error_pct), 0.1) << "seed " << seed;
    EXPECT_LE(std::abs(a.cx_error_px), 0.5) << "seed " << seed;
    EXPECT_LE(std::abs(a.cy_error_px), 0.5) << "seed " << seed;
  }
}

// The scan judged against its floor: the same frames triangulated with a perfect calibration
// (the true camera and planes) leave the stripe noise and galvo jitter no calibration removes;
// Stria's calibration adds the rest.
TEST(DemoAccuracy, ScanIsJudgedAgainstThePerfectCalibrationFloor) {
  test::TempDir tmp;
  DemoOptions o;
  o.rig = sim::builtinPaperRig();
  o.seed = 1;
  o.camera_views = 12;
  o.cross_validate = false;
  o.scan_steps = 120;
  o.handeye_poses = 0;
  o.work_dir = tmp / "demo";
  const DemoResult r = runDemo(o);
  ASSERT_TRUE(r.scan);
  const ScanAccuracy& s = *r.scan;
  std::printf(
      "table %.4f mm RMS, perfect-calibration floor %.4f mm, ratio %.2f (%zu / %zu points)\n",
      s.table.rms_to_plane_mm, s.floor.rms_to_plane_mm, s.floor_ratio, s.table.points,
      s.floor.points);
  EXPECT_GT(s.floor.points, 1000u);
  EXPECT_GT(s.floor.rms_to_plane_mm, 0.02);  // stripe noise and the rig's galvo jitter
  EXPECT_LT(s.floor.rms_to_plane_mm, 0.09);
  EXPECT_NEAR(s.floor_ratio, s.table.rms_to_plane_mm / s.floor.rms_to_plane_mm, 1e-12);
  EXPECT_GT(s.floor_ratio, 0.8);  // a calibration cannot beat the truth by much (noise only)
  EXPECT_LT(s.floor_ratio, 3.0);
}

}  // namespace
}  // namespace stria::ops
