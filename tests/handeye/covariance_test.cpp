// The reported standard deviations agree with the actual scatter: over 30 trials the errors of X
// and Y divided by their reported std have an RMS between 0.5 and 2 (1 when the std is right).
// Also the pair refinement's estimated sigmas against the simulated noise, and its options.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "core/handeye/linear_solver.h"
#include "core/handeye/refine_images.h"
#include "core/handeye/refine_pairs.h"
#include "tests/handeye/handeye_synth.h"

namespace stria::handeye {
namespace {

using test::expectThrowWith;
using test::kDeg;

// Sum of squared normalized errors of one pose (3 rotation and 3 translation components).
struct Normalized {
  double rot_sq = 0, trans_sq = 0;
  int n = 0;
  void add(const Pose& est, const Pose& truth, const PoseStd& std) {
    // est = (Exp(d_rot) R_true, t_true + d_trans): the documented perturbation.
    const Eigen::Vector3d d_rot = logRotation(est.linear() * truth.linear().transpose());
    const Eigen::Vector3d d_trans = est.translation() - truth.translation();
    for (int k = 0; k < 3; ++k) {
      rot_sq += std::pow(d_rot[k] / (std.rot_deg[k] * kDeg), 2);
      trans_sq += std::pow(d_trans[k] / std.trans_mm[k], 2);
      ++n;
    }
  }
  double rotRms() const { return std::sqrt(rot_sq / n); }
  double transRms() const { return std::sqrt(trans_sq / n); }
};

void expectConsistent(const Normalized& x, const Normalized& y, const char* what) {
  std::printf(
      "[ %-13s ] error / std RMS over 30 trials: X rot %.2f trans %.2f, Y rot %.2f "
      "trans %.2f\n",
      what, x.rotRms(), x.transRms(), y.rotRms(), y.transRms());
  for (double v : {x.rotRms(), x.transRms(), y.rotRms(), y.transRms()}) {
    EXPECT_GT(v, 0.5) << what;
    EXPECT_LT(v, 2.0) << what;
  }
}

TEST(Covariance, PairRefinementStdMatchesTheScatter) {
  std::mt19937 rng(1);
  Normalized nx, ny;
  double rot_sum = 0, trans_sum = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const test::Rig rig = test::randomRig(rng, 15);
    std::vector<Pose> A, B;
    for (size_t i = 0; i < rig.A.size(); ++i) {
      A.push_back(test::addNoise(rng, rig.A[i], 0.05 * kDeg, 0.5));
      B.push_back(test::addNoise(rng, rig.B[i], 0.02 * kDeg, 0.2));
    }
    const Problem p = makeProblem(Setup::EyeToHand, test::pairsOf(A, B, Setup::EyeToHand));
    const Refined r = refineWithPairs(p, solveLinear(p));
    nx.add(r.solution.X, rig.X, r.std_X);
    ny.add(r.solution.Y, rig.Y, r.std_Y);
    const NoiseSigmas& s = r.sigmas_used;
    rot_sum += std::hypot(s.rot_A_rad, s.rot_B_rad) / 30;
    trans_sum += std::hypot(s.trans_A_mm, s.trans_B_mm) / 30;
    EXPECT_GT(r.sigma_rounds, 0);
    EXPECT_TRUE(r.covariance.isApprox(r.covariance.transpose(), 1e-9));
  }
  expectConsistent(nx, ny, "refine-pairs");
  // The combined (A and B) noise of each kind is what the data determine.
  std::printf(
      "[ refine-pairs  ] mean estimated combined sigma: %.4f deg (simulated %.4f), "
      "%.3f mm (simulated %.3f)\n",
      rot_sum / kDeg, std::hypot(0.05, 0.02), trans_sum, std::hypot(0.5, 0.2));
  EXPECT_NEAR(rot_sum / kDeg, std::hypot(0.05, 0.02), 0.2 * std::hypot(0.05, 0.02));
  EXPECT_NEAR(trans_sum, std::hypot(0.5, 0.2), 0.2 * std::hypot(0.5, 0.2));
}

TEST(Covariance, GivenSigmasAreUsedAsGiven) {
  std::mt19937 rng(2);
  const test::Rig rig = test::randomRig(rng, 10);
  std::vector<Pose> A, B;
  for (size_t i = 0; i < rig.A.size(); ++i) {
    A.push_back(test::addNoise(rng, rig.A[i], 0.05 * kDeg, 0.5));
    B.push_back(test::addNoise(rng, rig.B[i], 0.02 * kDeg, 0.2));
  }
  const Problem p = test::problemOf(A, B);
  PairRefineOptions o;
  o.sigmas = NoiseSigmas{0.05 * kDeg, 0.5, 0.02 * kDeg, 0.2};
  const Refined r = refineWithPairs(p, solveLinear(p), o);
  EXPECT_EQ(r.sigma_rounds, 0);
  EXPECT_EQ(r.sigmas_used.trans_A_mm, 0.5);
  // Twice the sigmas: twice the std.
  PairRefineOptions o2 = o;
  o2.sigmas = NoiseSigmas{0.1 * kDeg, 1.0, 0.04 * kDeg, 0.4};
  const Refined r2 = refineWithPairs(p, solveLinear(p), o2);
  EXPECT_NEAR(r2.std_X.trans_mm.x(), 2 * r.std_X.trans_mm.x(), 1e-6 * r.std_X.trans_mm.x());
  EXPECT_LT(translationDistance(r2.solution.X, r.solution.X), 1e-6);
}

TEST(PairRefineOptions, BadFieldsAreNamed) {
  PairRefineOptions o;
  o.sigmas = NoiseSigmas{0.001, -1, 0.001, 0.1};
  expectThrowWith<std::invalid_argument>([&] { o.check(); }, "sigmas.trans_A_mm must be positive");
  o = {};
  o.robust_scale = 0;
  expectThrowWith<std::invalid_argument>([&] { o.check(); }, "robust_scale");
}

TEST(PairRefinement, RobustLossResistsOneWrongPose) {
  std::mt19937 rng(3);
  const test::Rig rig = test::randomRig(rng, 15);
  std::vector<Pose> A, B;
  for (size_t i = 0; i < rig.A.size(); ++i) {
    A.push_back(test::addNoise(rng, rig.A[i], 0.05 * kDeg, 0.5));
    B.push_back(test::addNoise(rng, rig.B[i], 0.02 * kDeg, 0.2));
  }
  const Problem clean = test::problemOf(A, B);
  Problem bad = clean;
  bad.B[6].translation() += Eigen::Vector3d(15, -10, 5);
  PairRefineOptions robust;
  robust.robust = true;
  const double e_clean =
      translationDistance(refineWithPairs(clean, solveLinear(clean)).solution.X, rig.X);
  const double e_plain =
      translationDistance(refineWithPairs(bad, solveLinear(bad)).solution.X, rig.X);
  const double e_robust =
      translationDistance(refineWithPairs(bad, solveLinear(bad), robust).solution.X, rig.X);
  std::printf(
      "[ robust pairs  ] X trans error clean %.3f mm, one pose 19 mm off: plain %.3f mm, "
      "robust %.3f mm\n",
      e_clean, e_plain, e_robust);
  EXPECT_GT(e_plain, 2 * e_clean);
  EXPECT_LT(e_robust, 0.6 * e_plain);
}

// ---- Images ----

TEST(Covariance, ImageRefinementStdMatchesTheScatter) {
  std::mt19937 rng(4);
  const CameraModel cam = test::testCamera();
  Normalized nx, ny;
  for (int trial = 0; trial < 30; ++trial) {
    const test::Rig rig = test::randomRig(rng, 12);
    std::vector<BoardObservation> views;
    std::vector<Pose> A;
    for (const auto& T : rig.A) {
      views.push_back(test::observe(rng, cam, T, 0.2));
      A.push_back(test::boardPoseByPnP(cam, views.back()));
    }
    const Problem p = makeProblem(Setup::EyeToHand, test::pairsOf(A, rig.B, Setup::EyeToHand));
    const Refined r = refineWithImages(p, views, cam, solveLinear(p));
    nx.add(r.solution.X, rig.X, r.std_X);
    ny.add(r.solution.Y, rig.Y, r.std_Y);
  }
  expectConsistent(nx, ny, "refine-images");
}

// Robot pose noise as well as image noise (issue 17): the measured flange poses B_i are off by
// 0.03 mm and 0.003 deg per axis. The refinement estimates both noise components from the data
// and its covariance covers the actual error; without the robot noise model it is far too small.
TEST(Covariance, ImageRefinementWithRobotNoiseStdMatchesTheScatter) {
  std::mt19937 rng(11);
  const CameraModel cam = test::testCamera();
  Normalized nx, ny, nx_image_only;
  double px_sum = 0, rot_sum = 0, trans_sum = 0;
  constexpr int kTrials = 30;
  for (int trial = 0; trial < kTrials; ++trial) {
    const test::Rig rig = test::randomRig(rng, 15);
    std::vector<BoardObservation> views;
    std::vector<Pose> A, B;
    for (size_t i = 0; i < rig.A.size(); ++i) {
      views.push_back(test::observe(rng, cam, rig.A[i], 0.1));
      A.push_back(test::boardPoseByPnP(cam, views.back()));
      B.push_back(test::addNoise(rng, rig.B[i], 0.003 * kDeg, 0.03));
    }
    const Problem p = makeProblem(Setup::EyeToHand, test::pairsOf(A, B, Setup::EyeToHand));
    const Refined r = refineWithImages(p, views, cam, solveLinear(p));
    nx.add(r.solution.X, rig.X, r.std_X);
    ny.add(r.solution.Y, rig.Y, r.std_Y);
    px_sum += r.sigma_px;
    rot_sum += r.sigmas_used.rot_B_rad / kDeg;
    trans_sum += r.sigmas_used.trans_B_mm;
    ImageRefineOptions image_only;
    image_only.robot_noise = false;
    const Refined ri = refineWithImages(p, views, cam, solveLinear(p), image_only);
    nx_image_only.add(ri.solution.X, rig.X, ri.std_X);
  }
  std::printf(
      "[ robot noise   ] estimated noise (mean over %d trials): image %.4f px (0.1), robot "
      "%.5f deg (0.003) %.4f mm (0.03); image-only model: X error / std RMS rot %.1f trans %.1f\n",
      kTrials, px_sum / kTrials, rot_sum / kTrials, trans_sum / kTrials, nx_image_only.rotRms(),
      nx_image_only.transRms());
  expectConsistent(nx, ny, "robot noise");
  EXPECT_NEAR(px_sum / kTrials, 0.1, 0.01);
  EXPECT_NEAR(trans_sum / kTrials, 0.03, 0.006);
  EXPECT_NEAR(rot_sum / kTrials, 0.003, 0.0012);
  // The image-only covariance is overconfident by several times here.
  EXPECT_GT(nx_image_only.transRms(), 2.5);
}

}  // namespace
}  // namespace stria::handeye
