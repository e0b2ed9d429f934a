#pragma once
// The robot interface: state, joint and linear moves with a speed, stop. Speeds are limited on
// our side (reduced speed by default); every target is checked against the joint limits and the
// workspace box before it is sent. Stria is not a safety controller: the robot's own safety
// system must stop it (README, Safety).
#include <Eigen/Core>
#include <string>

#include "core/geometry/transform.h"
#include "core/robot/dh_robot.h"
#include "core/robot/positioning.h"

namespace stria::devices {

struct RobotStatus {
  bool connected = false;
  bool moving = false;
  Eigen::VectorXd joints;                 // radians, as the controller reports them
  Pose T_base_flange = Pose::Identity();  // as the controller reports it
  std::string mode;                       // "idle", "moving", "stopped", "disconnected"
  std::string error;                      // last refused or failed command, empty when none
};

struct SpeedLimits {
  double max_linear_mm_s = 250;  // reduced speed (ISO 10218 collaborative / T1 limit)
  double max_joint_deg_s = 30;
};

class Robot {
 public:
  virtual ~Robot() = default;
  virtual std::string description() const = 0;
  virtual RobotStatus status() = 0;
  // The controller's kinematics (for planning, IK and jogging on our side).
  virtual const DhRobot& kinematics() const = 0;
  virtual std::string convention() const = 0;  // how the pendant shows orientations
  virtual const SpeedLimits& speedLimits() const = 0;
  virtual const WorkspaceBox& workspace() const = 0;
  virtual void setWorkspace(const WorkspaceBox& box) = 0;
  // Start a move; return at once (status().moving until it ends). Throw std::runtime_error with
  // the reason (limits, workspace, disconnected) before anything moves. Speeds above the limits
  // are clamped to them.
  virtual void moveJoints(const Eigen::VectorXd& q, double joint_speed_deg_s) = 0;
  virtual void moveLinear(const Pose& T_base_flange, double speed_mm_s) = 0;
  virtual void stop() = 0;  // always accepted; ends any motion where it is
};

// Waits (polling status) until the robot stops moving or `timeout_s` passes; false on timeout.
bool waitUntilStopped(Robot& robot, double timeout_s);

}  // namespace stria::devices
