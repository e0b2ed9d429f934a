// The canonical problem: setup names, building it from pose pairs (both setups), validation
// messages, and the per-pair residuals.
#include "core/handeye/problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tests/handeye/handeye_synth.h"

namespace stria::handeye {
namespace {

using test::expectThrowWith;
using test::kDeg;

TEST(SetupName, RoundTripsAndUnknownNamesListTheValidOnes) {
  EXPECT_EQ(setupName(Setup::EyeToHand), "eye-to-hand");
  EXPECT_EQ(setupName(Setup::EyeInHand), "eye-in-hand");
  for (handeye::Setup s : {handeye::Setup::EyeToHand, handeye::Setup::EyeInHand})
    EXPECT_EQ(parseSetup(setupName(s)), s);
  EXPECT_EQ(parseSetup("  Eye-In-Hand "), Setup::EyeInHand);
  expectThrowWith<std::invalid_argument>([] { parseSetup("eye-on-hand"); },
                                         "unknown hand-eye setup 'eye-on-hand'");
  expectThrowWith<std::invalid_argument>([] { parseSetup(""); }, "'eye-to-hand' and 'eye-in-hand'");
}

TEST(MakeProblem, EyeToHandKeepsTheFlangePoseAndEyeInHandInvertsIt) {
  std::mt19937 rng(1);
  const test::Rig rig = test::randomRig(rng, 5);
  const auto pairs = test::pairsOf(rig.A, rig.B, Setup::EyeToHand);
  const Problem to_hand = makeProblem(Setup::EyeToHand, pairs);
  const Problem in_hand = makeProblem(Setup::EyeInHand, pairs);
  ASSERT_EQ(to_hand.A.size(), 5u);
  for (size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_EQ(to_hand.names[i], pairs[i].name);
    EXPECT_TRUE(to_hand.A[i].isApprox(pairs[i].T_cam_board, 1e-12));
    EXPECT_TRUE(to_hand.B[i].isApprox(pairs[i].T_base_flange, 1e-12));
    EXPECT_TRUE((in_hand.B[i] * pairs[i].T_base_flange).isApprox(Pose::Identity(), 1e-12));
  }
  EXPECT_EQ(in_hand.setup, Setup::EyeInHand);
}

TEST(MakeProblem, UnnamedPairsGetIndexNames) {
  std::mt19937 rng(2);
  const test::Rig rig = test::randomRig(rng, 3);
  auto pairs = test::pairsOf(rig.A, rig.B, Setup::EyeToHand);
  for (auto& p : pairs) p.name.clear();
  const Problem p = makeProblem(Setup::EyeToHand, pairs);
  EXPECT_EQ(p.names, (std::vector<std::string>{"pose_000", "pose_001", "pose_002"}));
}

TEST(MakeProblem, BadInputGivesMessagesNamingThePairAndPose) {
  std::mt19937 rng(3);
  const test::Rig rig = test::randomRig(rng, 4);
  const auto good = test::pairsOf(rig.A, rig.B, Setup::EyeToHand);

  expectThrowWith<std::invalid_argument>(
      [&] {
        makeProblem(Setup::EyeToHand, {good[0], good[1]});
      },
      "at least 3 pose pairs (got 2)");

  auto scaled = good;
  scaled[2].T_cam_board.linear() *= 1.01;  // not a rotation
  expectThrowWith<std::invalid_argument>([&] { makeProblem(Setup::EyeToHand, scaled); },
                                         "pair 'pose_2' (index 2): T_cam_board: the rotation block "
                                         "is not orthonormal");

  auto mirrored = good;
  mirrored[1].T_base_flange.linear().col(2) *= -1;
  expectThrowWith<std::invalid_argument>([&] { makeProblem(Setup::EyeToHand, mirrored); },
                                         "pair 'pose_1' (index 1): T_base_flange: the rotation "
                                         "block is a reflection");

  auto nan = good;
  nan[3].T_base_flange.translation().x() = std::numeric_limits<double>::quiet_NaN();
  expectThrowWith<std::invalid_argument>([&] { makeProblem(Setup::EyeInHand, nan); },
                                         "pair 'pose_3' (index 3): T_base_flange: the pose has a "
                                         "non-finite entry");

  auto projective = good;
  projective[0].T_cam_board.matrix()(3, 0) = 0.5;
  expectThrowWith<std::invalid_argument>([&] { makeProblem(Setup::EyeToHand, projective); },
                                         "last row of the 4x4 pose is not 0 0 0 1");

  auto dup = good;
  dup[2].name = dup[0].name;
  expectThrowWith<std::invalid_argument>([&] { makeProblem(Setup::EyeToHand, dup); },
                                         "pair 'pose_0' (index 2): the name is used by an earlier");
}

TEST(CheckProblem, SizeMismatchIsReported) {
  std::mt19937 rng(4);
  const test::Rig rig = test::randomRig(rng, 4);
  Problem p = test::problemOf(rig.A, rig.B);
  p.B.pop_back();
  expectThrowWith<std::invalid_argument>([&] { checkProblem(p); },
                                         "4 names, 4 A poses and 3 B poses (must be equal)");
}

TEST(PoseResiduals, ZeroAtTheTruthAndMeasureAPerturbation) {
  std::mt19937 rng(5);
  const test::Rig rig = test::randomRig(rng, 6);
  Problem p = test::problemOf(rig.A, rig.B);
  auto res = poseResiduals(p, rig.X, rig.Y);
  ASSERT_EQ(res.size(), 6u);
  for (const auto& r : res) {
    EXPECT_LT(r.rot_deg, 1e-9);
    EXPECT_LT(r.trans_mm, 1e-9);
    EXPECT_EQ(r.reproj_px, -1);
  }
  // Move pair 2's robot pose by 3 mm and rotate pair 4's by 0.5 deg about its origin.
  p.B[2].translation() += Eigen::Vector3d(0, 3, 0);
  p.B[4] = p.B[4] * test::makePose(Eigen::Vector3d(0.5 * kDeg, 0, 0), Eigen::Vector3d::Zero());
  res = poseResiduals(p, rig.X, rig.Y, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
  EXPECT_NEAR(res[2].trans_mm, 3, 1e-9);
  EXPECT_NEAR(res[2].rot_deg, 0, 1e-9);
  EXPECT_NEAR(res[4].rot_deg, 0.5, 1e-9);
  EXPECT_EQ(res[3].name, "pose_3");
  EXPECT_EQ(res[5].reproj_px, 0.6);
  const ResidualRms rms = residualRms(res);
  EXPECT_NEAR(rms.trans_mm, std::sqrt((9 + res[4].trans_mm * res[4].trans_mm) / 6), 1e-9);
  EXPECT_NEAR(rms.rot_deg, 0.5 / std::sqrt(6), 1e-9);
  expectThrowWith<std::invalid_argument>([&] { poseResiduals(p, rig.X, rig.Y, {0.1}); },
                                         "1 view RMS values for 6 pairs");
  EXPECT_EQ(residualRms({}).rot_deg, 0);
}

}  // namespace
}  // namespace stria::handeye
