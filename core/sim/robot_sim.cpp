#include "core/sim/robot_sim.h"

#include <Eigen/Geometry>

namespace stria::sim {

RobotSim::RobotSim(const SimRobot& robot, uint64_t seed) : robot_(robot), rng_(seed) {
  state_.joints = robot_.home_joints;
  state_.T_base_flange_reported = robot_.nominal.forward(state_.joints);
  state_.T_base_flange_true = robot_.truth.forward(state_.joints);
}

RobotState RobotSim::finish(const Eigen::VectorXd& q) {
  RobotState s;
  s.joints = q;
  s.T_base_flange_reported = robot_.nominal.forward(q);
  s.T_base_flange_true = robot_.truth.forward(q);
  if (repeatability_on_ && robot_.repeatability_mm > 0) {
    std::normal_distribution<double> n(0.0, 1.0);
    const double sigma = robot_.repeatability_mm;
    Pose delta = Pose::Identity();
    delta.translation() = Eigen::Vector3d(n(rng_), n(rng_), n(rng_)) * sigma;
    // A rotation of the same order as the displacement over a 500 mm lever.
    const Eigen::Vector3d w = Eigen::Vector3d(n(rng_), n(rng_), n(rng_)) * (sigma / 500.0);
    if (w.norm() > 0) delta.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).matrix();
    s.T_base_flange_true = s.T_base_flange_true * delta;
  }
  state_ = s;
  return s;
}

std::optional<RobotState> RobotSim::placeTrueFlange(const Pose& T_base_flange_true) {
  const auto q = robot_.truth.inverse(T_base_flange_true, state_.joints);
  if (!q) return std::nullopt;
  return finish(*q);
}

std::optional<RobotState> RobotSim::moveTo(const Pose& T_base_flange_commanded) {
  const auto q = robot_.nominal.inverse(T_base_flange_commanded, state_.joints);
  if (!q) return std::nullopt;
  return finish(*q);
}

}  // namespace stria::sim
