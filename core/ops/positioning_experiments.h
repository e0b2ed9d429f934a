#pragma once
// The paper's positioning experiments (section 4, Tables 1 and 2) on the virtual rig, plus a
// touch test the paper lacks. Part of the accuracy report (`stria demo`): it places the prism
// and moves the virtual robot, so it reads the rig's truth; the vision side (scan, locate, move
// planning) sees only images and the calibration file.
//
// For each case the prism is placed, scanned (a sweep over the prism's voltage window, as an
// engineer sets it on the live image), the cloud converted to base with the hand-eye result,
// the vertex located and the flange pose planned (Eq. 12-13):
//  - theoretical position: what the controller reports (nominal kinematics) at the joints where
//    the true tool tip touches the true vertex with the case's flange orientation, as when the
//    robot is taught by hand (repeatability included);
//  - vision-guided position: Stria's computed flange pose;
//  - error_mm: their distance (the paper's figure);
//  - touch_error_mm: the virtual robot is commanded to the vision-guided pose (nominal inverse
//    kinematics, true forward kinematics) and the true tool tip's distance to the true vertex is
//    measured.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/progress.h"
#include "core/sim/rig.h"

namespace stria::ops {

struct PositioningCase {
  std::string experiment;                                      // multi-position | multi-angle
  int index = 0;                                               // 1-based, as in the paper's tables
  Eigen::Vector3d target_true_base = Eigen::Vector3d::Zero();  // the true vertex
  Eigen::Vector3d target_base = Eigen::Vector3d::Zero();       // located by the scanner
  std::string orientation;                                     // commanded flange orientation
  std::vector<double> robot_orientation_deg;  // reported at the theoretical pose (convention)
  Eigen::Vector3d theoretical_flange = Eigen::Vector3d::Zero();
  Eigen::Vector3d vision_flange = Eigen::Vector3d::Zero();
  double error_mm = 0;
  double touch_error_mm = 0;
  double vertex_error_mm = 0;  // located vs true vertex
  std::string failure;         // why the case has no result (e.g. the prism was not found)
  // The error the calibration predicts for the vision-guided flange (predicted_error.h: 1 sigma,
  // 3D) and its largest source; empty with the reason when the file lacks a covariance.
  std::optional<double> predicted_error_mm;
  std::string predicted_error_largest, predicted_error_reason;
};

struct PositioningSummary {
  double max_error_mm = 0, mean_error_mm = 0;
  double max_touch_error_mm = 0, mean_touch_error_mm = 0;
  int cases = 0;   // with a result
  int failed = 0;  // without one (see PositioningCase::failure)
  // RMS over the cases with a prediction of error_mm / predicted_error_mm (0 when none has one).
  double prediction_ratio = 0;
  int predicted = 0;  // cases with a prediction
};

struct PositioningOptions {
  sim::Rig rig;
  std::filesystem::path session;   // scans are written to session/scan/case_NN
  std::filesystem::path calib;     // camera, galvo, handeye and tool sections
  std::filesystem::path work_dir;  // clouds and target files
  uint64_t seed = 1;
  bool noise = true;
  double scan_step_volts = 0.025;  // galvo step of the case scans
  double scan_exposure = 1.0;      // relative exposure of the case scans
};

struct PositioningReport {
  std::vector<PositioningCase> multi_position, multi_angle;
  PositioningSummary summary;
  std::string convention;  // of robot_orientation_deg
};

PositioningReport runPositioningExperiments(const PositioningOptions& options,
                                            const Progress& progress = {});

}  // namespace stria::ops
