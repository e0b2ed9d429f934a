// Leave-one-pose-out cross-validation: held-out errors at the noise level on clean data, a wrong
// pose named, the image route's corner predictions, and the jackknife spread of X against its
// actual error over seeds.
#include "core/handeye/cross_validation.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "core/handeye/linear_solver.h"
#include "handeye_synth.h"

namespace stria::handeye {
namespace {

using namespace test;

// A rig with robot noise (0.05 mm, 0.01 deg per axis on B) and camera noise (0.1 mm, 0.02 deg on
// A): pose pairs as a real cell gives them.
Problem noisyProblem(std::mt19937& rng, const Rig& rig) {
  std::vector<Pose> A, B;
  for (size_t i = 0; i < rig.A.size(); ++i) {
    A.push_back(addNoise(rng, rig.A[i], 0.02 * kDeg, 0.1));
    B.push_back(addNoise(rng, rig.B[i], 0.01 * kDeg, 0.05));
  }
  return problemOf(A, B);
}

TEST(HandEyeCrossValidation, CleanPairsPredictEachPoseAtTheNoiseLevel) {
  std::mt19937 rng(7);
  const Rig rig = randomRig(rng, 15);
  const Problem p = noisyProblem(rng, rig);
  const CrossValidation cv = crossValidate(p, {}, CameraModel{}, {}, {});
  ASSERT_EQ(cv.per_pose.size(), 15u);
  std::printf("clean pairs: held-out %.3f mm, %.4f deg; jackknife X %.3f mm %.4f deg\n",
              cv.trans_mm, cv.rot_deg, cv.X_std_mm, cv.X_std_deg);
  EXPECT_LT(cv.trans_mm, 1.0);
  EXPECT_LT(cv.rot_deg, 0.1);
  EXPECT_GT(cv.trans_mm, 0.01);  // not the fit's own residual: the pose was not in it
  EXPECT_EQ(cv.rms_px, -1);
  EXPECT_TRUE(cv.outlier_poses.empty());
  EXPECT_GT(cv.X_std_mm, 0);
}

TEST(HandEyeCrossValidation, AWrongPoseIsNamed) {
  std::mt19937 rng(11);
  const Rig rig = randomRig(rng, 15);
  Problem p = noisyProblem(rng, rig);
  // pose_6's robot pose is off by 5 mm (a mistyped or stale pose).
  p.B[6].translation() += Eigen::Vector3d(3, -4, 0);
  const CrossValidation cv = crossValidate(p, {}, CameraModel{}, {}, {});
  ASSERT_EQ(cv.outlier_poses.size(), 1u);
  EXPECT_EQ(cv.outlier_poses[0], "pose_6");
  EXPECT_GT(cv.per_pose[6].trans_mm, 3.0);
}

TEST(HandEyeCrossValidation, ImagesPredictTheHeldOutCorners) {
  std::mt19937 rng(3);
  const Rig rig = opencvRig(rng, 12);
  const CameraModel cam = testCamera();
  std::vector<Pose> A, B;
  std::vector<BoardObservation> obs;
  for (size_t i = 0; i < rig.A.size(); ++i) {
    obs.push_back(observe(rng, cam, rig.A[i], 0.1));
    A.push_back(boardPoseByPnP(cam, obs.back()));
    B.push_back(addNoise(rng, rig.B[i], 0.005 * kDeg, 0.03));
  }
  const Problem p = problemOf(A, B);
  int folds = 0;
  const CrossValidation cv = crossValidate(p, obs, cam, {}, {}, [&](double, std::string_view) {
    ++folds;
    return true;
  });
  EXPECT_GE(folds, 12);
  std::printf("images: held-out corners %.3f px, %.3f mm, %.4f deg\n", cv.rms_px, cv.trans_mm,
              cv.rot_deg);
  EXPECT_GT(cv.rms_px, 0.1);  // at least the corner noise
  EXPECT_LT(cv.rms_px, 2.0);
  for (const auto& h : cv.per_pose) EXPECT_GT(h.reproj_px, 0) << h.name;
  EXPECT_THROW(
      crossValidate(p, std::vector<BoardObservation>(obs.begin(), obs.begin() + 3), cam, {}, {}),
      std::invalid_argument);
  // Cancel.
  EXPECT_THROW(crossValidate(p, obs, cam, {}, {}, [](double, std::string_view) { return false; }),
               Cancelled);
}

// The jackknife spread as a predictor of X's actual error: over seeds, actual / predicted (RMS)
// stays within a factor of 2.
TEST(HandEyeCrossValidation, JackknifeSpreadTracksTheActualXError) {
  double sq_t = 0, sq_r = 0;
  const int seeds = 8;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937 rng(100 + seed);
    const Rig rig = randomRig(rng, 15);
    const Problem p = noisyProblem(rng, rig);
    const CrossValidation cv = crossValidate(p, {}, CameraModel{}, {}, {});
    const Solution s = refineWithPairs(p, solveLinear(p), {}).solution;
    const PoseError e = poseError(s.X, rig.X);
    sq_t += std::pow(e.trans_mm / cv.X_std_mm, 2);
    sq_r += std::pow(e.rot_rad / kDeg / cv.X_std_deg, 2);
  }
  const double ratio_t = std::sqrt(sq_t / seeds), ratio_r = std::sqrt(sq_r / seeds);
  std::printf(
      "actual X error / jackknife sigma over %d seeds (RMS): translation %.2f, rotation "
      "%.2f\n",
      seeds, ratio_t, ratio_r);
  EXPECT_GT(ratio_t, 0.5);
  EXPECT_LT(ratio_t, 2.0);
  EXPECT_GT(ratio_r, 0.5);
  EXPECT_LT(ratio_r, 2.0);
}

}  // namespace
}  // namespace stria::handeye
