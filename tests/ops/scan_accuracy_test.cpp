// A flat plate scanned across the field at ~900 mm, from rendered images only, against truth.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/calibration_file.h"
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

// The whole chain on a plate: simulate, calibrate the camera and the galvo (the better model, as
// stria demo does), scan `steps` frames, score against the truth.
struct PlateRun {
  SurfaceErrors plate;
  PlaneErrors planes, planes_camera_frame;  // at the calibrated voltages
  OrganizedCloud cloud;
};

PlateRun scanPlate(const sim::Rig& rig, int steps, const std::filesystem::path& dir) {
  SimulateOptions s;
  s.rig = rig;
  s.out_dir = dir / "session";
  s.handeye_poses = 0;
  s.scan_steps = steps;
  simulate(s);
  CalibrateCameraOptions c;
  c.board = BoardSpec::parse(readSessionInfo(s.out_dir).board);
  for (const auto& v : listCaptureViews(s.out_dir / "camera")) c.images.push_back(v.image);
  c.out = dir / "calib.yaml";
  calibrateCameraFromImages(c);
  CalibrateGalvoOptions g;
  g.calib = g.out = dir / "calib.yaml";
  g.session = s.out_dir;
  g.choose_better_model = true;
  const CalibrateGalvoResult gr = calibrateGalvoFromSession(g);
  ScanOptions o;
  o.calib = dir / "calib.yaml";
  o.session = s.out_dir;
  o.out = dir / "plate.ply";
  PlateRun run;
  run.cloud = scanSession(o).cloud;
  // Truth (test only).
  run.plate = planeScanErrors(run.cloud, tablePlaneInCamera(rig), 5.0);
  std::vector<double> voltages;
  for (const auto& p : gr.calibration.planes) voltages.push_back(p.voltage);
  run.planes = galvoPlaneErrors(rig, gr.calibration.model, voltages);
  run.planes_camera_frame = galvoPlaneErrors(
      rig, gr.calibration.model, voltages,
      calibratedCameraFrame(rig.camera.model, readCalibration(o.calib).camera->model));
  std::printf(
      "plate: %zu points, RMS to true plane %.4f mm, point error %.4f mm RMS, flatness (own fit) "
      "%.4f mm; planes %.4f deg / %.4f mm, in the camera's frame %.4f deg / %.4f mm\n",
      run.plate.points, run.plate.rms_to_plane_mm, run.plate.point_rms_mm, run.plate.flatness_mm,
      run.planes.worst_angle_deg, run.planes.worst_offset_mm,
      run.planes_camera_frame.worst_angle_deg, run.planes_camera_frame.worst_offset_mm);
  return run;
}

// Only the table: a flat, light plate ~900 mm from the camera over the whole field.
sim::Rig plateRig() {
  sim::Rig rig = sim::builtinPaperRig();
  rig.objects.resize(1);
  rig.objects[0].albedo = 0.7;
  return rig;
}

TEST(ScanAccuracy, FlatPlateAcrossTheField) {
  test::TempDir tmp("stria-scan");
  const sim::Rig rig = plateRig();
  const PlateRun run = scanPlate(rig, 200, tmp.path());
  ASSERT_EQ(run.cloud.height, 200);
  EXPECT_EQ(run.cloud.width, rig.camera.model.height);
  // The cloud file is organized and reads back.
  const OrganizedCloud back = readCloud(tmp / "plate.ply");
  EXPECT_EQ(back.width, run.cloud.width);
  EXPECT_EQ(back.validCount(), run.cloud.validCount());
  ASSERT_GT(run.plate.points, run.cloud.size() / 2) << "most of the plate is seen";
  // Issue 3 asks for <= 0.05 mm to the true plane and <= 0.1 mm point error: NOT MET. Measured
  // 0.092 / 0.103 mm (flatness 0.071). GalvoRepeatabilitySetsTheFloor shows why: with a perfect
  // calibration the rig's galvo jitter alone leaves 0.059 mm; WithARepeatableGalvo shows the rest
  // of the chain meets the targets. These bounds are today's figures, so a regression shows.
  EXPECT_LE(run.plate.rms_to_plane_mm, 0.10);
  EXPECT_LE(run.plate.point_rms_mm, 0.115);
  EXPECT_LE(run.plate.flatness_mm, 0.08);
}

TEST(ScanAccuracy, FlatPlateWithARepeatableGalvo) {
  // The same chain and defaults (20 camera views, 11 x 4 galvo images, sensor noise, blur), with
  // the galvo's angle jitter set to 0 in the rig: every accuracy target of issue 3 is met, the
  // absolute plane offset apart, which is the camera's principal-point error (0.05 px of cx turns
  // the camera frame by 22 urad, 0.02 mm at 900 mm; in the camera's own frame the planes meet it).
  test::TempDir tmp("stria-scan");
  sim::Rig rig = plateRig();
  rig.galvo.angle_jitter_deg = 0;
  const PlateRun run = scanPlate(rig, 100, tmp.path());
  EXPECT_LE(run.plate.rms_to_plane_mm, 0.05);
  EXPECT_LE(run.plate.point_rms_mm, 0.1);
  EXPECT_LE(run.planes.worst_angle_deg, 0.01);
  EXPECT_LE(run.planes_camera_frame.worst_angle_deg, 0.01);
  EXPECT_LE(run.planes_camera_frame.worst_offset_mm, 0.02);
  EXPECT_LE(run.planes.worst_offset_mm, 0.03) << "absolute: the principal point's share";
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
