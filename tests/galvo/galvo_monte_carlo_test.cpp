// Monte Carlo characterisation of the galvo calibration on the synthetic paper rig (not run by
// default: --gtest_also_run_disabled_tests --gtest_filter='*MonteCarlo*'). Prints, per case, the
// distribution over runs of the worst plane errors over 21 voltages (angle, offset 900 mm along
// the beam) and how often the model's holdout RMS beats the paper model's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/galvo/calibrate_galvo.h"
#include "tests/galvo/galvo_synth.h"

namespace stria {
namespace {

using test::kDeg;

void monteCarlo(double e, GalvoModelType type, double jitter_deg, int runs) {
  test::SynthGalvo g = test::SynthGalvo::paperRig(e);
  g.jitter_rad = jitter_deg * kDeg;
  std::vector<double> worst_offset, worst_angle, jitter;
  int wins = 0, within = 0;
  for (int s = 0; s < runs; ++s) {
    const auto obs = test::observeAll(g, test::voltages(), 1000 + s);
    GalvoCalibrationOptions o;
    o.model = type;
    const GalvoCalibration cal = calibrateGalvo(obs, o);
    double wo = 0, wa = 0;
    for (const auto& us : {test::voltages(), test::voltages(10, -4.5, 4.5)})
      for (double u : us) {
        const auto pe = test::planeError(cal.model.planeAt(u), g, u);
        wo = std::max(wo, pe.offset_mm);
        wa = std::max(wa, pe.angle_rad);
      }
    worst_offset.push_back(wo);
    worst_angle.push_back(wa / kDeg);
    jitter.push_back(cal.phi_jitter_rad);
    wins += cal.holdout_rms_mm < cal.paper_holdout_rms_mm;
    within += wo <= 0.02 && wa <= 0.01 * kDeg;
  }
  auto pct = [](std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
  };
  std::printf(
      "e %.0f mm, %-6s, jitter %.4f deg: worst offset median %.4f p90 %.4f max %.4f mm | "
      "worst angle median %.5f max %.5f deg | within bounds %d/%d | holdout beats paper "
      "%d/%d | jitter estimate median %.2e rad\n",
      e, toString(type), jitter_deg, pct(worst_offset, 0.5), pct(worst_offset, 0.9),
      pct(worst_offset, 1), pct(worst_angle, 0.5), pct(worst_angle, 1), within, runs, wins, runs,
      pct(jitter, 0.5));
}

TEST(GalvoCalibration, DISABLED_MonteCarlo) {
  for (double j : {0.0, 0.0005, 0.001})
    for (double e : {0.0, 2.0})
      for (auto t : {GalvoModelType::Paper, GalvoModelType::Mirror}) monteCarlo(e, t, j, 40);
}

}  // namespace
}  // namespace stria
