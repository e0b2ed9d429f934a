// The fixed-laser virtual rig (`galvo: none`, resources/rigs/fixed-laser.yaml) end to end: the
// simulator writes a laser/ set and plain plates under the line; `calibrate laser` finds the
// laser plane and `scan` triangulates each plate's line with it. The calibration file holds the
// TRUE camera, so the laser step and triangulation are what is under test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/ops/calibrate_laser.h"
#include "core/ops/scan.h"
#include "core/ops/simulate.h"
#include "core/sim/ground_truth.h"
#include "core/sim/rig.h"
#include "support/test_support.h"
#include "support/true_camera.h"

namespace stria::ops {
namespace {

namespace fs = std::filesystem;

TEST(FixedLaserRig, ThePlaneAndThreePlatesMatchTheTruth) {
  test::TempDir tmp("stria-fixed-rig");
  SimulateOptions s;
  s.rig = sim::builtinRig("fixed-laser");
  s.out_dir = tmp / "session";
  s.camera_views = 0;
  s.galvo_poses = 4;  // the laser set's board poses
  s.handeye_poses = 0;
  s.scan_steps = 2;  // any sweep: a fixed laser gets the three plates instead
  const SimulateResult sr = simulate(s);
  EXPECT_EQ(sr.laser_images, 8);
  EXPECT_EQ(sr.plates, 3);
  EXPECT_EQ(sr.galvo_images, 0);
  EXPECT_FALSE(fs::exists(tmp / "session" / "galvo"));

  test::writeTrueCameraCalibration(tmp / "camera.yaml", s.rig.camera.model);
  CalibrateLaserOptions lo;
  lo.calib = tmp / "camera.yaml";
  lo.session = tmp / "session";
  lo.out = tmp / "laser.yaml";
  const CalibrateLaserResult lr = calibrateLaserFromSession(lo);
  EXPECT_EQ(lr.source, "laser");
  EXPECT_EQ(lr.poses_used, 4);

  const sim::GroundTruth truth = sim::readGroundTruth(tmp / "session" / "ground_truth.yaml");
  ASSERT_TRUE(truth.fixed_laser);
  const Eigen::Vector3d n_true = truth.laser_plane_normal;
  Eigen::Vector3d p(0, 0, 900);
  p -= n_true * (n_true.dot(p) - truth.laser_plane_d_mm);
  const double angle_deg =
      std::acos(std::min(1.0, std::abs(n_true.dot(lr.plane.normal)))) * 180 / M_PI;
  const double offset_mm = std::abs(lr.plane.signedDistance(p));
  std::printf(
      "fixed-laser rig: plane from %d poses, %d points, RMS %.4f mm; vs truth %.5f deg, "
      "%.4f mm (1 sigma %.5f deg, %.4f mm)\n",
      lr.poses_used, lr.points, lr.rms_mm, angle_deg, offset_mm, lr.std_angle_deg,
      lr.std_offset_mm);
  EXPECT_LT(angle_deg, 0.01);
  EXPECT_LT(offset_mm, 0.05);

  int plates = 0;
  for (const auto& gt : truth.scans) {
    if (!gt.has_plate) continue;
    ScanOptions o;
    o.calib = lo.out;
    o.session = tmp / "session";
    o.scan_name = gt.name;
    o.out = tmp / (gt.name + ".ply");
    const ScanResult r = scanSession(o);
    // Score the points whose pixel sees the plate (10 mm inside its edges) at its true pose.
    const Eigen::Vector3d n = gt.T_cam_plate.linear().col(2);
    const double d = -n.dot(gt.T_cam_plate.translation());
    const Pose T_plate_cam = gt.T_cam_plate.inverse();
    double sq = 0;
    int count = 0;
    for (size_t i = 0; i < r.cloud.size(); ++i) {
      if (!r.cloud.valid(i)) continue;
      const Eigen::Vector3d x = r.cloud.xyz[i].cast<double>();
      const Eigen::Vector3d ray = x.normalized();
      const double t = -d / n.dot(ray);
      const Eigen::Vector3d on_plate = T_plate_cam * (ray * t);
      if (std::abs(on_plate.x()) > 140 || std::abs(on_plate.y()) > 110) continue;
      const double e = n.dot(x) + d;
      sq += e * e;
      ++count;
    }
    const double rms = count ? std::sqrt(sq / count) : 1e9;
    std::printf("  %s: %d points on the plate, RMS %.4f mm from its true plane\n", gt.name.c_str(),
                count, rms);
    EXPECT_GT(count, 300) << gt.name;
    EXPECT_LT(rms, 0.05) << gt.name;
    ++plates;
  }
  EXPECT_EQ(plates, 3);
}

}  // namespace
}  // namespace stria::ops
