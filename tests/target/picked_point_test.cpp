#include "core/target/picked_point.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "tests/target/prism_scene.h"

namespace stria {
namespace {

using test::expectThrowWith;
using test::kDeg;

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// A noisy tilted plane through `origin` with normal `n`, sampled on a 1 mm grid, plus outliers.
std::vector<Eigen::Vector3d> noisyPlane(const Eigen::Vector3d& origin, const Eigen::Vector3d& n,
                                        double noise, int outliers, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, noise > 0 ? noise : 1);
  const double scale = noise > 0 ? 1 : 0;
  std::uniform_real_distribution<double> u(-30, 30);
  const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  std::vector<Eigen::Vector3d> pts;
  for (double s = -30; s <= 30; s += 1)
    for (double t = -30; t <= 30; t += 1)
      pts.push_back(origin + s * a + t * b + scale * g(rng) * n);
  for (int i = 0; i < outliers; ++i)
    pts.push_back(origin + Eigen::Vector3d(u(rng), u(rng), u(rng)) / 10);  // within ~5 mm
  return pts;
}

void expectFrameConvention(const PickedTarget& t) {
  const Eigen::Matrix3d R = t.T_frame_target.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1, 1e-12);
  EXPECT_LT((R.col(2) - t.normal).norm(), 1e-12);
  EXPECT_LT((t.T_frame_target.translation() - t.point).norm(), 1e-12);
  EXPECT_NEAR(t.normal.norm(), 1, 1e-12);
}

TEST(PickedPoint, PlaneNormalPointAndOrientation) {
  const Eigen::Vector3d origin(100, -50, 800), n = Eigen::Vector3d(0.3, -0.2, 1).normalized();
  const auto pts = noisyPlane(origin, n, 0.05, 8, 3);
  const Eigen::Vector3d a = n.unitOrthogonal();
  const Eigen::Vector3d picked = origin + 4.3 * a + 0.7 * n;  // picked 0.7 mm off the surface
  const Eigen::Vector3d camera = origin + 600 * n + Eigen::Vector3d(50, 80, 0);
  const PickedTarget t = pickedPointTarget(pts, picked, camera);
  std::cout << "[ measured ] plane, noise 0.05 mm, r 5 mm: normal error "
            << angle(t.normal, n) / kDeg << " deg, point error "
            << (t.point - (origin + 4.3 * a)).norm() << " mm, " << t.neighbours << " neighbours, "
            << t.inliers << " inliers\n";
  EXPECT_LT(angle(t.normal, n), 1.0 * kDeg);
  EXPECT_LT((t.point - (origin + 4.3 * a)).norm(), 0.05);
  EXPECT_NEAR(t.rms_mm, 0.05, 0.02);
  // Within 5 mm of a point 0.7 mm off a 1 mm grid: about pi (25 - 0.49) points.
  EXPECT_GT(t.neighbours, 65);
  EXPECT_LT(t.neighbours, 95);
  EXPECT_LE(t.inliers, t.neighbours);
  expectFrameConvention(t);
  // x: the cloud's x axis projected onto the tangent plane.
  const Eigen::Vector3d x_ref = (Eigen::Vector3d::UnitX() - n.x() * n).normalized();
  EXPECT_LT(angle(t.T_frame_target.linear().col(0), x_ref), 1.0 * kDeg);

  // Seen from the other side, the normal flips.
  const PickedTarget back = pickedPointTarget(pts, picked, origin - 600 * n);
  EXPECT_LT(angle(back.normal, -n), 1.0 * kDeg);
  expectFrameConvention(back);
}

TEST(PickedPoint, OutliersInTheNeighbourhoodAreClipped) {
  const Eigen::Vector3d origin(0, 0, 500), n = Eigen::Vector3d(-0.5, 0.1, 1).normalized();
  auto pts = noisyPlane(origin, n, 0.03, 0, 5);
  // Eight gross outliers 3-4 mm off the surface right at the picked point.
  for (int i = 0; i < 8; ++i)
    pts.push_back(origin + (3 + 0.1 * i) * n + 0.3 * i * n.unitOrthogonal());
  const PickedTarget t = pickedPointTarget(pts, origin, origin + 500 * n);
  EXPECT_LT(angle(t.normal, n), 0.5 * kDeg);
  EXPECT_LT((t.point - origin).norm(), 0.03);
  EXPECT_LE(t.inliers, t.neighbours - 8);
}

TEST(PickedPoint, SphereNormalIsRadial) {
  const Eigen::Vector3d centre(20, 30, 600);
  const double R = 40;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 0.05);
  std::vector<Eigen::Vector3d> pts;
  // Upper hemisphere (facing +z) on a ~0.8 mm grid in longitude/latitude.
  for (double lat = 2 * kDeg; lat < 90 * kDeg; lat += 0.8 / R) {
    const double step = 0.8 / (R * std::cos(lat));
    for (double lon = 0; lon < 2 * test::kPi; lon += step) {
      const Eigen::Vector3d d(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                              std::sin(lat));
      pts.push_back(centre + (R + g(rng)) * d);
    }
  }
  const Eigen::Vector3d camera = centre + Eigen::Vector3d(100, -50, 700);
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0.2, 0.1, 1), Eigen::Vector3d(0.6, -0.5, 0.6),
                                     Eigen::Vector3d(-0.3, 0.8, 0.5)}) {
    const Eigen::Vector3d radial = dir.normalized();
    const Eigen::Vector3d on_surface = centre + R * radial;
    const PickedTarget t = pickedPointTarget(pts, on_surface, camera, 4.0);
    std::cout << "[ measured ] sphere R 40, r 4 mm: normal error " << angle(t.normal, radial) / kDeg
              << " deg, point " << (t.point - on_surface).dot(radial) << " mm along the normal\n";
    EXPECT_LT(angle(t.normal, radial), 0.5 * kDeg) << radial.transpose();
    // The local plane sits inside the sphere by about half the sagitta r^2 / (2R) = 0.2 mm.
    const double inside = (on_surface - t.point).dot(radial);
    EXPECT_GT(inside, 0.03);
    EXPECT_LT(inside, 0.2);
    EXPECT_LT((t.point - on_surface).cross(radial).norm(), 0.05);  // projected along the normal
    expectFrameConvention(t);
    // A normal of the upper hemisphere seen from above points towards the camera.
    EXPECT_GT(t.normal.dot(camera - t.point), 0);
  }
}

TEST(PickedPoint, XAxisFallsBackToYNearTheCloudXAxis) {
  // Surface normal along the cloud x axis: x of the target comes from the cloud's y.
  std::vector<Eigen::Vector3d> pts;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) pts.emplace_back(10, i * 0.5, j * 0.5);
  const PickedTarget t =
      pickedPointTarget(pts, Eigen::Vector3d(11, 0, 0), Eigen::Vector3d(50, 0, 0));
  EXPECT_LT((t.normal - Eigen::Vector3d::UnitX()).norm(), 1e-9);
  EXPECT_LT((t.point - Eigen::Vector3d(10, 0, 0)).norm(), 1e-9);
  EXPECT_LT((t.T_frame_target.linear().col(0) - Eigen::Vector3d::UnitY()).norm(), 1e-9);
  expectFrameConvention(t);
}

TEST(PickedPoint, Errors) {
  const Eigen::Vector3d origin(0, 0, 0), n = Eigen::Vector3d::UnitZ();
  const auto pts = noisyPlane(origin, n, 0.01, 0, 1);
  const Eigen::Vector3d cam(0, 0, 500);
  // A sparse cloud: a picked point with only 3 points within 1.2 mm.
  const std::vector<Eigen::Vector3d> sparse = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 0},
                                               {7, 0, 0}, {0, 7, 0}, {9, 9, 0}};
  expectThrowWith<std::runtime_error>([&] { pickedPointTarget(sparse, origin, cam, 1.2); },
                                      {"only 3 points", "within 1.20 mm", "need at least 6"});
  // Picked far from the surface: nothing near it.
  expectThrowWith<std::runtime_error>(
      [&] { pickedPointTarget(pts, Eigen::Vector3d(0, 0, 50), cam); }, {"only 0 points"});
  // One scan line: collinear.
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 20; ++i) line.emplace_back(i * 0.3, 0, 0);
  expectThrowWith<std::runtime_error>(
      [&] {
        pickedPointTarget(line, {1, 0, 0}, cam);
      },
      {"collinear"});
  // The viewpoint in the (exact) surface plane: which side is out is undefined.
  const auto exact = noisyPlane(origin, n, 0, 0, 1);
  expectThrowWith<std::runtime_error>(
      [&] { pickedPointTarget(exact, origin, Eigen::Vector3d(100, 0, 0)); },
      {"viewpoint", "lies on the surface plane"});
  expectThrowWith<std::invalid_argument>([&] { pickedPointTarget(pts, origin, cam, 0); },
                                         {"radius_mm"});
  expectThrowWith<std::invalid_argument>([&] { pickedPointTarget(pts, origin, cam, NAN); },
                                         {"radius_mm"});
  expectThrowWith<std::invalid_argument>(
      [&] { pickedPointTarget(pts, Eigen::Vector3d(NAN, 0, 0), cam); }, {"picked point"});
  expectThrowWith<std::invalid_argument>(
      [&] { pickedPointTarget(pts, origin, Eigen::Vector3d(0, INFINITY, 0)); }, {"viewpoint"});
  // Non-finite cloud points are skipped, not fatal.
  auto holes = pts;
  holes.push_back(Eigen::Vector3d::Constant(NAN));
  EXPECT_NO_THROW(pickedPointTarget(holes, origin, cam));
}

}  // namespace
}  // namespace stria
