// The galvo step on the shipped rigs beyond the paper's (resources/rigs: wide12, a 12-bit camera
// with strong distortion and another board; ur10e-cell, another galvo gain and range, camera and
// board): it completes, every voltage it skips is one the simulator's plan named as crossing
// fewer than two boards' patterns, and the planes match the truth. The calibration file holds
// the TRUE camera, so the galvo step is what is under test.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/ops/accuracy.h"
#include "core/ops/calibrate_galvo.h"
#include "core/ops/simulate.h"
#include "core/sim/rig.h"
#include "support/test_support.h"
#include "support/true_camera.h"

namespace stria::ops {
namespace {

class OtherRigsGalvo : public ::testing::TestWithParam<const char*> {};

TEST_P(OtherRigsGalvo, CalibratesSkippingOnlyThePlannedGaps) {
  test::TempDir tmp("stria-rig-galvo");
  SimulateOptions s;
  s.rig = sim::builtinRig(GetParam());
  s.rig.galvo.angle_jitter_deg = 0;  // planes comparable with the nominal ones
  s.out_dir = tmp / "session";
  s.camera_views = 0;
  s.galvo_poses = 4;
  s.galvo_voltages = 7;
  s.handeye_poses = 0;
  s.scan_steps = 0;
  const SimulateResult sr = simulate(s);
  std::printf("%s: voltages %+.3f to %+.3f V; plan's gaps: %s\n", GetParam(), sr.galvo_from_volts,
              sr.galvo_to_volts, sr.galvo_uncovered.empty() ? "none" : sr.galvo_uncovered.c_str());

  test::writeTrueCameraCalibration(tmp / "camera.yaml", s.rig.camera.model);
  CalibrateGalvoOptions o;
  o.calib = tmp / "camera.yaml";
  o.session = tmp / "session";
  o.out = tmp / "galvo.yaml";
  o.model = GalvoModelType::Mirror;
  const CalibrateGalvoResult r = calibrateGalvoFromSession(o);
  EXPECT_GE(r.calibration.planes.size(), 5u);
  for (const auto& why : r.skipped_voltages) {
    std::printf("  skipped %s\n", why.c_str());
    // "voltage -5.000 V: ..." -> "-5.000 V" must be among the plan's gaps.
    const auto start = why.find(' ') + 1, end = why.find(':');
    const std::string volts = why.substr(start, end - start);
    EXPECT_NE(sr.galvo_uncovered.find(volts), std::string::npos) << why;
  }
  std::vector<double> voltages;
  for (const auto& p : r.calibration.planes) voltages.push_back(p.voltage);
  const PlaneErrors e = galvoPlaneErrors(s.rig, r.calibration.model, voltages);
  std::printf("  %zu planes, RMS %.4f mm; vs truth <= %.4f deg, %.4f mm\n",
              r.calibration.planes.size(), r.calibration.rms_mm, e.worst_angle_deg,
              e.worst_offset_mm);
  EXPECT_LT(e.worst_angle_deg, 0.02);
  EXPECT_LT(e.worst_offset_mm, 0.05);
}

INSTANTIATE_TEST_SUITE_P(ShippedRigs, OtherRigsGalvo, ::testing::Values("wide12", "ur10e-cell"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (auto& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace stria::ops
