#include <gtest/gtest.h>
#include <cstdio>
#include "core/galvo/calibrate_galvo.h"
#include "tests/galvo/galvo_synth.h"
namespace stria {
TEST(Debug, Planes) {
  using namespace test;
  SynthGalvo g = SynthGalvo::paperRig(0.0);
  if (getenv("NOJIT")) g.jitter_rad = 0;
  const auto obs = observeAll(g, voltages(), 11);
  const GalvoCalibration cal = calibrateGalvo(obs, {});
  for (size_t i = 0; i < obs.size(); ++i) {
    auto e = planeError(cal.planes[i].plane, g, obs[i].voltage);
    auto m = planeError(cal.model.planeAt(obs[i].voltage), g, obs[i].voltage);
    std::printf("U %+.1f fit %.6f deg %.4f mm rms %.4f inl %d | model %.6f deg %.4f mm  phires %.2e\n", obs[i].voltage,
                e.angle_rad / kDeg, e.offset_mm, cal.planes[i].rms_mm, cal.planes[i].inliers, m.angle_rad / kDeg, m.offset_mm, cal.phi_residuals_rad[i]);
  }
  std::cout << cal.model.T_cam_galvo.matrix() << "\n" << cal.model.phi_coeffs[1] << " true " << 2 * g.k << "\n";
  std::printf("rms %.5f\n", cal.rms_mm);
}
}
