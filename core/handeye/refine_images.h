#pragma once
// Refinement of X and Y from the board images: minimises the corner reprojection error over all
// views, with the board pose of view i given by the canonical chain X^-1 * B_i * Y (the robot
// poses B_i and the camera model held fixed; Xie et al. 2016, Sec. 3.2).
// Robust mode: Huber loss (huber_px) per corner; after a first solve, the corners further off than
// max(3 huber_px, 5 robust sigmas) (robust sigma: 1.4826 x the median absolute residual
// component) are dropped and the problem is solved again, so a view with corrupted corners is
// rejected rather than only down-weighted (its view_rms_px still shows how far off it is).
// Robot pose noise (robot_noise, the default): the robot poses B_i are measurements too, with
// errors in both variables as in the pose-pairs refinement (refine_pairs.h): the true B_i is a
// nuisance pose per view (isotropic rotation and translation noise on T_base_flange), and three
// variance components (image sigma px, robot rotation rad, robot translation mm) are estimated
// from the data by Foerstner's iteration (sigma_g^2 <- sum of the group's squared whitened
// residuals / its redundancy), re-solving after each update until they change by < 0.1 %. What
// the robot sigma estimates is everything that makes a view's board pose disagree with the
// chain X^-1 B_i Y beyond the corner noise: repeatability, the robot's kinematic error at that
// pose, the camera model's pose error. X and Y and their covariance come from that model, so the
// covariance contains both sources (Refined::sigmas_used.rot_B_rad / trans_B_mm, sigma_px). The
// robust loss acts in the first, image-only solve (which also drops the outlying corners); the
// robot-noise rounds fit the corners kept without it.
// Without robot noise: the covariance from ceres::Covariance at the solution, scaled by the
// unit-weight variance s^2 = sum of squared residuals / (m - n) over the corners used (m
// residuals, n = 12 parameters): image noise only.
#include <Eigen/Core>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/handeye/problem.h"
#include "core/handeye/refined.h"

namespace stria::handeye {

// The detected corners of one view: board-frame points and their pixels (same order).
struct BoardObservation {
  std::vector<Eigen::Vector3d> object_mm;
  std::vector<Eigen::Vector2d> pixels;
};

struct ImageRefineOptions {
  bool robust = false;
  double huber_px = 1.0;
  int max_iterations = 100;
  bool robot_noise = true;    // estimate the robot pose noise and include it (see above)
  int max_sigma_rounds = 20;  // variance-component rounds with robot_noise
  void check() const;         // throws std::invalid_argument naming the bad field
};

// `observations` has one entry per pair, in the Problem's order (a view may be empty: it then
// has view_rms_px = -1 and adds nothing). Throws std::invalid_argument on a count mismatch,
// point/pixel count mismatch (naming the view), a bad camera model or options; std::runtime_error
// when the solver fails or the covariance is undefined.
Refined refineWithImages(const Problem& problem, const std::vector<BoardObservation>& observations,
                         const CameraModel& camera, const Solution& initial,
                         const ImageRefineOptions& options = {});

}  // namespace stria::handeye
