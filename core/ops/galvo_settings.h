#pragma once
// What the galvo wizard's setup page decides: the voltages every board pose is captured at, how
// many board poses, the laser images' exposure and which galvo model to fit.
#include <utility>
#include <vector>

#include "core/ops/calibrate_galvo.h"
#include "core/ops/capture.h"

namespace stria::ops {

// Auto fits both models and keeps the one that explains held-out voltages better
// (CalibrateGalvoOptions::choose_better_model).
enum class GalvoModelChoice { Paper, Mirror, Auto };

struct GalvoWizardSettings {
  double from_volts = -5, to_volts = 5;
  int voltage_count = 11;
  int board_poses = 4;
  double laser_exposure_factor = 0.5;
  GalvoModelChoice model = GalvoModelChoice::Auto;
  bool quadratic_phi = false;

  // voltage_count voltages evenly from from_volts to to_volts, rounded to 0.1 mV (what a DAC is
  // commanded and what the image file names show).
  std::vector<double> voltages() const;
  ops::GalvoPosePlan posePlan() const;
  // The solve options except the files.
  void applyTo(ops::GalvoSolveParams& options) const;
};

}  // namespace stria::ops
