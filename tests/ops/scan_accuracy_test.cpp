// A flat plate scanned across the field at ~900 mm, from rendered images only, against truth.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/session.h"
#include "core/ops/accuracy.h"
#include "core/ops/calibrate_camera.h"
#include "core/ops/calibrate_galvo.h"
#include "core/ops/scan.h"
#include "core/ops/simulate.h"
#include "core/scan/cloud_io.h"
#include "core/sim/galvo_sim.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/stripe/background.h"
#include "core/stripe/stripe_exposure.h"
#include "support/test_support.h"

namespace stria::ops {
namespace {

TEST(ScanAccuracy, FlatPlateAcrossTheField) {
  test::TempDir tmp("stria-scan");
  sim::Rig rig = sim::builtinPaperRig();
  // Only the table: a flat, light plate ~900 mm from the camera over the whole field.
  rig.objects.resize(1);
  rig.objects[0].albedo = 0.7;
  SimulateOptions s;
  s.rig = rig;
  s.out_dir = tmp / "session";
  s.scan_steps = 200;
  simulate(s);
  CalibrateCameraOptions c;
  c.board = BoardSpec::parse(readSessionInfo(s.out_dir).board);
  for (const auto& v : listCaptureViews(s.out_dir / "camera")) c.images.push_back(v.image);
  c.out = tmp / "calib.yaml";
  calibrateCameraFromImages(c);
  CalibrateGalvoOptions g;
  g.calib = g.out = tmp / "calib.yaml";
  g.session = s.out_dir;
  g.choose_better_model = true;  // as stria demo does
  calibrateGalvoFromSession(g);
  ScanOptions o;
  o.calib = tmp / "calib.yaml";
  o.session = s.out_dir;
  o.out = tmp / "plate.ply";
  const ScanResult r = scanSession(o);
  ASSERT_EQ(r.cloud.height, 200);
  EXPECT_EQ(r.cloud.width, rig.camera.model.height);
  // The cloud file is organized and reads back.
  const OrganizedCloud back = readCloud(o.out);
  EXPECT_EQ(back.width, r.cloud.width);
  EXPECT_EQ(back.validCount(), r.cloud.validCount());

  // Truth (test only): the table plane.
  const SurfaceErrors e = planeScanErrors(r.cloud, tablePlaneInCamera(rig), 5.0);
  ASSERT_GT(e.points, r.cloud.size() / 2) << "most of the plate is seen";
  const double rms_plane = e.rms_to_plane_mm, rms_point = e.point_rms_mm, flatness = e.flatness_mm;
  std::printf(
      "plate: %zu points, RMS to true plane %.4f mm, point error %.4f mm RMS, "
      "flatness (own fit) %.4f mm\n",
      e.points, rms_plane, rms_point, flatness);
  // Issue 3 asks for <= 0.05 mm to the true plane and <= 0.1 mm point error: NOT MET. Measured
  // 0.092 / 0.103 mm (flatness 0.071). GalvoRepeatabilitySetsTheFloor shows why: with a perfect
  // calibration the rig's galvo jitter alone leaves 0.059 mm. These bounds are today's figures,
  // so a regression shows.
  EXPECT_LE(rms_plane, 0.10);
  EXPECT_LE(rms_point, 0.115);
  EXPECT_LE(flatness, 0.08);
}

// What a perfect calibration would give on the same plate: stripe centres from rendered frames,
// triangulated with the true intrinsics and the true, jitter-free laser plane of each command.
// Without galvo jitter that is the stripe extraction alone; with the rig's jitter (0.001 deg of
// beam angle, 1 sigma per command) each frame's sheet lands off its nominal plane, ~0.016 mm at
// the plate, which the ~15 deg triangulation angle turns into ~0.06 mm of depth. This is the
// floor under FlatPlateAcrossTheField that no calibration can remove.
double perfectCalibrationPlateRms(double jitter_deg) {
  sim::Rig rig = sim::builtinPaperRig();
  rig.objects.resize(1);
  rig.objects[0].albedo = 0.7;
  rig.galvo.angle_jitter_deg = jitter_deg;
  const sim::Renderer renderer(rig.camera);
  sim::Scene scene;
  for (const auto& obj : rig.objects)
    sim::addObjectSurfaces(obj, rig.camera.T_base_cam.inverse(), scene);
  const sim::StaticScene prepared(renderer, std::move(scene));
  sim::GalvoSim galvo(rig, 7);
  constexpr int kFrames = 60;
  StripeExposureOptions eo;
  eo.full_scale_dn = 255;
  const double exposure =
      chooseStripeExposure(
          0.5,
          [&](double f) {
            std::vector<cv::Mat> frames;
            for (double u : exposureTestVoltages(-5, 5))
              frames.push_back(renderer.expose(prepared.radiance(galvo.command(u)), 9000, true, f));
            return frames;
          },
          eo)
          .factor;
  const cv::Mat off = renderer.expose(prepared.baseRadiance(), 777, true, exposure);
  const Plane table = tablePlaneInCamera(rig);
  double sum2 = 0;
  size_t n = 0;
  for (int i = 0; i < kFrames; ++i) {
    const double u = -5 + 10.0 * i / (kFrames - 1);
    const sim::LaserSheet nominal = sim::laserSheetAtAngle(rig, sim::mirrorAngle(rig.galvo, u));
    const cv::Mat on =
        renderer.expose(prepared.radiance(galvo.command(u)), 1000 + i, true, exposure);
    StripeOptions so;
    so.direction = ScanDirection::Rows;
    for (const StripePoint& p : extractStripe(subtractLaserOff(on, off, 1, 1), so).points) {
      const Eigen::Vector3d ray = rig.camera.model.ray({p.u, p.v});
      const double d = table.signedDistance(-nominal.d / nominal.normal.dot(ray) * ray);
      if (std::abs(d) > 3) continue;
      sum2 += d * d;
      ++n;
    }
  }
  EXPECT_GT(n, kFrames * 800u);
  return std::sqrt(sum2 / n);
}

TEST(ScanAccuracy, GalvoRepeatabilitySetsTheFloor) {
  const double without = perfectCalibrationPlateRms(0.0);
  const double with = perfectCalibrationPlateRms(sim::builtinPaperRig().galvo.angle_jitter_deg);
  std::printf(
      "plate with perfect calibration: %.4f mm RMS without galvo jitter, %.4f mm with the "
      "rig's jitter\n",
      without, with);
  // The extraction alone meets the 0.05 mm; the rig's galvo repeatability alone does not.
  EXPECT_LT(without, 0.04);
  EXPECT_GT(with, 0.055);
  EXPECT_GT(std::sqrt(with * with - without * without), 0.045) << "jitter share";
}

}  // namespace
}  // namespace stria::ops
