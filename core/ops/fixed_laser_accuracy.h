#pragma once
// `stria demo` on a rig with a fixed line laser (`galvo: none`): the laser plane calibrated from
// the session's laser/ set against the true plane, and each plain plate (scan/plate_NNN)
// triangulated with it against the plate's true plane. Reads the ground truth: accuracy
// reports only, never estimation.
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/progress.h"
#include "core/sim/ground_truth.h"

namespace stria::ops {

struct PlateAccuracy {
  std::string name;
  int points = 0;  // cloud points that see the plate (10 mm inside its edges)
  double rms_to_plane_mm = 0;
};

struct FixedLaserAccuracy {
  int poses_used = 0, points = 0;
  double rms_mm = 0;                                // the plane fit's own residual
  double std_angle_deg = 0, std_offset_mm = 0;      // its least-squares uncertainty
  double angle_error_deg = 0, offset_error_mm = 0;  // vs the truth (offset at 900 mm out)
  std::vector<PlateAccuracy> plates;
  double seconds = 0;
};

// Calibrates the laser plane into `calibration_file` (which must hold the camera) and scores it
// and the plates against `truth`. `plate_half_size_mm` is the plates' half size (x, y).
FixedLaserAccuracy fixedLaserAccuracy(const std::filesystem::path& session,
                                      const std::filesystem::path& calibration_file,
                                      const std::filesystem::path& work_dir,
                                      const sim::GroundTruth& truth, double plate_half_x_mm,
                                      double plate_half_y_mm, const Progress& progress = {});

}  // namespace stria::ops
