#include "core/target/prism_corner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/target/plane_regions.h"
#include "core/target/point_grid.h"
#include "tests/target/prism_scene.h"

namespace stria {
namespace {

using test::kDeg;

TEST(PrismTargetFrame, CanonicalPrism) {
  // Prism frame of prism_scene.h: near end face at x = 0, apex ridge at z = H along +x.
  const Eigen::Vector3d n_left = Eigen::Vector3d(0, -40, 30).normalized();
  const Eigen::Vector3d n_right = Eigen::Vector3d(0, 40, 30).normalized();
  const Eigen::Vector3d n_end(-1, 0, 0), vertex(0, 0, 40);
  bool a_left = false;
  const Pose T = prismTargetFrame(n_left, n_right, n_end, vertex, &a_left);
  EXPECT_TRUE(a_left);
  EXPECT_LT((T.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_LT((T.translation() - vertex).norm(), 1e-12);
  // Same frame whatever the order of the slanted faces; the flag follows the order.
  const Pose U = prismTargetFrame(n_right, n_left, n_end, vertex, &a_left);
  EXPECT_FALSE(a_left);
  EXPECT_LT((U.linear() - T.linear()).norm(), 1e-12);
  // The far end: x turns round, z stays up, y = z x x.
  const Pose F = prismTargetFrame(n_left, n_right, Eigen::Vector3d(1, 0, 0), vertex, &a_left);
  EXPECT_TRUE(F.linear().col(0).isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(F.linear().col(1).isApprox(Eigen::Vector3d(0, -1, 0)));
  EXPECT_TRUE(F.linear().col(2).isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_FALSE(a_left);  // seen from the far end, the prism's -y face is on the target's +y
  EXPECT_THROW(prismTargetFrame(n_left, n_left, n_end, vertex, nullptr), std::invalid_argument);
}

PlaneRegion regionOn(const Eigen::Vector3d& o, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                     double su, double sv, bool triangle) {
  PlaneRegion r;
  for (double a = 0.5; a < su; a += 1.5)
    for (double b = 0.5; b < sv; b += 1.5)
      if (!triangle || a / su + b / sv <= 1) r.points.push_back(o + a * u + b * v);
  const PlaneFit f = fitPlane(r.points);
  r.plane = f.plane;
  r.centroid = f.centroid;
  return r;
}

// Ideal regions of the prism corner at the near end, in the prism frame.
std::vector<PlaneRegion> idealCorner(double W, double H, double L) {
  const Eigen::Vector3d apex(0, 0, H), x(1, 0, 0);
  const Eigen::Vector3d down_left = Eigen::Vector3d(0, -W / 2, -H).normalized();
  const Eigen::Vector3d down_right = Eigen::Vector3d(0, W / 2, -H).normalized();
  const double S = std::hypot(W / 2, H);
  std::vector<PlaneRegion> r;
  r.push_back(regionOn(apex, x, down_left, L, S, false));
  r.push_back(regionOn(apex, x, down_right, L, S, false));
  // End face triangle: from the base corners up to the apex.
  PlaneRegion end;
  for (double y = -W / 2; y <= W / 2; y += 1.5)
    for (double z = 0.5; z < H; z += 1.5)
      if (std::abs(y) <= (H - z) * W / (2 * H)) end.points.emplace_back(0, y, z);
  const PlaneFit f = fitPlane(end.points);
  end.plane = f.plane;
  end.centroid = f.centroid;
  r.push_back(end);
  return r;
}

TEST(EvaluateCorners, IdealPrismIsValidAndWrongSpecsSayWhy) {
  const auto regions = idealCorner(60, 40, 80);
  PrismLocateOptions o;
  int valid = 0;
  for (const auto& c : evaluateCorners(regions, o)) {
    if (!c.valid()) continue;
    ++valid;
    EXPECT_EQ(c.regions[0], 0);  // left
    EXPECT_EQ(c.regions[1], 1);
    EXPECT_EQ(c.regions[2], 2);
    EXPECT_LT((c.vertex - Eigen::Vector3d(0, 0, 40)).norm(), 1e-9);
    EXPECT_LT((c.T_frame_target.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
    for (const auto& p : c.planes) EXPECT_LT(p.signedDistance(Eigen::Vector3d(20, 0, 10)), 0);
  }
  EXPECT_EQ(valid, 1);  // only one role assignment fits

  // Longer spec: the faces are shorter than it, tolerated (soft) down to half.
  o.prism = {60, 40, 120};
  int soft = 0;
  for (const auto& c : evaluateCorners(regions, o))
    if (c.valid()) soft += !c.notes.empty();
  EXPECT_EQ(soft, 1);
  // Shorter spec: the faces are longer than it allows: a hard failure naming the extent.
  o.prism = {60, 40, 50};
  for (const auto& c : evaluateCorners(regions, o)) {
    EXPECT_FALSE(c.valid());
    if (c.severity == 0) {
      ASSERT_FALSE(c.failures.empty());
      EXPECT_NE(c.failures[0].find("along the ridge, spec 50.0 mm"), std::string::npos)
          << c.failures[0];
    }
  }
  // Other angles: severity 1 and the angle in the message.
  o.prism = {40, 40, 80};
  for (const auto& c : evaluateCorners(regions, o, false)) {
    EXPECT_FALSE(c.valid());
    EXPECT_GE(c.severity, 1);
  }
}

TEST(EvaluateCorners, TableIsNeverAFace) {
  // An equilateral cross-section: table and slanted-face normals are at 60 deg like the two
  // slanted faces', so only convexity and extents keep the table out.
  const double W = 60, H = 30 * std::sqrt(3.0), L = 80;
  auto regions = idealCorner(W, H, L);
  PlaneRegion table;
  for (double x = -100; x <= 180; x += 2)
    for (double y = -120; y <= 120; y += 2)
      if (x < 0 || x > L || std::abs(y) > W / 2) table.points.emplace_back(x, y, 0);
  const PlaneFit f = fitPlane(table.points);
  table.plane = f.plane;
  table.centroid = f.centroid;
  regions.push_back(table);
  PrismLocateOptions o;
  o.prism = {W, H, L};
  int valid = 0;
  for (const auto& c : evaluateCorners(regions, o)) {
    if (!c.valid()) continue;
    ++valid;
    for (int r : c.regions) EXPECT_NE(r, 3) << "the table was taken for a prism face";
  }
  EXPECT_EQ(valid, 1);
}

TEST(PlaneRegions, TableAndBoxSplitIntoRegions) {
  test::ScanOptions scan;
  scan.outlier_fraction = 0.01;
  scan.T_cloud_world = test::arbitraryPose();
  const Pose& T = scan.T_cloud_world;
  const std::vector<test::Solid> solids = {
      test::boxSolid(50, 40, 35, test::yawAt(-40, 60, 20 * kDeg)),
      test::boxSolid(50, 40, 35, test::yawAt(60, -40, -10 * kDeg))};
  const auto cloud = test::scanScene(solids, scan);
  PlaneRegionOptions o;  // 2 mm voxels on a 1 mm cloud: about 4 points per sample
  const PlaneRegions r = extractPlaneRegions(cloud, o);
  ASSERT_GE(r.regions.size(), 5u);
  EXPECT_EQ(r.input_points, cloud.size());
  EXPECT_LT(r.sampled_points, cloud.size() / 3);
  EXPECT_GE(r.spacing_mm, o.voxel_mm);
  const Eigen::Vector3d up = T.linear() * Eigen::Vector3d::UnitZ();
  // Largest first: the table.
  EXPECT_EQ(r.regions[0].plane_index, 0);
  EXPECT_GT(std::abs(r.regions[0].plane.normal.dot(up)), std::cos(0.05 * kDeg));
  EXPECT_NEAR(r.regions[0].plane.signedDistance(T * Eigen::Vector3d(10, 20, 0)), 0, 0.05);
  // The two box tops (35 mm, same plane): one RANSAC plane, two regions.
  int tops = 0, top_plane = -1;
  for (const auto& reg : r.regions)
    if (std::abs(reg.plane.normal.dot(up)) > 0.999 &&
        std::abs(reg.plane.signedDistance(T * Eigen::Vector3d(0, 0, 35))) < 0.1) {
      ++tops;
      if (top_plane >= 0) {
        EXPECT_EQ(reg.plane_index, top_plane);
      }
      top_plane = reg.plane_index;
      EXPECT_LT(reg.rms_mm, o.inlier_mm / 4);
    }
  EXPECT_EQ(tops, 2);
  // Box sides touch the table region.
  int touching = 0;
  for (int a : r.regions[0].adjacent) touching += a > 0;
  EXPECT_GE(touching, 2);
  EXPECT_THROW(extractPlaneRegions(cloud, PlaneRegionOptions{0, 0.5, 20, 10, 30, 1}),
               std::invalid_argument);
}

TEST(PointGrid, NeighboursMatchBruteForce) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-20, 20);
  std::vector<Eigen::Vector3d> pts(3000);
  for (auto& p : pts) p = Eigen::Vector3d(u(rng), u(rng), u(rng));
  const PointGrid grid(pts, 2.0);
  for (double radius : {1.0, 2.0, 4.5}) {
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d q(u(rng), u(rng), u(rng));
      std::vector<int> found, expected;
      grid.forEachWithin(q, radius, [&](int i) { found.push_back(i); });
      for (size_t i = 0; i < pts.size(); ++i)
        if ((pts[i] - q).norm() <= radius) expected.push_back(static_cast<int>(i));
      std::sort(found.begin(), found.end());
      EXPECT_EQ(found, expected);
    }
  }
  // Voxel centroids: one per occupied voxel, each the mean of its points.
  const std::vector<Eigen::Vector3d> two = {{0.1, 0.1, 0.1}, {0.3, 0.5, 0.7}, {5.5, 0, 0}};
  const auto ds = voxelDownsample(two, 1.0);
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_TRUE(ds[0].isApprox(Eigen::Vector3d(0.2, 0.3, 0.4)));
  EXPECT_TRUE(ds[1].isApprox(Eigen::Vector3d(5.5, 0, 0)));
  EXPECT_THROW(PointGrid(pts, 0), std::invalid_argument);
  EXPECT_THROW(voxelDownsample({{NAN, 0, 0}}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace stria
