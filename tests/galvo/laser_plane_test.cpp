#include "core/galvo/laser_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "tests/galvo/galvo_synth.h"

namespace stria {
namespace {

using test::kDeg;
using test::SynthGalvo;

using test::expectThrowWith;

TEST(LaserPlane, VoltageLabel) {
  EXPECT_EQ(voltageLabel(1.25), "voltage +1.250 V");
  EXPECT_EQ(voltageLabel(-5), "voltage -5.000 V");
}

TEST(LaserPlane, FitsTheTruePlane) {
  SynthGalvo g = SynthGalvo::paperRig(2.0);
  g.jitter_rad = 0;
  std::mt19937_64 rng(1);
  const LaserPlaneObservation obs = test::observe(g, 2.5, rng);
  const LaserPlaneFit fit = fitLaserPlane(obs);
  EXPECT_EQ(fit.voltage, 2.5);
  EXPECT_EQ(fit.points, 4 * 251);
  EXPECT_EQ(fit.inliers, fit.points);
  EXPECT_EQ(fit.poses, 4);
  EXPECT_EQ(fit.inlier_indices.size(), static_cast<size_t>(fit.inliers));
  EXPECT_NEAR(fit.rms_mm, 0.02, 0.002);
  const auto e = test::planeError(fit.plane, g, 2.5);
  EXPECT_LT(e.angle_rad, 0.005 * kDeg);
  EXPECT_LT(e.offset_mm, 0.01);
}

TEST(LaserPlane, RejectsGrossOutliers) {
  SynthGalvo g = SynthGalvo::paperRig(0.0);
  g.jitter_rad = 0;
  std::mt19937_64 rng(2);
  test::SynthOptions so;
  so.outlier_fraction = 0.05;
  const LaserPlaneObservation obs = test::observe(g, -3, rng, so);
  const LaserPlaneFit fit = fitLaserPlane(obs);
  const Plane truth = g.truePlane(-3);
  int outliers = 0;
  for (const auto& p : obs.points_cam) outliers += std::abs(truth.signedDistance(p)) > 1.0;
  EXPECT_GT(outliers, 30);
  EXPECT_EQ(fit.inliers, fit.points - outliers);  // exactly the outliers are gone
  for (int i : fit.inlier_indices) EXPECT_LT(std::abs(truth.signedDistance(obs.points_cam[i])), 1);
  const auto e = test::planeError(fit.plane, g, -3);
  EXPECT_LT(e.angle_rad, 0.005 * kDeg);
  EXPECT_LT(e.offset_mm, 0.01);
}

TEST(LaserPlane, OnePoseIsAClearError) {
  const SynthGalvo g = SynthGalvo::paperRig(0.0);
  std::mt19937_64 rng(3);
  test::SynthOptions so;
  so.poses = 1;
  const LaserPlaneObservation obs = test::observe(g, 1.25, rng, so);
  expectThrowWith<std::invalid_argument>(
      [&] { fitLaserPlane(obs); },
      "voltage +1.250 V: stripe points from only 1 board pose; at least 2 are needed");
  // Two pose indices, but the second pose's points are all gross outliers.
  LaserPlaneObservation bad = obs;
  std::mt19937_64 rng2(4);
  const LaserPlaneObservation other = test::observe(g, 1.25, rng2, so);
  for (size_t i = 0; i < 20; ++i) {
    bad.points_cam.push_back(other.points_cam[i * 10] + Eigen::Vector3d(0, 0, 50 + i));
    bad.pose_index.push_back(1);
  }
  expectThrowWith<std::invalid_argument>([&] { fitLaserPlane(bad); },
                                         "voltage +1.250 V: after outlier rejection");
}

TEST(LaserPlane, MalformedObservationsAreClearErrors) {
  const SynthGalvo g = SynthGalvo::paperRig(0.0);
  std::mt19937_64 rng(5);
  LaserPlaneObservation obs = test::observe(g, -0.5, rng);
  LaserPlaneObservation sizes = obs;
  sizes.pose_index.pop_back();
  expectThrowWith<std::invalid_argument>([&] { fitLaserPlane(sizes); },
                                         "voltage -0.500 V: 1004 stripe points but 1003 pose");
  LaserPlaneObservation nan = obs;
  nan.points_cam[7].x() = NAN;
  expectThrowWith<std::invalid_argument>([&] { fitLaserPlane(nan); }, "stripe point 7");
  expectThrowWith<std::invalid_argument>([&] { fitLaserPlane(obs, 0); }, "inlier_threshold_mm");
  LaserPlaneObservation empty;
  empty.voltage = 3;
  expectThrowWith<std::invalid_argument>([&] { fitLaserPlane(empty); },
                                         "voltage +3.000 V: stripe points from only 0 board poses");
}

TEST(LaserPlane, CollinearStripesAreAClearError) {
  SynthGalvo g = SynthGalvo::paperRig(0.0);
  g.jitter_rad = 0;
  std::mt19937_64 rng(6);
  test::SynthOptions so;
  so.poses = 1;
  LaserPlaneObservation obs = test::observe(g, 0, rng, so);
  // The "second pose" saw the very same line.
  const size_t n = obs.points_cam.size();
  for (size_t i = 0; i < n; ++i) {
    obs.points_cam.push_back(obs.points_cam[i]);
    obs.pose_index.push_back(1);
  }
  expectThrowWith<std::invalid_argument>([&] { fitLaserPlane(obs); },
                                         "voltage +0.000 V: the stripes of the board poses lie on");
}

}  // namespace
}  // namespace stria
