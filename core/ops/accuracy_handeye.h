#pragma once
// Is the hand-eye covariance honest? (issue 17) On the virtual rig, seed after seed: simulate
// camera views and hand-eye stations, calibrate the camera and the hand-eye + tool from the
// rendered images (stria demo's first steps), and compare each seed's actual error with the
// 1-sigma the refinement predicts from its own covariance. Scoring code: it reads the rig's
// truth, the estimation does not. `stria bench handeye` reports it.
//
// For a 3D error e with covariance C the predicted RMS of |e| is sqrt(trace C); the ratio of a
// seed is |e| / sqrt(trace C), and a calibrated covariance has RMS ratio ~1 over the seeds.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/geometry/progress.h"
#include "core/sim/rig.h"

namespace stria::ops {

struct HandEyeUncertaintyOptions {
  sim::Rig rig;
  uint64_t first_seed = 1;
  int seeds = 20;
  int camera_views = 10;
  int handeye_poses = 15;
  std::filesystem::path work_dir;  // one session per seed; must be empty or absent
  void check() const;              // throws std::invalid_argument naming the field
};

struct HandEyeUncertaintySeed {
  uint64_t seed = 0;
  double X_rot_error_deg = 0, X_rot_sigma_deg = 0;
  double X_trans_error_mm = 0, X_trans_sigma_mm = 0;
  // The tool against the truth, and against what the true mount and the drawing give (the
  // calibration's own share: the drawing's error is no part of the data or the covariance).
  double tool_trans_error_mm = 0, tool_calibration_trans_error_mm = 0, tool_trans_sigma_mm = 0;
  double sigma_px = 0, robot_rot_deg = 0, robot_trans_mm = 0;  // estimated noise components
};

struct HandEyeUncertaintyReport {
  std::vector<HandEyeUncertaintySeed> seeds;
  // RMS over the seeds of actual / predicted.
  double ratio_X_rot = 0, ratio_X_trans = 0, ratio_tool_trans = 0, ratio_tool_calibration = 0;
  double seconds = 0;
};

HandEyeUncertaintyReport measureHandEyeUncertainty(const HandEyeUncertaintyOptions& options,
                                                   const Progress& progress = {});

}  // namespace stria::ops
