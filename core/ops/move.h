#pragma once
// `stria move`: the flange pose that puts the calibrated tool on a target (Eq. 12-13), checked
// against the robot's nominal kinematics (joint limits, reach, workspace box) before anything
// moves. Executing it is the robot backend's job (the CLI drives the virtual robot).
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>

#include "core/geometry/transform.h"
#include "core/ops/predicted_error.h"
#include "core/robot/dh_robot.h"
#include "core/robot/positioning.h"

namespace stria::ops {

struct MoveOptions {
  std::filesystem::path calib;        // with handeye (eye-to-hand) and tool sections
  std::filesystem::path target_file;  // from `stria locate --out`, or
  std::optional<Eigen::Vector3d> vertex;
  std::string vertex_frame = "cam";  // frame of `vertex`: cam (what the sensor measures) or base
  ApproachOrientation orientation;
  DhRobot robot;                   // the robot's nominal kinematics (what its controller uses)
  Eigen::VectorXd current_joints;  // radians; the IK solution nearest to these is chosen
  WorkspaceBox workspace;
  void check() const;
};

struct MovePlan {
  Pose T_base_target = Pose::Identity();
  Pose T_base_tool = Pose::Identity();
  Pose T_base_flange = Pose::Identity();
  Eigen::VectorXd joints;  // radians
  // planMove only: the planned flange position's expected error (predicted_error.h).
  PredictedError predicted_error;
};

// The same from poses already in memory. Throws std::runtime_error with the reason when the pose
// is unreachable or outside the workspace.
MovePlan planMoveTo(const Pose& T_base_target, const ApproachOrientation& orientation,
                    const Pose& T_flange_tool, const DhRobot& robot,
                    const Eigen::VectorXd& current_joints, const WorkspaceBox& workspace = {});

MovePlan planMove(const MoveOptions& options);

}  // namespace stria::ops
