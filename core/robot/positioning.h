#pragma once
// Eq. 12-13 of the paper: the flange pose that puts the tool on a target, and whether the robot
// can get there. The approach orientation is given either as the flange orientation in the base
// frame in a named convention (what the pendant shows; the paper's "robot orientation" column),
// or as the target's own frame (the tool's z axis along the target's inward normal, i.e. the
// tool points into the surface, its x along the target's x).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/rotation.h"
#include "core/geometry/transform.h"
#include "core/robot/dh_robot.h"
#include "core/robot/keep_out.h"

namespace stria {

struct ApproachOrientation {
  bool use_target_frame = false;
  RotationConvention convention = RotationConvention::KukaABC;
  std::vector<double> values;  // radians (angle conventions) or unit quaternion
  // "kuka-abc:0,180,0" (degrees for angle conventions), "quat-wxyz:w,x,y,z", or "target".
  // Throws std::invalid_argument quoting the text and the expected form.
  static ApproachOrientation parse(const std::string& text);
  std::string toString() const;
};

// T_base_flange = T_base_cam * T_cam_tool * inverse(T_flange_tool) (Eq. 12), with T_cam_tool
// placing the tool origin on the target (Eq. 13 gives its rotation from the chosen flange
// orientation). `T_base_target` is the target in base (only its frame is used when the
// orientation is "target"; its origin is the point the tool tip goes to).
Pose flangePoseForTarget(const Pose& T_base_target, const ApproachOrientation& orientation,
                         const Pose& T_flange_tool);

struct ReachResult {
  bool reachable = false;
  Eigen::VectorXd joints;  // radians, nearest solution to `current` (when reachable)
  std::string message;     // why not, when not reachable
};
// Nominal inverse kinematics within the joint limits, nearest to `current`; also refuses poses
// whose flange lies outside an optional workspace box (base frame, mm) or inside a keep-out
// volume (keep_out.h; what the flange carries is checked by the planners, which know it).
struct WorkspaceBox {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(-1e9), max = Eigen::Vector3d::Constant(1e9);
  KeepOut keep_out;
};
ReachResult checkReach(const DhRobot& robot, const Pose& T_base_flange,
                       const Eigen::VectorXd& current, const WorkspaceBox& box = {});

// "x y z mm, a b c deg (kuka-abc)" text, and the numbers: x, y, z then the convention's values
// (degrees for angle conventions).
std::string formatPose(const Pose& T, RotationConvention convention);
std::vector<double> poseValues(const Pose& T, RotationConvention convention);

}  // namespace stria
