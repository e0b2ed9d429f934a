// The HALCON-style consistency check: clean noisy data pass, a single corrupted pose among 15 is
// named, and the report lists the inconsistent pairs.
#include "core/handeye/consistency.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tests/handeye/handeye_synth.h"

namespace stria::handeye {
namespace {

using test::kDeg;

// 15 stations with realistic noise: camera 0.02 deg / 0.2 mm, robot 0.01 deg / 0.1 mm.
Problem noisyStations(unsigned seed, std::vector<Pose>* truth_B = nullptr) {
  std::mt19937 rng(seed);
  const test::Rig rig = test::randomRig(rng, 15);
  std::vector<Pose> A, B;
  for (size_t i = 0; i < rig.A.size(); ++i) {
    A.push_back(test::addNoise(rng, rig.A[i], 0.02 * kDeg, 0.2));
    B.push_back(test::addNoise(rng, rig.B[i], 0.01 * kDeg, 0.1));
  }
  if (truth_B) *truth_B = rig.B;
  return test::problemOf(A, B);
}

TEST(Consistency, CleanNoisyDataPass) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Problem p = noisyStations(seed);
    const ConsistencyReport r = checkConsistency(p);
    EXPECT_EQ(r.pairs.size(), 105u);
    EXPECT_TRUE(r.inconsistent_poses.empty()) << "seed " << seed << ": " << r.inconsistent_poses[0];
    EXPECT_LE(inconsistentPairNames(p, r).size(), 1u) << "seed " << seed;
    EXPECT_GE(r.angle_tol_deg, 0.05);
    EXPECT_LT(r.angle_tol_deg, 0.5);
    EXPECT_GE(r.pitch_tol_mm, 0.5);
    EXPECT_LT(r.pitch_tol_mm, 10);
  }
}

TEST(Consistency, NoiseFreeDataHaveZeroDifferences) {
  std::mt19937 rng(3);
  const test::Rig rig = test::randomRig(rng, 6);
  const ConsistencyReport r = checkConsistency(test::problemOf(rig.A, rig.B));
  for (const auto& c : r.pairs) {
    EXPECT_NEAR(c.angle_diff_deg, 0, 1e-9);
    EXPECT_NEAR(c.pitch_diff_mm, 0, 1e-6);
    EXPECT_TRUE(c.consistent);
  }
  EXPECT_EQ(r.angle_tol_deg, 0.05);  // the floor
}

TEST(Consistency, NamesARobotPoseMovedTwentyMillimetres) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Problem p = noisyStations(seed);
    const int bad = static_cast<int>(seed * 2);
    std::mt19937 rng(seed);
    p.B[bad].translation() += 20 * test::randomUnit(rng);
    const ConsistencyReport r = checkConsistency(p);
    ASSERT_EQ(r.inconsistent_poses.size(), 1u) << "seed " << seed;
    EXPECT_EQ(r.inconsistent_poses[0], p.names[bad]);
    // Every flagged pair involves the bad pose.
    const auto names = inconsistentPairNames(p, r);
    EXPECT_GE(names.size(), 7u);
    for (const auto& n : names) EXPECT_NE(n.find(p.names[bad]), std::string::npos) << n;
  }
}

TEST(Consistency, NamesABoardPoseRotatedTwoDegrees) {
  for (unsigned seed = 6; seed <= 10; ++seed) {
    Problem p = noisyStations(seed);
    const int bad = static_cast<int>(seed);
    std::mt19937 rng(seed);
    p.A[bad] = p.A[bad] * test::makePose(2 * kDeg * test::randomUnit(rng), Eigen::Vector3d::Zero());
    const ConsistencyReport r = checkConsistency(p);
    ASSERT_EQ(r.inconsistent_poses.size(), 1u) << "seed " << seed;
    EXPECT_EQ(r.inconsistent_poses[0], p.names[bad]);
  }
}

TEST(Consistency, PairNamesAreFormattedForReports) {
  Problem p = noisyStations(4);
  p.B[3].translation() += Eigen::Vector3d(0, 0, 30);
  const ConsistencyReport r = checkConsistency(p);
  const auto names = inconsistentPairNames(p, r);
  ASSERT_FALSE(names.empty());
  EXPECT_TRUE(std::find(names.begin(), names.end(), "pose_0-pose_3") != names.end() ||
              std::find(names.begin(), names.end(), "pose_3-pose_4") != names.end());
  for (const auto& n : names) EXPECT_NE(n.find("-"), std::string::npos);
}

}  // namespace
}  // namespace stria::handeye
