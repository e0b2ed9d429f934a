#pragma once
// `stria demo`: the whole method on the virtual rig, from rendered images only, then an accuracy
// report against the rig's ground truth (this is the one place besides tests that reads it).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/progress.h"
#include "core/ops/accuracy.h"
#include "core/ops/calibrate_camera.h"
#include "core/ops/calibrate_handeye.h"
#include "core/ops/fixed_laser_accuracy.h"
#include "core/ops/positioning_experiments.h"
#include "core/sim/rig.h"

namespace stria::ops {

struct DemoOptions {
  sim::Rig rig;
  uint64_t seed = 1;
  int camera_views = 20;
  bool cross_validate = true;  // leave-one-out RMS (20 extra solves)
  int galvo_poses = 4;         // 0 skips the galvo and scan steps
  int galvo_voltages = 11;
  int scan_steps = 400;     // 0 skips the scan
  int handeye_poses = 20;   // 0 skips hand-eye and the positioning experiments
  bool positioning = true;  // the paper's experiments (needs galvo, scan and hand-eye)
  GalvoModelType galvo_model = GalvoModelType::Paper;
  bool galvo_choose_better = true;  // keep the model with the lower held-out RMS
  std::filesystem::path work_dir;   // session and calibration go here; must be empty or absent
  void check() const;
};

struct CameraAccuracy {
  CameraModel truth, estimated;
  double rms_px = 0;
  double loo_rms_px = 0;
  double fx_error_pct = 0, fy_error_pct = 0;  // (estimated - true) / true * 100
  double cx_error_px = 0, cy_error_px = 0;
  // Pixel displacement between the estimated and the true model over the image (max over a grid
  // of points at the true working distance): what a wrong model costs in practice.
  double max_model_difference_px = 0;
  int views_used = 0;
};

struct GalvoAccuracy {
  std::string model, other_model;
  int voltages = 0;
  double rms_mm = 0, holdout_rms_mm = 0, other_rms_mm = 0, other_holdout_rms_mm = 0;
  PlaneErrors calibrated, between;  // at the calibrated voltages and midway between them
  // The same in the calibrated camera's frame (calibratedCameraFrame): without the turn of the
  // whole frame that the camera's principal-point error brings.
  PlaneErrors calibrated_camera_frame, between_camera_frame;
  std::vector<std::string> skipped_voltages;  // CalibrateGalvoResult::skipped_voltages
  double seconds = 0;
};

// The demo scores the table on its own, this far (mm, in the table plane) outside the prism.
constexpr double kTableMarginMm = 5.0;

struct ScanAccuracy {
  int frames = 0;
  size_t points = 0, valid_points = 0;
  double frames_per_second = 0;
  SurfaceErrors table;  // the rig's table, a flat plate across the field
  // The same frames with a perfect calibration (the true camera, each voltage's true jitter-free
  // plane): the floor that stripe noise and galvo jitter leave, which no calibration removes.
  SurfaceErrors floor;
  double floor_ratio = 0;  // table.rms_to_plane_mm / floor.rms_to_plane_mm
  std::filesystem::path cloud_file;
};

// Hand-eye and tool against the truth. X is T_base_cam: its truth is the true base, while the
// calibration sees the base through the controller's nominal kinematics, so part of the
// difference is the robot's kinematic error, not the solver's.
struct HandEyeMethodAccuracy {
  std::string method;
  double X_rot_deg = 0, X_trans_mm = 0, Y_rot_deg = 0, Y_trans_mm = 0;
  double rms_rot_deg = 0, rms_trans_mm = 0;  // its own residuals
};
struct HandEyeAccuracy {
  std::vector<HandEyeMethodAccuracy> methods;  // linear, shah, li, refined
  std::string chosen;
  double rms_reproj_px = 0;
  double tool_trans_mm = 0, tool_rot_deg = 0;  // T_flange_tool estimated vs true
  // T_flange_tool estimated vs what the true board mount and the drawing give (the calibration's
  // own share; the rest of tool_trans_mm is the drawing's error, which no calibration sees).
  double tool_calibration_trans_mm = 0;
  handeye::PoseStd std_X, std_Y, std_tool;
  // The refinement's X and Y (12x12) and tool (6x6) covariances (refined.h's convention).
  Eigen::Matrix<double, 12, 12> covariance = Eigen::Matrix<double, 12, 12>::Zero();
  std::optional<Eigen::Matrix<double, 6, 6>> tool_covariance;
  double sigma_px = 0, robot_rot_deg = 0, robot_trans_mm = 0;  // the estimated noise
  // The refinement's X error against the truth (rot deg, trans mm) and Y's.
  double refined_X_rot_deg = 0, refined_X_trans_mm = 0;
  std::vector<std::string> inconsistent_poses;
  int poses = 0;
  double seconds = 0;
};

struct DemoResult {
  std::filesystem::path session_dir;
  std::filesystem::path calibration_file;
  CameraAccuracy camera;
  std::optional<GalvoAccuracy> galvo;
  // The galvo set's voltages whose stripe crosses fewer than two boards' patterns (the
  // simulator's plan says so before calibration skips them); empty: none.
  std::string galvo_uncovered;
  std::optional<FixedLaserAccuracy> laser;  // a rig with a fixed laser (galvo: none)
  std::optional<ScanAccuracy> scan;
  std::optional<HandEyeAccuracy> handeye;
  std::optional<PositioningReport> positioning;
  double simulate_seconds = 0, calibrate_seconds = 0;
};

DemoResult runDemo(const DemoOptions& options, const Progress& progress = {});

}  // namespace stria::ops
