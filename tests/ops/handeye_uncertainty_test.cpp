// Is the hand-eye covariance honest on the rendered virtual rig? (issue 17) A few seeds of
// core/ops/accuracy_handeye: the actual errors of X and the tool against the 1-sigma the
// refinement predicts. `stria bench handeye` runs the full check (20 seeds): the tool's
// calibration share 1.20, X rotation 2.88 and X translation 2.43 (docs/accuracy.md: X is scored
// against the true base, which the robot's fixed kinematic error moves by the same amount in
// every seed, invisibly to the data). Before the robot pose noise was in the covariance the ratios
// were 15 (X rotation), 12 (X translation) and 8 (tool). A few seeds scatter more, so the bounds
// here are looser.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/ops/accuracy_handeye.h"
#include "support/test_support.h"

namespace stria::ops {
namespace {

TEST(HandEyeUncertainty, ActualErrorOverPredictedSigmaIsNearOneOnAFewSeeds) {
  test::TempDir tmp("stria-he-unc");
  HandEyeUncertaintyOptions o;
  o.rig = sim::builtinPaperRig();
  o.seeds = 4;
  o.camera_views = 10;
  o.handeye_poses = 15;
  o.work_dir = tmp.path() / "work";
  const HandEyeUncertaintyReport r = measureHandEyeUncertainty(o);
  ASSERT_EQ(r.seeds.size(), 4u);
  for (const auto& s : r.seeds) {
    std::printf(
        "[ uncertainty   ] seed %llu: X rot %.5f / %.5f deg, X trans %.4f / %.4f mm, tool %.4f "
        "(calibration %.4f) / %.4f mm; noise %.3f px, robot %.5f deg %.4f mm\n",
        static_cast<unsigned long long>(s.seed), s.X_rot_error_deg, s.X_rot_sigma_deg,
        s.X_trans_error_mm, s.X_trans_sigma_mm, s.tool_trans_error_mm,
        s.tool_calibration_trans_error_mm, s.tool_trans_sigma_mm, s.sigma_px, s.robot_rot_deg,
        s.robot_trans_mm);
    EXPECT_GT(s.X_rot_sigma_deg, 0);
    EXPECT_GT(s.tool_trans_sigma_mm, 0);
    EXPECT_GT(s.robot_trans_mm, 0);  // the robot's pose noise is estimated, not assumed
  }
  std::printf(
      "[ uncertainty   ] ratios over 4 seeds: X rot %.2f, X trans %.2f, tool %.2f "
      "(calibration %.2f)\n",
      r.ratio_X_rot, r.ratio_X_trans, r.ratio_tool_trans, r.ratio_tool_calibration);
  // The tool's sigma includes the mount drawing's stated accuracy (since 2471c9d), so it is
  // judged against the tool's whole error (1.15 over these 4 seeds on CI); the calibration's own
  // share alone (0.42) is smaller than that sigma by design.
  EXPECT_GT(r.ratio_tool_trans, 0.5);
  EXPECT_LT(r.ratio_tool_trans, 2.0);
  EXPECT_LT(r.ratio_tool_calibration, r.ratio_tool_trans);
  // X: far from the image-only covariance's 12-15, not yet 1 (see above).
  for (double ratio : {r.ratio_X_rot, r.ratio_X_trans}) {
    EXPECT_GT(ratio, 0.5);
    EXPECT_LT(ratio, 5.0);
  }
}

}  // namespace
}  // namespace stria::ops
