#include "core/galvo/calibrate_galvo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "tests/galvo/galvo_synth.h"

namespace stria {
namespace {

using test::kDeg;
using test::SynthGalvo;

// Worst plane errors of `model` over `us`.
test::PlaneError worstError(const GalvoModel& model, const SynthGalvo& g,
                            const std::vector<double>& us) {
  test::PlaneError worst;
  for (double u : us) {
    const test::PlaneError e = test::planeError(model.planeAt(u), g, u);
    worst.angle_rad = std::max(worst.angle_rad, e.angle_rad);
    worst.offset_mm = std::max(worst.offset_mm, e.offset_mm);
  }
  return worst;
}

std::vector<double> inBetween() { return test::voltages(10, -4.5, 4.5); }

void report(const char* what, const GalvoCalibration& cal, const SynthGalvo& g) {
  const auto cal_err = worstError(cal.model, g, test::voltages());
  const auto mid_err = worstError(cal.model, g, inBetween());
  std::printf(
      "[ %s ] %s model: calibrated voltages %.5f deg / %.4f mm, in between %.5f deg / %.4f mm; "
      "rms %.5f mm, holdout %.5f mm (paper rms %.5f, holdout %.5f), e = %.3f mm\n",
      what, toString(cal.model.type), cal_err.angle_rad / kDeg, cal_err.offset_mm,
      mid_err.angle_rad / kDeg, mid_err.offset_mm, cal.rms_mm, cal.holdout_rms_mm,
      cal.paper_rms_mm, cal.paper_holdout_rms_mm, cal.model.mirror_offset_mm);
}

TEST(CalibrateGalvo, PaperModelRecoversPlanesWithoutMirrorOffset) {
  const SynthGalvo g = SynthGalvo::paperRig(0.0);
  const auto obs = test::observeAll(g, test::voltages(), 11);
  const GalvoCalibration cal = calibrateGalvo(obs, {});
  report("e = 0", cal, g);
  ASSERT_EQ(cal.planes.size(), 11u);
  EXPECT_EQ(cal.model.type, GalvoModelType::Paper);
  for (double u : test::voltages()) {
    const auto e = test::planeError(cal.model.planeAt(u), g, u);
    EXPECT_LE(e.angle_rad, 0.01 * kDeg) << "U = " << u;
    EXPECT_LE(e.offset_mm, 0.02) << "U = " << u;
  }
  for (double u : inBetween()) {
    const auto e = test::planeError(cal.model.planeAt(u), g, u);
    EXPECT_LE(e.angle_rad, 0.01 * kDeg) << "U = " << u;
    EXPECT_LE(e.offset_mm, 0.02) << "U = " << u;
  }
}

TEST(CalibrateGalvo, MirrorModelBeatsPaperModelWithMirrorOffset) {
  const SynthGalvo g = SynthGalvo::paperRig(2.0);
  const auto obs = test::observeAll(g, test::voltages(), 12);
  GalvoCalibrationOptions po, mo;
  mo.model = GalvoModelType::Mirror;
  const GalvoCalibration paper = calibrateGalvo(obs, po);
  const GalvoCalibration mirror = calibrateGalvo(obs, mo);
  report("e = 2 mm", paper, g);
  report("e = 2 mm", mirror, g);
  EXPECT_EQ(mirror.model.type, GalvoModelType::Mirror);
  for (const auto& us : {test::voltages(), inBetween()})
    for (double u : us) {
      const auto e = test::planeError(mirror.model.planeAt(u), g, u);
      EXPECT_LE(e.angle_rad, 0.01 * kDeg) << "U = " << u;
      EXPECT_LE(e.offset_mm, 0.02) << "U = " << u;
    }
  EXPECT_LT(mirror.rms_mm, paper.rms_mm);
  EXPECT_LT(mirror.holdout_rms_mm, paper.holdout_rms_mm);
  EXPECT_NEAR(mirror.paper_rms_mm, paper.rms_mm, 1e-9);
  EXPECT_NEAR(mirror.paper_holdout_rms_mm, paper.holdout_rms_mm, 1e-9);
}

}  // namespace
}  // namespace stria
