#include "core/ops/galvo_settings.h"

#include <cmath>

namespace stria::ops {

std::vector<double> GalvoWizardSettings::voltages() const {
  std::vector<double> out;
  const int n = voltage_count;
  for (int i = 0; i < n; ++i) {
    const double u = n == 1 ? from_volts : from_volts + (to_volts - from_volts) * i / (n - 1);
    out.push_back(std::round(u * 1e4) / 1e4);
  }
  return out;
}

ops::GalvoPosePlan GalvoWizardSettings::posePlan() const {
  ops::GalvoPosePlan plan;
  plan.voltages = voltages();
  plan.laser_exposure_factor = laser_exposure_factor;
  return plan;
}

void GalvoWizardSettings::applyTo(ops::GalvoSolveParams& options) const {
  options.model =
      model == GalvoModelChoice::Mirror ? GalvoModelType::Mirror : GalvoModelType::Paper;
  options.choose_better_model = model == GalvoModelChoice::Auto;
  options.quadratic_phi = quadratic_phi;
}

}  // namespace stria::ops
