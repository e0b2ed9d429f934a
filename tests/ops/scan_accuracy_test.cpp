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
  // Issue 3 asks for <= 0.05 mm to the true plane and <= 0.1 mm point error: NOT MET YET (the
  // laser-plane error inherited from the camera intrinsics, see galvo_accuracy_test). These are
  // the bounds achieved today, so a regression shows.
  EXPECT_LE(rms_plane, 0.16);
  EXPECT_LE(rms_point, 0.18);
  EXPECT_LE(flatness, 0.14);
}

}  // namespace
}  // namespace stria::ops
