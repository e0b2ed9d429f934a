#pragma once
// The 12 x 12 covariance of the X and Y delta blocks (pose_math.h) of a solved ceres::Problem,
// and the per-axis standard deviations derived from it.
#include <ceres/problem.h>

#include <Eigen/Core>
#include <string>

#include "core/handeye/refined.h"

namespace stria::handeye {

// Throws std::runtime_error "<what>: ..." when Ceres cannot compute it (rank-deficient Jacobian).
Eigen::Matrix<double, 12, 12> poseCovariance(ceres::Problem& problem, const double* x,
                                             const double* y, const std::string& what);

// Per-axis std of the rotation (first 3, rad -> deg) and translation (next 3, mm) of a 6x6 block.
PoseStd poseStd(const Eigen::Matrix<double, 6, 6>& cov);

}  // namespace stria::handeye
