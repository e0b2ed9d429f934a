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

// Covariance of P * M (same perturbation convention, P's parent frame) for a pose P with 6x6
// covariance `cov_P` and a fixed M: the rotation carries over, the translation gains the lever
// arm a = R_P t_M (d_trans = w x a + v). E.g. the tool T_flange_tool = Y * inverse(T_tool_board).
Eigen::Matrix<double, 6, 6> composedCovariance(const Pose& P, const Pose& M,
                                               const Eigen::Matrix<double, 6, 6>& cov_P);

// Covariance of P * inverse(M * E) about P * inverse(M), E a small pose error in M's child frame
// with independent per-axis sigmas (rotation rad, translation mm), in the convention above: a
// mount drawing's tolerance as the tool T_flange_tool = Y * inverse(T_tool_board) sees it
// (P = Y, M = the drawing's T_tool_board).
Eigen::Matrix<double, 6, 6> drawingCovariance(const Pose& P, const Pose& M, double rot_sigma_rad,
                                              double trans_sigma_mm);

}  // namespace stria::handeye
