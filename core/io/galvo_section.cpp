#include "core/io/galvo_section.h"

#include <cmath>
#include <stdexcept>

namespace stria {

void writeGalvoSection(cv::FileStorage& fs, const GalvoSection& s) {
  s.model.check();
  if (s.voltages.size() != s.plane_rms_mm.size() || s.voltages.size() != s.phi_residuals_rad.size())
    throw std::invalid_argument("calibration galvo section: per-voltage lists differ in length");
  const auto T = toRowMajor(s.model.T_cam_galvo);
  fs.startWriteStruct("galvo", cv::FileNode::MAP);
  writeYamlString(fs, "model", toString(s.model.type));
  fs << "T_cam_galvo" << std::vector<double>(T.begin(), T.end());
  fs << "u0" << s.model.u0;
  fs << "phi_coeffs" << s.model.phi_coeffs;
  fs << "mirror_offset_mm" << s.model.mirror_offset_mm;
  fs << "mirror_angle_rad" << s.model.mirror_angle_rad;
  fs << "voltages" << s.voltages;
  fs << "plane_rms_mm" << s.plane_rms_mm;
  fs << "phi_residuals_rad" << s.phi_residuals_rad;
  fs << "rms_mm" << s.rms_mm;
  if (std::isfinite(s.holdout_rms_mm)) fs << "holdout_rms_mm" << s.holdout_rms_mm;
  writeYamlString(fs, "other_model", s.other_model);
  fs << "other_rms_mm" << s.other_rms_mm;
  if (std::isfinite(s.other_holdout_rms_mm)) fs << "other_holdout_rms_mm" << s.other_holdout_rms_mm;
  writeYamlString(fs, "solved_at", s.solved_at);
  writeProvenance(fs, s.provenance);
  fs.endWriteStruct();
}

GalvoSection readGalvoSection(const YamlMap& m) {
  GalvoSection s;
  try {
    s.model.type = galvoModelTypeFromString(m.getString("model"));
  } catch (const std::invalid_argument& e) {
    m.fail("model", e.what());
  }
  s.model.T_cam_galvo = getRowMajorPose(m, "T_cam_galvo");
  s.model.u0 = m.getReal("u0");
  s.model.phi_coeffs = m.getReals("phi_coeffs");
  s.model.mirror_offset_mm = m.has("mirror_offset_mm") ? m.getReal("mirror_offset_mm") : 0.0;
  if (m.has("mirror_angle_rad")) s.model.mirror_angle_rad = m.getReal("mirror_angle_rad");
  try {
    s.model.check();
  } catch (const std::invalid_argument& e) {
    m.fail("phi_coeffs", e.what());
  }
  s.voltages = m.getReals("voltages");
  s.plane_rms_mm = m.getReals("plane_rms_mm", s.voltages.size());
  s.phi_residuals_rad = m.getReals("phi_residuals_rad", s.voltages.size());
  s.rms_mm = m.getReal("rms_mm");
  // Absent when there were too few voltages to hold any out.
  s.holdout_rms_mm = m.has("holdout_rms_mm") ? m.getReal("holdout_rms_mm") : std::nan("");
  s.other_model = m.getString("other_model", "");
  s.other_rms_mm = m.has("other_rms_mm") ? m.getReal("other_rms_mm") : 0.0;
  s.other_holdout_rms_mm =
      m.has("other_holdout_rms_mm") ? m.getReal("other_holdout_rms_mm") : std::nan("");
  s.solved_at = m.getString("solved_at", "");
  s.provenance = readProvenance(m);
  return s;
}

}  // namespace stria
