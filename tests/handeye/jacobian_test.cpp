// Every cost function's autodiff Jacobian against a central-difference Jacobian of the same
// functor, at a generic point (non-zero deltas, non-zero residuals).
#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include <random>
#include <vector>

#include "core/handeye/image_cost.h"
#include "core/handeye/pair_costs.h"
#include "tests/handeye/handeye_synth.h"

namespace stria::handeye {
namespace {

using test::kDeg;

// Compares the analytic (autodiff) Jacobian of `cost` with central differences of `f`, which
// evaluates the residuals in double. Relative tolerance on each block's entries.
template <typename F>
void expectJacobiansMatch(const ceres::CostFunction& cost, F f,
                          std::vector<std::vector<double>> params, const std::string& what) {
  const int m = cost.num_residuals();
  const auto& sizes = cost.parameter_block_sizes();
  std::vector<const double*> ptrs;
  for (auto& p : params) ptrs.push_back(p.data());
  std::vector<double> res(m);
  std::vector<std::vector<double>> jac(sizes.size());
  std::vector<double*> jptrs;
  for (size_t b = 0; b < sizes.size(); ++b) {
    jac[b].assign(m * sizes[b], 0);
    jptrs.push_back(jac[b].data());
  }
  ASSERT_TRUE(cost.Evaluate(ptrs.data(), res.data(), jptrs.data())) << what;
  double max_res = 0;
  for (double r : res) max_res = std::max(max_res, std::abs(r));
  EXPECT_GT(max_res, 1e-3) << what << ": test at a point with non-zero residuals";
  for (size_t b = 0; b < sizes.size(); ++b) {
    double scale = 0;
    for (double v : jac[b]) scale = std::max(scale, std::abs(v));
    ASSERT_GT(scale, 0) << what << ": block " << b << " has a zero Jacobian";
    for (int k = 0; k < sizes[b]; ++k) {
      const double h = 1e-6;
      auto plus = params, minus = params;
      plus[b][k] += h;
      minus[b][k] -= h;
      const std::vector<double> rp = f(plus), rm = f(minus);
      for (int r = 0; r < m; ++r) {
        const double numeric = (rp[r] - rm[r]) / (2 * h);
        EXPECT_NEAR(jac[b][r * sizes[b] + k], numeric, 1e-6 * scale)
            << what << ": block " << b << " parameter " << k << " residual " << r;
      }
    }
  }
}

std::vector<double> randomVector(std::mt19937& rng, int n, double scale) {
  std::normal_distribution<double> g(0, scale);
  std::vector<double> v(n);
  for (auto& x : v) x = g(rng);
  return v;
}

// A 6-vector delta: small rotation (rad) then translation (mm).
std::vector<double> randomDelta(std::mt19937& rng) {
  auto d = randomVector(rng, 6, 1);
  for (int k = 0; k < 3; ++k) d[k] *= 0.01;
  return d;
}

TEST(Jacobians, ACostInAllNoiseModels) {
  std::mt19937 rng(1);
  const test::Rig rig = test::randomRig(rng, 1);
  for (NoiseOn a_model : {NoiseOn::Pose, NoiseOn::Inverse})
    for (NoiseOn b_model : {NoiseOn::Pose, NoiseOn::Inverse}) {
      const Pose A = test::addNoise(rng, rig.A[0], 0.2 * kDeg, 1);
      const Pose B = test::addNoise(rng, rig.B[0], 0.2 * kDeg, 1);
      ACost c{rig.X,     rig.Y,  modelFrame(A, a_model), modelFrame(B, b_model), a_model, b_model,
              1 / 0.001, 1 / 0.5};
      ceres::AutoDiffCostFunction<ACost, 6, 6, 6, 6> cost(new ACost(c));
      auto f = [&](const std::vector<std::vector<double>>& p) {
        std::vector<double> r(6);
        c(p[0].data(), p[1].data(), p[2].data(), r.data());
        return r;
      };
      expectJacobiansMatch(
          cost, f, {randomDelta(rng), randomDelta(rng), randomDelta(rng)},
          "ACost a " + std::to_string(int(a_model)) + " b " + std::to_string(int(b_model)));
    }
}

TEST(Jacobians, ACostAtAZeroResidual) {
  // At the exact solution log() is evaluated at the identity: its derivative must still be right.
  std::mt19937 rng(2);
  const test::Rig rig = test::randomRig(rng, 1);
  ACost c{rig.X, rig.Y, rig.A[0], rig.B[0], NoiseOn::Pose, NoiseOn::Pose, 1, 1};
  ceres::AutoDiffCostFunction<ACost, 6, 6, 6, 6> cost(new ACost(c));
  std::vector<double> zero(6, 0.0);
  const double* ptrs[] = {zero.data(), zero.data(), zero.data()};
  double res[6], jx[36], jy[36], jb[36];
  double* jac[] = {jx, jy, jb};
  ASSERT_TRUE(cost.Evaluate(ptrs, res, jac));
  auto f = [&](int block, int k, double h) {
    std::vector<std::vector<double>> p(3, zero);
    p[block][k] = h;
    std::vector<double> r(6);
    c(p[0].data(), p[1].data(), p[2].data(), r.data());
    return r;
  };
  for (int block = 0; block < 3; ++block)
    for (int k = 0; k < 6; ++k) {
      const auto rp = f(block, k, 1e-6), rm = f(block, k, -1e-6);
      for (int r = 0; r < 6; ++r)
        EXPECT_NEAR(jac[block][r * 6 + k], (rp[r] - rm[r]) / 2e-6, 1e-5)
            << "block " << block << " k " << k << " r " << r;
    }
}

TEST(Jacobians, BPriorCost) {
  std::mt19937 rng(3);
  BPriorCost c{1 / 0.002, 1 / 0.3};
  ceres::AutoDiffCostFunction<BPriorCost, 6, 6> cost(new BPriorCost(c));
  auto f = [&](const std::vector<std::vector<double>>& p) {
    std::vector<double> r(6);
    c(p[0].data(), r.data());
    return r;
  };
  expectJacobiansMatch(cost, f, {randomDelta(rng)}, "BPriorCost");
}

TEST(Jacobians, ReprojectionCost) {
  std::mt19937 rng(4);
  const CameraModel cam = test::testCamera();
  const test::Rig rig = test::randomRig(rng, 3);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d corner(25.0 * (i + 2), 25.0 * (7 - i), 0);
    const Eigen::Vector2d pixel =
        cam.project(rig.A[i] * corner) + Eigen::Vector2d(1.5, -0.7);  // off by a bit
    ReprojectionCost c{&cam, rig.X, rig.Y, rig.B[i], corner, pixel};
    ceres::AutoDiffCostFunction<ReprojectionCost, 2, 6, 6> cost(new ReprojectionCost(c));
    auto f = [&](const std::vector<std::vector<double>>& p) {
      std::vector<double> r(2);
      EXPECT_TRUE(c(p[0].data(), p[1].data(), r.data()));
      return r;
    };
    auto dx = randomDelta(rng), dy = randomDelta(rng);
    for (auto* d : {&dx, &dy})
      for (int k = 0; k < 6; ++k) (*d)[k] *= 0.3;  // keep the board in view
    expectJacobiansMatch(cost, f, {dx, dy}, "ReprojectionCost view " + std::to_string(i));
  }
}

TEST(ImageCost, TemplatedProjectionMatchesTheCameraModel) {
  const CameraModel cam = test::testCamera();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-400, 400), z(500, 1500);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), z(rng));
    double uv[2];
    projectBrown(cam, Vec3<double>(p), uv);
    const Eigen::Vector2d ref = cam.project(p);
    EXPECT_NEAR(uv[0], ref.x(), 1e-9);
    EXPECT_NEAR(uv[1], ref.y(), 1e-9);
  }
}

TEST(ImageCost, PointBehindTheCameraIsRejected) {
  const CameraModel cam = test::testCamera();
  // X = identity camera at the base, board 500 mm behind it.
  ReprojectionCost c{&cam,
                     Pose::Identity(),
                     test::makePose({0, 0, 0}, {0, 0, -500}),
                     Pose::Identity(),
                     Eigen::Vector3d::Zero(),
                     Eigen::Vector2d::Zero()};
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  double r[2];
  EXPECT_FALSE(c(zero, zero, r));
}

}  // namespace
}  // namespace stria::handeye
