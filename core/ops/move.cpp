#include "core/ops/move.h"

#include <stdexcept>

#include "core/io/calibration_file.h"
#include "core/io/target_file.h"

namespace stria::ops {
namespace fs = std::filesystem;

void MoveOptions::check() const {
  if (calib.empty()) throw std::invalid_argument("move: --calib is required");
  if (target_file.empty() == !vertex.has_value())
    throw std::invalid_argument("move: give either --target FILE or --vertex x,y,z");
  if (!target_file.empty() && !fs::exists(target_file))
    throw std::invalid_argument("move: target file '" + target_file.string() + "' does not exist");
  if (vertex_frame != "cam" && vertex_frame != "base")
    throw std::invalid_argument("move: --frame must be cam or base (got '" + vertex_frame + "')");
  if (vertex && orientation.use_target_frame)
    throw std::invalid_argument(
        "move: --orientation target needs --target FILE (a bare vertex "
        "has no surface frame)");
  if (robot.dof() == 0) throw std::invalid_argument("move: no robot kinematics given");
  if (current_joints.size() != robot.dof())
    throw std::invalid_argument("move: current joints must have " + std::to_string(robot.dof()) +
                                " values");
}

MovePlan planMoveTo(const Pose& T_base_target, const ApproachOrientation& orientation,
                    const Pose& T_flange_tool, const DhRobot& robot,
                    const Eigen::VectorXd& current_joints, const WorkspaceBox& workspace) {
  MovePlan p;
  p.T_base_target = T_base_target;
  p.T_base_flange = flangePoseForTarget(T_base_target, orientation, T_flange_tool);
  p.T_base_tool = p.T_base_flange * T_flange_tool;
  const ReachResult reach = checkReach(robot, p.T_base_flange, current_joints, workspace);
  if (!reach.reachable) throw std::runtime_error("move: refused: " + reach.message);
  p.joints = reach.joints;
  return p;
}

MovePlan planMove(const MoveOptions& o) {
  o.check();
  const RigCalibration calib = readCalibration(o.calib);
  if (!calib.handeye || !calib.handeye->eyeToHand())
    throw std::runtime_error("move: '" + o.calib.string() +
                             "' has no eye-to-hand hand-eye calibration; run `stria calibrate "
                             "handeye` first");
  if (!calib.tool)
    throw std::runtime_error("move: '" + o.calib.string() +
                             "' has no tool section; run `stria calibrate handeye` with "
                             "--tool-board (the board-on-tool drawing)");
  const Pose& T_base_cam = calib.handeye->X;
  Pose T_base_target = Pose::Identity();
  if (!o.target_file.empty()) {
    const TargetRecord t = readTarget(o.target_file);
    // The camera-frame target with this calibration's hand-eye (Eq. 12).
    T_base_target = T_base_cam * t.T_cam_target;
  } else {
    T_base_target.translation() =
        o.vertex_frame == "cam" ? Eigen::Vector3d(T_base_cam * *o.vertex) : *o.vertex;
  }
  MovePlan plan = planMoveTo(T_base_target, o.orientation, calib.tool->T_flange_tool, o.robot,
                             o.current_joints, o.workspace);
  // The expected error of the planned flange position: a measured target (camera frame) carries
  // the sensor's and the hand-eye's errors too; a target given in base only the tool's and the
  // robot's.
  const bool measured = !o.target_file.empty() || o.vertex_frame == "cam";
  plan.predicted_error =
      measured ? predictFlangeError(calib, T_base_cam.inverse() * T_base_target.translation(),
                                    plan.T_base_tool)
               : predictFlangeErrorForBaseTarget(calib, plan.T_base_tool);
  return plan;
}

}  // namespace stria::ops
