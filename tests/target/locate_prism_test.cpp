#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/target/prism.h"
#include "tests/target/prism_scene.h"

namespace stria {
namespace {

using test::kDeg;

// The default scene: a 60 x 40 x 80 prism near the table centre, a 50 x 40 x 35 box beside it,
// camera and laser on the prism's near-end side, everything moved to an arbitrary cloud frame.
struct Scene {
  test::PrismTruth prism = test::placePrism(60, 40, 80, 0, 0, 10 * kDeg);
  std::vector<test::Solid> solids;
  test::ScanOptions scan;
  bool box = true;
  bool far_end = false;

  Scene() { scan.T_cloud_world = test::arbitraryPose(); }
  std::vector<Eigen::Vector3d> cloud() {
    solids.clear();
    solids.push_back(test::prismSolid(prism.W, prism.H, prism.L, prism.T_world_prism));
    if (box) solids.push_back(test::boxSolid(50, 40, 35, test::yawAt(-40, 115, 20 * kDeg)));
    return test::scanScene(solids, scan);
  }
  Pose truth() const { return scan.T_cloud_world * prism.T_world_target(far_end); }
};

struct Errors {
  double vertex_mm;
  Eigen::Vector3d axes_deg;
};

Errors errorsOf(const PrismLocation& loc, const Pose& truth) {
  return {(loc.vertex - truth.translation()).norm(),
          test::axisErrors(loc.T_frame_target, truth) / kDeg};
}

::testing::AssertionResult within(const Errors& e, double vertex_mm, double axis_deg) {
  if (e.vertex_mm <= vertex_mm && e.axes_deg.maxCoeff() <= axis_deg)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "vertex error " << e.vertex_mm << " mm (limit " << vertex_mm << "), axis errors "
         << e.axes_deg.transpose() << " deg (limit " << axis_deg << ")";
}

TEST(LocatePrism, VertexAndFrameAtLowNoise) {
  Scene s;
  const auto cloud = s.cloud();
  const PrismLocation loc = locatePrism(cloud);
  const Errors e = errorsOf(loc, s.truth());
  std::cout << "[ measured ] " << cloud.size() << " points, noise 0.05 mm, spacing 1 mm: vertex "
            << e.vertex_mm << " mm, axes " << e.axes_deg.transpose() << " deg, ridge "
            << loc.ridge_length_mm << " mm\n";
  EXPECT_TRUE(within(e, 0.05, 0.2));
  EXPECT_NEAR(loc.T_frame_target.linear().determinant(), 1, 1e-12);
  EXPECT_LT((loc.T_frame_target.translation() - loc.vertex).norm(), 1e-12);
  EXPECT_NEAR(loc.ridge_length_mm, 80, 3);
  for (const auto& w : loc.warnings) ADD_FAILURE() << "unexpected warning: " << w;

  // Roles, outward normals and rms of the three planes, against the true faces.
  ASSERT_EQ(loc.planes.size(), 3u);
  const Pose T_cloud_prism = s.scan.T_cloud_world * s.prism.T_world_prism;
  const Eigen::Matrix3d R = T_cloud_prism.linear();
  const Eigen::Vector3d n_left = R * Eigen::Vector3d(0, -40, 30).normalized();
  const Eigen::Vector3d n_right = R * Eigen::Vector3d(0, 40, 30).normalized();
  const Eigen::Vector3d n_end = R * Eigen::Vector3d(-1, 0, 0);
  EXPECT_EQ(loc.planes[0].role, "face_left");
  EXPECT_EQ(loc.planes[1].role, "face_right");
  EXPECT_EQ(loc.planes[2].role, "end");
  EXPECT_GT(loc.planes[0].plane.normal.dot(n_left), std::cos(0.1 * kDeg));
  EXPECT_GT(loc.planes[1].plane.normal.dot(n_right), std::cos(0.1 * kDeg));
  EXPECT_GT(loc.planes[2].plane.normal.dot(n_end), std::cos(0.1 * kDeg));
  for (const auto& p : loc.planes) {
    EXPECT_NEAR(p.rms_mm, std::sqrt(3.0) * 0.05 / std::sqrt(3.0), 0.01) << p.role;
    EXPECT_GT(p.inliers, 500) << p.role;
    EXPECT_NEAR(p.plane.signedDistance(loc.vertex), 0, 1e-9) << p.role;
  }
  // The target's z is up from the table; the prism's centre is on the target's +x side, below.
  const Eigen::Vector3d centre = T_cloud_prism * Eigen::Vector3d(40, 0, 10);
  const Eigen::Vector3d c_t = loc.T_frame_target.inverse() * centre;
  EXPECT_NEAR(c_t.x(), 40, 0.1);
  EXPECT_NEAR(c_t.z(), -30, 0.1);
}

TEST(LocatePrism, SeveralYawsAndNoiseLevels) {
  struct Case {
    double yaw_deg, noise_mm, spacing_mm, vertex_mm, axis_deg;
  };
  for (const Case c : {Case{-40, 0.05, 1.0, 0.05, 0.2}, Case{-15, 0.05, 1.0, 0.05, 0.2},
                       Case{25, 0.05, 1.0, 0.05, 0.2}, Case{40, 0.05, 1.0, 0.05, 0.2},
                       Case{0, 0.02, 0.5, 0.05, 0.2}, Case{30, 0.1, 1.3, 0.1, 0.3}}) {
    Scene s;
    s.prism = test::placePrism(60, 40, 80, 0, -10, c.yaw_deg * kDeg);
    s.scan.noise_mm = c.noise_mm;
    s.scan.spacing_mm = c.spacing_mm;
    s.scan.seed = static_cast<uint64_t>(100 + c.yaw_deg);
    const auto cloud = s.cloud();
    const PrismLocation loc = locatePrism(cloud);
    const Errors e = errorsOf(loc, s.truth());
    std::cout << "[ measured ] yaw " << c.yaw_deg << " deg, noise " << c.noise_mm << " mm, spacing "
              << c.spacing_mm << " mm (" << cloud.size() << " points): vertex " << e.vertex_mm
              << " mm, axes " << e.axes_deg.transpose() << " deg\n";
    EXPECT_TRUE(within(e, c.vertex_mm, c.axis_deg)) << "yaw " << c.yaw_deg;
    EXPECT_NEAR(loc.ridge_length_mm, 80, 3) << "yaw " << c.yaw_deg;
  }
}

TEST(LocatePrism, FarEndFaceVisible) {
  Scene s;
  // Turned around: the camera now sees the end face at the prism's x = L.
  s.prism = test::placePrism(60, 40, 80, 0, 0, 190 * kDeg);
  s.far_end = true;
  const PrismLocation loc = locatePrism(s.cloud());
  EXPECT_TRUE(within(errorsOf(loc, s.truth()), 0.05, 0.2));
  // And it is not the near end (which the scanner cannot see).
  EXPECT_GT(
      (loc.vertex - s.scan.T_cloud_world * s.prism.T_world_target(false).translation()).norm(), 70);
}

TEST(LocatePrism, PicksThePrismMatchingTheSpec) {
  // Beside the 60 x 40 x 80 prism: a box and a half-size prism of the same angles.
  Scene s;
  const test::PrismTruth small = test::placePrism(30, 20, 40, 10, -100, -20 * kDeg);
  const auto cloud = [&] {
    s.solids = {test::prismSolid(60, 40, 80, s.prism.T_world_prism),
                test::prismSolid(30, 20, 40, small.T_world_prism),
                test::boxSolid(50, 40, 35, test::yawAt(-40, 115, 20 * kDeg))};
    return test::scanScene(s.solids, s.scan);
  }();
  const PrismLocation big = locatePrism(cloud);
  EXPECT_TRUE(within(errorsOf(big, s.truth()), 0.05, 0.2));

  PrismLocateOptions o;
  o.prism = {30, 20, 40};
  const PrismLocation found = locatePrism(cloud, o);
  EXPECT_TRUE(
      within(errorsOf(found, s.scan.T_cloud_world * small.T_world_target(false)), 0.05, 0.3));
}

TEST(LocatePrism, ShadowBandHolesAndAShortRidge) {
  Scene s;
  const Pose T_prism_world = s.prism.T_world_prism.inverse();
  // A 12 mm band across the prism without points (missed scan frames: bridged), the prism beyond
  // 50 mm from the near end outside the scan, and holes in the table.
  s.scan.drop = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = T_prism_world * p;
    if ((q.x() > 20 && q.x() < 32) || (q.x() > 50 && q.z() > 0.5)) return true;
    return std::fmod(std::abs(p.x() + 300), 37) < 4 && std::fmod(std::abs(p.y() + 300), 41) < 4;
  };
  const PrismLocation loc = locatePrism(s.cloud());
  EXPECT_TRUE(within(errorsOf(loc, s.truth()), 0.05, 0.2));
  EXPECT_NEAR(loc.ridge_length_mm, 50, 2);
  bool warned = false;
  for (const auto& w : loc.warnings) warned |= w.find("ridge measures") != std::string::npos;
  EXPECT_TRUE(warned) << "no warning about the 50 mm ridge";
}

TEST(LocatePrism, EdgeBiasIsTrimmed) {
  Scene s;
  // Points within 2 mm of every prism edge pulled 0.1 mm towards the camera.
  s.scan.edge_bias_mm = 0.1;
  s.scan.edge_band_mm = 2;
  const auto cloud = s.cloud();
  const Errors trimmed = errorsOf(locatePrism(cloud), s.truth());
  PrismLocateOptions no_trim;
  no_trim.edge_trim_mm = 0;
  const Errors untrimmed = errorsOf(locatePrism(cloud, no_trim), s.truth());
  std::cout << "[ measured ] 0.1 mm edge bias: vertex error " << trimmed.vertex_mm
            << " mm trimmed, " << untrimmed.vertex_mm << " mm untrimmed\n";
  EXPECT_TRUE(within(trimmed, 0.05, 0.2));
  EXPECT_GT(untrimmed.vertex_mm, 2 * trimmed.vertex_mm);
}

TEST(LocatePrism, DeterministicAndOrderIndependentEnough) {
  Scene s;
  auto cloud = s.cloud();
  const PrismLocation a = locatePrism(cloud), b = locatePrism(cloud);
  EXPECT_EQ(a.vertex, b.vertex);
  std::reverse(cloud.begin(), cloud.end());
  const PrismLocation c = locatePrism(cloud);
  EXPECT_LT((c.vertex - a.vertex).norm(), 0.01);
}

TEST(LocatePrism, ErrorWhenThePrismIsAbsent) {
  Scene s;
  s.solids = {test::boxSolid(50, 40, 35, test::yawAt(-40, 115, 20 * kDeg)),
              test::boxSolid(70, 60, 45, test::yawAt(30, -20, -30 * kDeg))};
  const auto cloud = test::scanScene(s.solids, s.scan);
  const std::string msg = test::expectThrowWith<std::runtime_error>(
      [&] { locatePrism(cloud); }, {"no corner matching the 60 x 40 x 80 mm prism", "planes",
                                    "angle between the slanted faces' normals", "expected 106.3"});
  std::cout << "[ message  ] " << msg << "\n";
  // A bare table: one region only.
  s.solids.clear();
  test::expectThrowWith<std::runtime_error>([&] { locatePrism(test::scanScene({}, s.scan)); },
                                            {"only 1 planes", "a corner needs 3"});
}

TEST(LocatePrism, ErrorWhenTheSpecIsWrong) {
  Scene s;
  const auto cloud = s.cloud();
  PrismLocateOptions o;
  o.prism = parsePrismSpec("100x20x80");
  const std::string msg = test::expectThrowWith<std::runtime_error>(
      [&] { locatePrism(cloud, o); },
      {"100 x 20 x 80 mm", "angle between the slanted faces' normals 106.", "expected 43.6"});
  std::cout << "[ message  ] " << msg << "\n";
  // Right angles, wrong size: the faces are larger than the spec allows.
  o.prism = {45, 30, 60};
  const std::string size_msg = test::expectThrowWith<std::runtime_error>(
      [&] { locatePrism(cloud, o); },
      {"face_left #", "along the ridge, spec 60.0 mm (tolerance 6.0)"});
  std::cout << "[ message  ] " << size_msg << "\n";
}

TEST(LocatePrism, InputAndOptionErrors) {
  std::vector<Eigen::Vector3d> few(99, Eigen::Vector3d(1, 2, 3));
  few.push_back(Eigen::Vector3d::Constant(NAN));
  for (int i = 0; i < 10; ++i) few.push_back(Eigen::Vector3d::Constant(NAN));
  test::expectThrowWith<std::invalid_argument>([&] { locatePrism(few); },
                                               {"at least 100 valid points, got 99"});
  Scene s;
  const auto cloud = s.cloud();
  PrismLocateOptions o;
  o.inlier_mm = 0;
  test::expectThrowWith<std::invalid_argument>([&] { locatePrism(cloud, o); }, {"inlier_mm"});
  o = {};
  o.prism.length_mm = -1;
  test::expectThrowWith<std::invalid_argument>([&] { locatePrism(cloud, o); },
                                               {"prism", "length_mm"});
}

TEST(LocatePrism, ProgressReportsAndCancels) {
  Scene s;
  const auto cloud = s.cloud();
  std::vector<double> fractions;
  locatePrism(cloud, {}, [&](double f, std::string_view) {
    fractions.push_back(f);
    return true;
  });
  ASSERT_GE(fractions.size(), 5u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.front(), 0);
  EXPECT_EQ(fractions.back(), 1);
  int calls = 0;
  EXPECT_THROW(locatePrism(cloud, {}, [&](double, std::string_view) { return ++calls < 4; }),
               Cancelled);
  EXPECT_EQ(calls, 4);
}

TEST(LocatePrism, RuntimeOn200kPoints) {
  Scene s;
  s.scan.spacing_mm = 0.75;
  s.scan.table_half_x = 170;
  const auto cloud = s.cloud();
  ASSERT_GT(cloud.size(), 190000u);
  const auto t0 = std::chrono::steady_clock::now();
  const PrismLocation loc = locatePrism(cloud);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[ measured ] locatePrism on " << cloud.size() << " points: " << seconds
            << " s, vertex error " << errorsOf(loc, s.truth()).vertex_mm << " mm\n";
  EXPECT_TRUE(within(errorsOf(loc, s.truth()), 0.05, 0.2));
#ifdef NDEBUG
  EXPECT_LT(seconds, 2.0);  // optimised builds only; typically a few tenths
#endif
}

TEST(LocatePrism, ClutteredTable) {
  // Seven boxes around the prism: more planes in the scene than max_planes, which counts per
  // object once the table is out.
  Scene s;
  s.box = false;
  s.solids = {test::prismSolid(60, 40, 80, s.prism.T_world_prism)};
  const double pos[7][3] = {{-40, 115, 20},  {80, 100, -15}, {110, -20, 40}, {60, -120, 5},
                            {-90, -110, 30}, {-120, 60, 60}, {-130, -20, 10}};
  for (const auto& p : pos)
    s.solids.push_back(test::boxSolid(45, 40, 30 + p[2] / 3, test::yawAt(p[0], p[1], p[2] * kDeg)));
  const PrismLocation loc = locatePrism(test::scanScene(s.solids, s.scan));
  EXPECT_TRUE(within(errorsOf(loc, s.truth()), 0.05, 0.2));
}

TEST(LocatePrism, BoxAgainstTheFaceNearTheCorner) {
  // A 20 mm high block against the right face's base from the corner end to mid-length hides
  // the lower half of that face there (a clamp, say).
  Scene s;
  Pose T_prism_block = Pose::Identity();
  T_prism_block.translation() = Eigen::Vector3d(25, 30 + 15, 0);
  s.solids = {test::prismSolid(60, 40, 80, s.prism.T_world_prism),
              test::boxSolid(50, 30, 20, s.prism.T_world_prism * T_prism_block)};
  const PrismLocation loc = locatePrism(test::scanScene(s.solids, s.scan));
  EXPECT_TRUE(within(errorsOf(loc, s.truth()), 0.05, 0.2));
}

TEST(LocatePrism, RandomScenes) {
  // Random prism pose, sensor pose, noise, density (sparser on oblique faces), outliers and
  // clutter, including blocks against the prism. Scenes where a target face is seen or lit at
  // more than ~80 deg from its normal are left out: the scanner would not see that face.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> U(0, 1);
  auto uni = [&](double a, double b) { return a + (b - a) * U(rng); };
  int tried = 0;
  while (tried < 10) {
    const bool far = U(rng) < 0.3;
    Scene s;
    s.far_end = far;
    s.prism = test::placePrism(60, 40, 80, uni(-40, 40), uni(-40, 40),
                               (uni(-60, 60) + (far ? 180 : 0)) * kDeg);
    s.scan.noise_mm = uni(0.02, 0.06);
    s.scan.spacing_mm = uni(0.7, 1.3);
    s.scan.outlier_fraction = uni(0, 0.03);
    s.scan.incidence_density = U(rng) < 0.5;
    s.scan.camera = Eigen::Vector3d(uni(-450, -250), uni(-120, 120), uni(550, 850));
    s.scan.laser = s.scan.camera + Eigen::Vector3d(uni(-50, 50), uni(-250, 250), uni(-50, 50));
    s.scan.seed = static_cast<uint64_t>(tried + 1);
    Eigen::Quaterniond q(uni(-1, 1), uni(-1, 1), uni(-1, 1), uni(-1, 1));
    s.scan.T_cloud_world.linear() = q.normalized().toRotationMatrix();
    s.scan.T_cloud_world.translation() = Eigen::Vector3d(uni(-200, 200), uni(-200, 200), 800);
    s.solids = {test::prismSolid(60, 40, 80, s.prism.T_world_prism)};
    const Eigen::Vector3d centre = s.prism.T_world_prism * Eigen::Vector3d(40, 0, 0);
    for (int b = 0; b < 3; ++b) {
      const double a = (uni(0, 120) + 120 * b) * kDeg, d = uni(100, 140);
      s.solids.push_back(
          test::boxSolid(uni(30, 60), uni(30, 60), uni(15, 60),
                         test::yawAt(centre.x() + d * std::cos(a), centre.y() + d * std::sin(a),
                                     uni(0, 90) * kDeg)));
    }
    if (U(rng) < 0.3) {
      Pose T_prism_block = Pose::Identity();
      T_prism_block.translation() = Eigen::Vector3d(uni(25, 55), 45, 0);
      s.solids.push_back(test::boxSolid(50, 30, 20, s.prism.T_world_prism * T_prism_block));
    }
    bool seen = true;
    for (int f : {0, 1, far ? 3 : 2}) {
      const test::Polygon& face = s.solids[0].faces[f];
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& v : face.v) c += v / static_cast<double>(face.v.size());
      for (const Eigen::Vector3d& e : {s.scan.camera, s.scan.laser})
        seen &= face.n.dot((e - c).normalized()) > 0.17;
    }
    if (!seen) continue;
    ++tried;
    SCOPED_TRACE("random scene " + std::to_string(tried));
    const PrismLocation loc = locatePrism(test::scanScene(s.solids, s.scan));
    EXPECT_TRUE(within(errorsOf(loc, s.truth()), 0.05, 0.2));
  }
}

}  // namespace
}  // namespace stria
