#pragma once
// Maximum-likelihood refinement of X and Y from the pose pairs alone (no images), with errors in
// both variables (a Gauss-Helmert model solved as least squares with nuisance parameters):
//   - the true B_i are parameters next to X and Y; their measurement residual is the nuisance
//     b_i (rotation w, translation v; pair_costs.h), whitened by the B sigmas;
//   - the true A_i = X^-1 B_i Y, compared with the measured A_i, whitened by the A sigmas.
// Both measurements are modelled with independent, isotropic rotation and translation noise
// (per-axis sigmas), on the robot's T_base_flange and the camera's T_cam_board by default (or on
// their inverses, see the options).
// Without given sigmas the four variance components are estimated from the data themselves by
// Foerstner's iteration: sigma_g^2 <- (sum of group g's squared residuals) / r_g, where the
// group's redundancy r_g = sum over its residuals of (1 - h_kk), h_kk the diagonal of the
// weighted hat matrix J (J^T J)^-1 J^T (the degrees-of-freedom correction), re-solving after every
// update, until the combined sigma of each kind (rotation: hypot(rot_A, rot_B), translation
// likewise) changes by less than 0.1 %. Isotropic noise of A and B of one kind enters the closure
// X A_i = B_i Y alike, so the data determine the combined sigmas well but the split between A and
// B only weakly (rotation: through the lever arms) or not at all (translation: it stays even, as
// started); X and Y depend on the combined variances, which is what is estimated.
// Covariance of X and Y: ceres::Covariance at the solution, already in units since the weights
// are the inverse sigmas.
#include <optional>

#include "core/handeye/pair_costs.h"
#include "core/handeye/problem.h"
#include "core/handeye/refined.h"

namespace stria::handeye {

struct PairRefineOptions {
  std::optional<NoiseSigmas> sigmas;     // nullopt: estimated from the data's own residuals
  bool robust = false;                   // Huber loss on each 3-vector residual
  double robust_scale = 3;               // Huber threshold, in sigmas
  int max_iterations = 100;              // per solve
  NoiseOn camera_noise = NoiseOn::Pose;  // on T_cam_board (Pose) or on T_board_cam (Inverse)
  NoiseOn robot_noise = NoiseOn::Pose;   // on T_base_flange (Pose) or on T_flange_base (Inverse)
  int max_sigma_rounds = 20;             // variance-component rounds (when sigmas is nullopt)
  // Throws std::invalid_argument naming the bad field (non-positive sigma, scale, iterations).
  void check() const;
};

// The noise model of the canonical B for a robot noise model (B = T_base_flange or its inverse).
NoiseOn canonicalRobotNoise(Setup setup, NoiseOn robot_noise);

// Throws std::invalid_argument on a malformed problem or options, std::runtime_error when the
// solver fails or the covariance cannot be computed (degenerate motion: call checkMotion first).
Refined refineWithPairs(const Problem& problem, const Solution& initial,
                        const PairRefineOptions& options = {});

}  // namespace stria::handeye
