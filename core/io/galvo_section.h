#pragma once
// The `galvo` section of the rig calibration file: the laser-plane model and its diagnostics.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/galvo/galvo_model.h"
#include "core/io/provenance.h"
#include "core/io/yaml_util.h"

namespace stria {

struct GalvoSection {
  GalvoModel model;
  std::vector<double> voltages;           // calibrated voltages, V
  std::vector<double> plane_rms_mm;       // per voltage: final model, point-to-plane RMS
  std::vector<double> phi_residuals_rad;  // per voltage: fitted plane angle - phi(U)
  double rms_mm = 0;                      // final model over all stripe points
  double holdout_rms_mm = 0;              // held-out voltages against the model without them
  std::string other_model;                // the model not chosen, for the record ("" if none)
  double other_rms_mm = 0, other_holdout_rms_mm = 0;
  std::string solved_at;
  Provenance provenance;  // what it was computed from (provenance.h)
};

void writeGalvoSection(cv::FileStorage& fs, const GalvoSection& section);
GalvoSection readGalvoSection(const YamlMap& map);

}  // namespace stria
