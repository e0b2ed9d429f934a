#pragma once
// A serial robot of revolute joints described by standard Denavit-Hartenberg parameters:
// T_{i-1,i} = Rz(theta_i + theta_offset) * Tz(d) * Tx(a) * Rx(alpha). Units mm and radians.
#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include "core/geometry/transform.h"

namespace stria {

struct DhJoint {
  double a_mm = 0, alpha_rad = 0, d_mm = 0, theta_offset_rad = 0;
  double min_rad = -M_PI, max_rad = M_PI;  // joint limits on q (before the offset)
};

class DhRobot {
 public:
  DhRobot() = default;
  // Throws std::invalid_argument for an empty joint list, non-finite values or min > max.
  DhRobot(std::vector<DhJoint> joints, Pose T_base_link0 = Pose::Identity(),
          Pose T_lastlink_flange = Pose::Identity());

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<DhJoint>& joints() const { return joints_; }
  const Pose& T_base_link0() const { return T_base_link0_; }
  const Pose& T_lastlink_flange() const { return T_lastlink_flange_; }

  // T_base_flange. All q-taking functions throw std::invalid_argument unless q.size() == dof().
  Pose forward(const Eigen::VectorXd& q) const;
  // 6 x dof: rows (v; w) = linear velocity of the flange origin and angular velocity, both in
  // base, per unit joint rate (mm/rad and rad/rad).
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const;
  // T_base_link0, T_base_link1, ..., T_base_link(dof), T_base_flange: the chain's frames, for
  // drawing the arm.
  std::vector<Pose> linkFrames(const Eigen::VectorXd& q) const;
  bool withinLimits(const Eigen::VectorXd& q) const;

  // Damped least squares (Levenberg-Marquardt) from `seed`, projected onto the joint limits.
  // If the seed does not converge, restarts from perturbed and random seeds (deterministic) and
  // returns the converged solution nearest to the seed; nullopt when none converges (e.g. out of
  // reach). Converged means position error < tol_mm and rotation error < tol_rad.
  std::optional<Eigen::VectorXd> inverse(const Pose& T_base_flange, const Eigen::VectorXd& seed,
                                         double tol_mm = 1e-7, double tol_rad = 1e-9) const;

 private:
  void checkSize(const Eigen::VectorXd& q, const char* where) const;
  // Brings q inside the limits: first by whole turns, else by clamping.
  Eigen::VectorXd project(Eigen::VectorXd q) const;
  std::optional<Eigen::VectorXd> solveFrom(const Pose& target, const Eigen::VectorXd& start,
                                           double tol_mm, double tol_rad) const;

  std::vector<DhJoint> joints_;
  Pose T_base_link0_ = Pose::Identity();
  Pose T_lastlink_flange_ = Pose::Identity();
};

// A typical 6-axis industrial arm (KUKA KR 6 / ABB IRB 1600 class, ~1.43 m reach), the default
// virtual robot. At q = 0 the upper arm is vertical and the forearm and flange z point along +x:
// flange at (810, 0, 1180) mm.
DhRobot makeGeneric6AxisRobot();

}  // namespace stria
