// Every solver on noise-free data, in both setups: X and Y recovered to 1e-6 (rad, mm). Plus the
// linear solver's properties and the OpenCV mapping.
#include <gtest/gtest.h>

#include <random>

#include "core/handeye/linear_solver.h"
#include "core/handeye/opencv_solvers.h"
#include "core/handeye/refine_images.h"
#include "core/handeye/refine_pairs.h"
#include "tests/handeye/handeye_synth.h"

namespace stria::handeye {
namespace {

using test::kDeg;

constexpr double kExact = 1e-6;  // rad and mm

struct NoiseFree {
  Pose X, Y;  // truth in the setup's meaning
  Problem problem;
  std::vector<BoardObservation> views;
};

// A noise-free rig in `setup`. Eye-in-hand reuses the canonical rig: X = T_flange_cam,
// Y = T_base_board, B_i = T_flange_base.
NoiseFree noiseFree(Setup setup, unsigned seed, int n = 12) {
  std::mt19937 rng(seed);
  const test::Rig rig = test::randomRig(rng, n);
  NoiseFree d{rig.X, rig.Y, makeProblem(setup, test::pairsOf(rig.A, rig.B, setup)), {}};
  for (const auto& A : rig.A) d.views.push_back(test::observe(rng, test::testCamera(), A, 0));
  return d;
}

void expectExact(const Solution& s, const NoiseFree& d, const std::string& what) {
  EXPECT_LT(rotationDistance(s.X, d.X), kExact) << what;
  EXPECT_LT(translationDistance(s.X, d.X), kExact) << what;
  EXPECT_LT(rotationDistance(s.Y, d.Y), kExact) << what;
  EXPECT_LT(translationDistance(s.Y, d.Y), kExact) << what;
}

class NoiseFreeSolvers : public ::testing::TestWithParam<Setup> {};

TEST_P(NoiseFreeSolvers, AllRecoverXAndY) {
  for (unsigned seed : {11u, 12u, 13u}) {
    const NoiseFree d = noiseFree(GetParam(), seed);
    const std::string tag = setupName(GetParam()) + " seed " + std::to_string(seed);
    const Solution lin = solveLinear(d.problem);
    EXPECT_EQ(lin.method, Method::Linear);
    expectExact(lin, d, tag + " linear");
    const Solution shah = solveOpenCv(d.problem, OpenCvMethod::Shah);
    EXPECT_EQ(shah.method, Method::Shah);
    expectExact(shah, d, tag + " shah");
    const Solution li = solveOpenCv(d.problem, OpenCvMethod::Li);
    EXPECT_EQ(li.method, Method::Li);
    expectExact(li, d, tag + " li");

    // The refinements, started 2 deg / 20 mm off.
    Solution off = lin;
    off.X = off.X * test::makePose({0.02, -0.02, 0.01}, {20, -10, 15});
    off.Y = off.Y * test::makePose({-0.01, 0.02, 0.02}, {-5, 10, 8});
    const Refined rp = refineWithPairs(d.problem, off);
    EXPECT_EQ(rp.solution.method, Method::Refined);
    expectExact(rp.solution, d, tag + " refine-pairs");
    const Refined ri = refineWithImages(d.problem, d.views, test::testCamera(), off);
    EXPECT_EQ(ri.solution.method, Method::Refined);
    expectExact(ri.solution, d, tag + " refine-images");
    EXPECT_LT(ri.rms_px, 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(BothSetups, NoiseFreeSolvers,
                         ::testing::Values(Setup::EyeToHand, Setup::EyeInHand),
                         [](const auto& info) {
                           return info.param == Setup::EyeToHand ? std::string("EyeToHand")
                                                                 : std::string("EyeInHand");
                         });

// The eye-in-hand reading: T_base_flange_i * X * A_i = Y for every pair.
TEST(EyeInHand, SolutionSatisfiesTheFlangeChain) {
  std::mt19937 rng(21);
  const test::Rig rig = test::randomRig(rng, 10);
  const auto pairs = test::pairsOf(rig.A, rig.B, Setup::EyeInHand);
  const Solution s = solveLinear(makeProblem(Setup::EyeInHand, pairs));
  for (const auto& pp : pairs) {
    const Pose T_base_board = pp.T_base_flange * s.X * pp.T_cam_board;
    EXPECT_LT(rotationDistance(T_base_board, s.Y), 1e-9);
    EXPECT_LT(translationDistance(T_base_board, s.Y), 1e-6);
  }
}

TEST(LinearSolver, RotationsAreProperAndOrthonormalWithNoise) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const test::Rig rig = test::randomRig(rng, 6);
    std::vector<Pose> A, B;
    for (size_t i = 0; i < rig.A.size(); ++i) {
      A.push_back(test::addNoise(rng, rig.A[i], 0.5 * kDeg, 2));
      B.push_back(test::addNoise(rng, rig.B[i], 0.5 * kDeg, 2));
    }
    const Solution s = solveLinear(test::problemOf(A, B));
    for (const Pose* T : {&s.X, &s.Y}) {
      const Eigen::Matrix3d R = T->linear();
      EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_NEAR(R.determinant(), 1, 1e-12);  // not the mirrored (-R) null vector
    }
    // Noisy but sane: within a few degrees of the truth.
    EXPECT_LT(rotationDistance(s.X, rig.X), 3 * kDeg);
    EXPECT_LT(rotationDistance(s.Y, rig.Y), 3 * kDeg);
  }
}

// OpenCV's A X = Z B reading of the canonical form: the residuals of its solution are zero on
// noise-free data, and its X differs from the truth only by noise when noise is added.
TEST(OpenCvSolvers, MappingOfTheCanonicalFormIsRight) {
  std::mt19937 rng(41);
  const test::Rig rig = test::randomRig(rng, 10);
  const Problem p = test::problemOf(rig.A, rig.B);
  for (OpenCvMethod m : {OpenCvMethod::Shah, OpenCvMethod::Li}) {
    const Solution s = solveOpenCv(p, m);
    for (const auto& r : poseResiduals(p, s.X, s.Y)) {
      EXPECT_LT(r.rot_deg, 1e-7) << openCvMethodName(m);
      EXPECT_LT(r.trans_mm, 1e-5) << openCvMethodName(m);
    }
    // Swapping X and Y (a wrong mapping) would not fit.
    const auto wrong = residualRms(poseResiduals(p, s.Y, s.X));
    EXPECT_GT(wrong.trans_mm, 10) << openCvMethodName(m);
  }
}

}  // namespace
}  // namespace stria::handeye
