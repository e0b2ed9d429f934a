#include "core/geometry/fit.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

namespace stria {
namespace {

// Points on the plane through `origin` spanned by u, v (unit, orthogonal), offset along n.
struct PlaneSampler {
  Eigen::Vector3d origin{120, -40, 800};
  Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.3, 1).normalized();
  Eigen::Vector3d u = n.unitOrthogonal();
  Eigen::Vector3d v = n.cross(u);
  Eigen::Vector3d at(double s, double t, double h) const { return origin + s * u + t * v + h * n; }
};

TEST(Fit, PlaneExactRecovery) {
  PlaneSampler P;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> span(-300, 300);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 50; ++i) pts.push_back(P.at(span(rng), span(rng), 0));
  const PlaneFit f = fitPlane(pts);
  EXPECT_NEAR(std::abs(f.plane.normal.dot(P.n)), 1, 1e-14);
  EXPECT_NEAR(f.plane.normal.norm(), 1, 1e-15);
  EXPECT_NEAR(f.plane.signedDistance(P.origin), 0, 1e-9);
  EXPECT_LT(f.rms, 1e-10);
  EXPECT_LT(f.max_abs, 1e-10);
  ASSERT_EQ(f.residuals.size(), pts.size());
  // Normal sign rule: largest component positive (here z).
  EXPECT_GT(f.plane.normal.z(), 0);
  // Minimal case: exactly 3 points.
  const PlaneFit f3 = fitPlane({P.at(0, 0, 0), P.at(10, 0, 0), P.at(0, 10, 0)});
  EXPECT_NEAR(std::abs(f3.plane.normal.dot(P.n)), 1, 1e-14);
}

TEST(Fit, PlaneRmsMatchesNoise) {
  PlaneSampler P;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> span(-500, 500);
  std::normal_distribution<double> noise(0, 0.05);
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> offsets;
  for (int i = 0; i < 20000; ++i) {
    offsets.push_back(noise(rng));
    pts.push_back(P.at(span(rng), span(rng), offsets.back()));
  }
  const PlaneFit f = fitPlane(pts);
  EXPECT_NEAR(f.rms, 0.05, 0.05 * 0.03);
  EXPECT_LT(std::acos(std::min(1.0, std::abs(f.plane.normal.dot(P.n)))), 1e-5);
  // Residuals are signed and follow the input order.
  const double sign = f.plane.normal.dot(P.n) > 0 ? 1 : -1;
  EXPECT_NEAR(f.residuals[0], sign * offsets[0], 0.01);
  double max_abs = 0;
  for (double r : f.residuals) max_abs = std::max(max_abs, std::abs(r));
  EXPECT_EQ(f.max_abs, max_abs);
}

TEST(Fit, PlaneErrors) {
  EXPECT_THROW(fitPlane({}), std::invalid_argument);
  try {
    fitPlane({{0, 0, 0}, {1, 0, 0}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("got 2"), std::string::npos) << e.what();
  }
  try {
    fitPlane({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {-5, -5, -5}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fitPlane({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}), std::invalid_argument);
  EXPECT_THROW(fitPlane({{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}}), std::invalid_argument);
}

TEST(Fit, Line3d) {
  const Eigen::Vector3d p0(10, 20, 30), dir = Eigen::Vector3d(1, -2, 0.5).normalized();
  std::vector<Eigen::Vector3d> pts;
  for (int i = -5; i <= 5; ++i) pts.push_back(p0 + 37.0 * i * dir);
  const LineFit f = fitLine(pts);
  EXPECT_NEAR(std::abs(f.line.direction.dot(dir)), 1, 1e-14);
  EXPECT_LT(f.rms, 1e-10);
  EXPECT_LT((f.line.point - p0).norm(), 1e-10);
  EXPECT_GT(f.line.direction.y(), 0);  // sign rule: largest-magnitude component positive

  // Residuals are perpendicular distances to the fitted line.
  const LineFit g = fitLine({{0, 0, 0}, {100, 0, 0}, {50, 3, 0}});
  EXPECT_NEAR(g.residuals[2], 2, 1e-9);  // centroid y = 1, so the line is y = 1
  EXPECT_NEAR(g.residuals[0], 1, 1e-9);
  EXPECT_THROW(fitLine(std::vector<Eigen::Vector3d>{{1, 2, 3}}), std::invalid_argument);
  EXPECT_THROW(fitLine(std::vector<Eigen::Vector3d>{{1, 2, 3}, {1, 2, 3}}), std::invalid_argument);
}

TEST(Fit, Line2d) {
  std::vector<Eigen::Vector2d> pts = {{0, 1}, {1, 3}, {2, 5}, {3, 7}};  // y = 2x + 1
  const LineFit2d f = fitLine2d(pts);
  EXPECT_NEAR(std::abs(f.line.direction.dot(Eigen::Vector2d(1, 2).normalized())), 1, 1e-14);
  EXPECT_LT(f.rms, 1e-12);
  // Signed residuals on either side.
  const LineFit2d g = fitLine2d(std::vector<Eigen::Vector2d>{{0, 1}, {10, 1}, {0, -1}, {10, -1}});
  EXPECT_NEAR(g.rms, 1, 1e-9);
  EXPECT_NEAR(g.residuals[0], -g.residuals[2], 1e-12);
  EXPECT_THROW(fitLine2d(std::vector<Eigen::Vector2d>{{0, 0}}), std::invalid_argument);
}

std::vector<Eigen::Vector3d> planeWithOutliers(int n_in, int n_out, double noise, uint64_t seed,
                                               const PlaneSampler& P) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> span(-400, 400), box(-400, 400);
  std::normal_distribution<double> nz(0, noise);
  std::vector<Eigen::Vector3d> pts;
  const int total = n_in + n_out;
  for (int i = 0; i < total; ++i) {
    // Interleave outliers so their indices are spread through the input.
    if (i % 5 < 2 && n_out > 0) {
      --n_out;
      pts.push_back(P.origin + Eigen::Vector3d(box(rng), box(rng), box(rng)));
    } else {
      pts.push_back(P.at(span(rng), span(rng), nz(rng)));
    }
  }
  return pts;
}

TEST(Fit, RansacFindsPlaneWith40PercentOutliers) {
  PlaneSampler P;
  const auto pts = planeWithOutliers(600, 400, 0.02, 9, P);
  RansacOptions opt;
  opt.inlier_threshold = 0.1;
  const RansacPlaneResult r = ransacPlane(pts, opt);
  EXPECT_LT(std::acos(std::min(1.0, std::abs(r.fit.plane.normal.dot(P.n)))), 1e-4);
  EXPECT_NEAR(r.fit.plane.signedDistance(P.origin), 0, 0.01);
  EXPECT_NEAR(r.fit.rms, 0.02, 0.003);
  // Almost every true inlier found; at most a few outliers fall inside the 0.1 mm slab.
  EXPECT_GE(static_cast<int>(r.inliers.size()), 595);
  EXPECT_LE(static_cast<int>(r.inliers.size()), 610);
  EXPECT_EQ(r.fit.residuals.size(), r.inliers.size());
  EXPECT_TRUE(std::is_sorted(r.inliers.begin(), r.inliers.end()));
  // Adaptive: 60% inliers needs ~29 iterations at 0.999, far fewer than max_iterations.
  EXPECT_GT(r.iterations, 0);
  EXPECT_LT(r.iterations, 200);
}

TEST(Fit, RansacDeterministicPerSeed) {
  PlaneSampler P;
  const auto pts = planeWithOutliers(300, 200, 0.05, 21, P);
  RansacOptions opt;
  opt.inlier_threshold = 0.2;
  opt.seed = 42;
  const RansacPlaneResult a = ransacPlane(pts, opt), b = ransacPlane(pts, opt);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.fit.plane.normal, b.fit.plane.normal);
  EXPECT_EQ(a.fit.plane.d, b.fit.plane.d);
  opt.seed = 43;
  const RansacPlaneResult c = ransacPlane(pts, opt);
  EXPECT_LT(std::acos(std::min(1.0, std::abs(c.fit.plane.normal.dot(P.n)))), 1e-3);
}

TEST(Fit, RansacErrors) {
  RansacOptions opt;
  opt.inlier_threshold = 0.1;
  EXPECT_THROW(ransacPlane({{0, 0, 0}, {1, 0, 0}}, opt), std::invalid_argument);
  RansacOptions bad = opt;
  bad.inlier_threshold = 0;
  const std::vector<Eigen::Vector3d> four = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 9}};
  EXPECT_THROW(ransacPlane(four, bad), std::invalid_argument);
  bad = opt;
  bad.confidence = 1;
  EXPECT_THROW(ransacPlane(four, bad), std::invalid_argument);
  bad = opt;
  bad.min_inliers = 2;
  EXPECT_THROW(ransacPlane(four, bad), std::invalid_argument);
  bad = opt;
  bad.min_inliers = 10;
  EXPECT_THROW(ransacPlane(four, bad), std::invalid_argument);  // fewer points than min_inliers
  // Random cloud: no plane holds 50 points within 1e-6 mm.
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-100, 100);
  std::vector<Eigen::Vector3d> cloud;
  for (int i = 0; i < 100; ++i) cloud.push_back({u(rng), u(rng), u(rng)});
  RansacOptions strict;
  strict.inlier_threshold = 1e-6;
  strict.min_inliers = 50;
  strict.max_iterations = 200;
  EXPECT_THROW(ransacPlane(cloud, strict), std::runtime_error);
  // All collinear: every sample is degenerate.
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 10; ++i) line.push_back({1.0 * i, 2.0 * i, 0});
  EXPECT_THROW(ransacPlane(line, opt), std::runtime_error);
}

TEST(Fit, IntersectPlanes) {
  const Plane x{{1, 0, 0}, -10}, y{{0, 1, 0}, 20}, z{{0, 0, 2}, -6};  // x=10, y=-20, z=3
  const Eigen::Vector3d p = intersectPlanes(x, y, z);
  EXPECT_LT((p - Eigen::Vector3d(10, -20, 3)).norm(), 1e-12);
  // Oblique planes through a known point.
  const Eigen::Vector3d q(5, 6, 7);
  auto through = [&](Eigen::Vector3d n) {
    n.normalize();
    return Plane{n, -n.dot(q)};
  };
  const Eigen::Vector3d got =
      intersectPlanes(through({1, 2, 3}), through({-1, 0.5, 2}), through({0.3, -1, 0.2}));
  EXPECT_LT((got - q).norm(), 1e-10);
  EXPECT_THROW(intersectPlanes(x, Plane{{1, 0, 0}, 5}, z), std::invalid_argument);
  EXPECT_THROW(intersectPlanes(x, Plane{{1, 1e-12, 0}, 5}, z), std::invalid_argument);
  EXPECT_THROW(intersectPlanes(Plane{{0, 0, 0}, 1}, y, z), std::invalid_argument);
  // Three planes sharing a line (normals coplanar).
  EXPECT_THROW(intersectPlanes(Plane{{1, 0, 0}, 0}, Plane{{0, 1, 0}, 0},
                               Plane{Eigen::Vector3d(1, 1, 0).normalized(), 0}),
               std::invalid_argument);
}

TEST(Fit, IntersectRayPlane) {
  const Plane z5{{0, 0, 1}, -5};  // z = 5
  const auto hit = intersectRayPlane({1, 2, 0}, {0, 0, 2}, z5);
  ASSERT_TRUE(hit);
  EXPECT_LT((*hit - Eigen::Vector3d(1, 2, 5)).norm(), 1e-15);
  const auto oblique = intersectRayPlane({0, 0, 0}, {1, 1, 1}, z5);
  ASSERT_TRUE(oblique);
  EXPECT_LT((*oblique - Eigen::Vector3d(5, 5, 5)).norm(), 1e-12);
  EXPECT_FALSE(intersectRayPlane({0, 0, 0}, {0, 0, -1}, z5));  // behind
  EXPECT_FALSE(intersectRayPlane({0, 0, 0}, {1, 0, 0}, z5));   // parallel
  EXPECT_THROW(intersectRayPlane({0, 0, 0}, {0, 0, 0}, z5), std::invalid_argument);
}

}  // namespace
}  // namespace stria
