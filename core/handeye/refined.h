#pragma once
// The result of a hand-eye refinement (refine_pairs.h, refine_images.h).
#include <Eigen/Core>
#include <vector>

#include "core/handeye/solution.h"

namespace stria::handeye {

// 1-sigma noise of the measured poses, per axis: rotation as small angles (rad), translation (mm).
struct NoiseSigmas {
  double rot_A_rad = 0, trans_A_mm = 0, rot_B_rad = 0, trans_B_mm = 0;
};

// 1-sigma uncertainty of a pose, per axis of its parent frame (frame a of T_a_b): translation (mm)
// and rotation as small angles about the parent frame's axes (deg), i.e. of d in
// T = (Exp(d_rot) * R, t + d_trans).
struct PoseStd {
  Eigen::Vector3d trans_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d rot_deg = Eigen::Vector3d::Zero();
};

struct Refined {
  Solution solution;
  PoseStd std_X, std_Y;
  // Covariance of (X rot [rad], X trans [mm], Y rot [rad], Y trans [mm]), 3 each, in the
  // perturbation d above (parent-frame axes).
  Eigen::Matrix<double, 12, 12> covariance = Eigen::Matrix<double, 12, 12>::Zero();
  // Pair refinement: the weights' sigmas (given or estimated); image refinement with robot noise:
  // the estimated robot sigmas (rot_B_rad, trans_B_mm; the A ones 0: the images are the A side).
  NoiseSigmas sigmas_used;
  int iterations = 0;     // solver iterations, all solves together
  double final_cost = 0;  // Ceres cost (1/2 sum of squared weighted residuals) at the end
  int sigma_rounds = 0;   // variance-component rounds run (0 when given / without robot noise)

  // Image refinement only (empty / zero for pairs).
  std::vector<double> view_rms_px;  // per pair: corner reprojection RMS; -1 for a view with none
  double rms_px = 0;                // over all corners
  double sigma_px = 0;              // image noise: estimated component / unit-weight std
  int rejected_corners = 0;         // robust mode: corners left out of the final solve
};

}  // namespace stria::handeye
