#pragma once
// The virtual robot: moves with its true (erroneous) kinematics and reports what a controller
// would, i.e. the nominal forward kinematics of its joint readings. Repeatability is modelled as
// a small random flange displacement that the encoders do not see.
#include <Eigen/Core>
#include <optional>
#include <random>

#include "core/geometry/transform.h"
#include "core/sim/rig.h"

namespace stria::sim {

struct RobotState {
  Eigen::VectorXd joints;       // radians, as the encoders read them
  Pose T_base_flange_reported;  // nominal FK of the joints: what the controller prints
  Pose T_base_flange_true;      // where the flange really is
};

class RobotSim {
 public:
  RobotSim(const SimRobot& robot, uint64_t seed);

  // Puts the true flange at `T_base_flange_true` (then perturbs it by repeatability), as when
  // the robot is taught by hand to a physical location. nullopt when unreachable.
  std::optional<RobotState> placeTrueFlange(const Pose& T_base_flange_true);
  // Executes a commanded flange pose as a controller does: nominal inverse kinematics, true
  // forward kinematics. nullopt when unreachable or outside the joint limits.
  std::optional<RobotState> moveTo(const Pose& T_base_flange_commanded);

  // Ends a motion at joints `q` (with repeatability), as after a move the controller planned.
  RobotState arriveAt(const Eigen::VectorXd& q) { return finish(q); }

  const RobotState& state() const { return state_; }
  const SimRobot& robot() const { return robot_; }
  void setRepeatabilityEnabled(bool on) { repeatability_on_ = on; }

 private:
  RobotState finish(const Eigen::VectorXd& q);

  SimRobot robot_;
  std::mt19937_64 rng_;
  RobotState state_;
  bool repeatability_on_ = true;
};

}  // namespace stria::sim
