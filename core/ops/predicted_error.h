#pragma once
// Expected error at a target (issue 17): the calibration's uncertainties propagated to a located
// target and to the flange pose planned for it, first order (Jacobians by finite differences
// where there is no closed form). 1 sigma, 3D: sqrt(trace) of the 3x3 covariance in base, which
// is the RMS of the 3D error's length; each source's share the same way.
//
// Sources and what the calibration file gives for them:
//  - camera: the standard deviations of fx and fy (camera section std_fx, std_fy), independent;
//    the target's pixel held, its ray turned, the same laser plane (cx, cy turn the whole frame,
//    which the laser planes and the hand-eye absorb; the distortion's marginal stds without
//    their correlations, which the file does not hold, overstate it many times);
//  - laser_planes: galvo: the fitted phi(U) curve's standard error at the target's voltage, from
//    the per-voltage plane angles' residuals about the model (galvo section phi_residuals_rad:
//    sigma = 1.4826 median |r| sqrt(V / (V - p)), var phi(U) = sigma^2 h(U)^T (H^T H)^-1 h(U),
//    p coefficients);
//    a fixed laser: the plane's offset std (laser section std_offset_mm);
//  - handeye: the covariance of X = T_base_cam (handeye section covariance, which includes the
//    robot pose noise estimated from the data);
//  - tool: the tool's covariance (tool section covariance), moving the planned flange;
//  - robot: the robot's pose noise at the flange as the hand-eye refinement estimated it from the
//    data (handeye section robot_sigma_trans_mm: repeatability and kinematic error together).
// Where a needed covariance is missing (an older file, a solve without one), the prediction is
// empty and `reason` says which; nothing is invented.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/transform.h"
#include "core/io/calibration_file.h"

namespace stria::ops {

struct ErrorContribution {
  std::string source;  // camera | laser_planes | handeye | tool | robot
  double mm = 0;       // 1 sigma, 3D
};

struct PredictedError {
  std::optional<double> mm;                              // 1 sigma, 3D; empty: see reason
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // base frame, mm^2
  std::string largest;                                   // the source with the largest share
  std::vector<ErrorContribution> contributions;
  std::string reason;  // why mm is empty ("" when it is not)
};

// The located target point (camera frame) in base: camera, laser planes and hand-eye X.
// Needs an eye-to-hand handeye section.
PredictedError predictTargetError(const RigCalibration& calib, const Eigen::Vector3d& p_cam);

// The flange planned to put the tool on it: the target's sources, the tool's and the robot's.
// `T_base_tool` is the planned tool pose (its origin on the target), `p_cam` the target as
// measured.
PredictedError predictFlangeError(const RigCalibration& calib, const Eigen::Vector3d& p_cam,
                                  const Pose& T_base_tool);

// The same with the target already in base (a target given in base, e.g. a taught point): only
// the tool and the robot.
PredictedError predictFlangeErrorForBaseTarget(const RigCalibration& calib,
                                               const Pose& T_base_tool);

}  // namespace stria::ops
