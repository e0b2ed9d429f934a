#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/devices/device_set.h"
#include "core/devices/ur_robot.h"
#include "core/ops/move.h"
#include "core/sim/robot_sim.h"

namespace stria::cli {

int runMove(Args& args) {
  ops::MoveOptions o;
  o.calib = args.required("--calib");
  if (auto v = args.value("--target")) o.target_file = *v;
  if (auto v = args.value("--vertex")) o.vertex = parseVec3(*v, "--vertex");
  if (auto v = args.value("--frame")) o.vertex_frame = *v;
  const std::string orientation = args.required("--orientation");
  try {
    o.orientation = ApproachOrientation::parse(orientation);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("move: --orientation: ") + e.what());
  }
  if (auto v = args.value("--workspace")) {
    double b[6];
    char tail = 0;
    if (std::sscanf(v->c_str(), "%lf,%lf,%lf,%lf,%lf,%lf%c", &b[0], &b[1], &b[2], &b[3], &b[4],
                    &b[5], &tail) != 6 ||
        !(b[0] < b[3] && b[1] < b[4] && b[2] < b[5]))
      throw UsageError(
          "move: --workspace must be xmin,ymin,zmin,xmax,ymax,zmax in mm (base), "
          "each min below its max; got '" +
          *v + "'");
    o.workspace.min = Eigen::Vector3d(b[0], b[1], b[2]);
    o.workspace.max = Eigen::Vector3d(b[3], b[4], b[5]);
  }
  const auto robot_name = args.value("--robot");
  const bool real_robot = robot_name && robot_name->rfind("ur://", 0) == 0;
  if (robot_name && *robot_name != "virtual" && !real_robot)
    throw UsageError("move: --robot must be 'virtual' or ur://host[:rtde_port[:secondary_port]]");
  const sim::Rig rig = rigOption(args);
  const bool dry_run = args.flag("--dry-run") || !robot_name;
  const bool yes = args.flag("--yes");
  const double joint_speed = args.number("--joint-speed", 10);
  const bool json = args.flag("--json");
  args.finish();
  if (real_robot && !dry_run && !yes)
    throw UsageError("move: moving a real robot needs --yes (or plan only with --dry-run)");
  if (!(joint_speed > 0)) throw UsageError("move: --joint-speed must be > 0 (deg/s)");
  // The controller's own (nominal) kinematics, and where the arm is now.
  o.robot = rig.robot.nominal;
  o.current_joints = rig.robot.home_joints;
  std::unique_ptr<devices::UrRobot> ur;
  // Ctrl-C / SIGTERM while a real robot moves must send a stop, not just end the process: the
  // signals are blocked in every thread (before the driver starts its threads) and waited for.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  if (real_robot) pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  if (real_robot) {
    const devices::UrAddress a = devices::parseUrAddress(*robot_name);
    devices::UrRobotOptions uo;
    uo.rtde_port = a.rtde_port;
    uo.secondary_port = a.secondary_port;
    uo.workspace = o.workspace;
    ur = std::make_unique<devices::UrRobot>(a.host, rig.robot.nominal, uo);
    ur->connect();
    o.current_joints = ur->status().joints;
  }
  checkUsage(o);
  const RotationConvention conv = parseRotationConvention(rig.robot.convention);
  const ops::MovePlan plan = ops::planMove(o);
  std::optional<Pose> moved;  // the flange pose the controller reports after the move
  if (!dry_run && ur) {
    // Limits, workspace and connection are checked by the driver before anything is sent.
    ur->moveJoints(plan.joints, joint_speed);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(600);
    const timespec poll_interval{0, 20'000'000};
    while (ur->status().moving) {
      if (sigtimedwait(&stop_signals, nullptr, &poll_interval) > 0) {
        ur->stop();
        throw std::runtime_error("move: interrupted; stop sent to " + ur->description());
      }
      if (std::chrono::steady_clock::now() > deadline) {
        ur->stop();
        throw std::runtime_error("move: the robot did not stop within 600 s; stop sent");
      }
    }
    const devices::RobotStatus st = ur->status();
    if (!st.error.empty()) throw std::runtime_error("move: the robot reports: " + st.error);
    // Standing still is not arriving (a move the controller never started, a protective stop).
    const double off_deg = (st.joints - plan.joints).cwiseAbs().maxCoeff() * 180 / M_PI;
    if (off_deg > 0.1) {
      char m[160];
      std::snprintf(m, sizeof m,
                    "move: the robot stopped %.3f deg (largest joint) short of the target; mode %s",
                    off_deg, st.mode.c_str());
      throw std::runtime_error(m);
    }
    moved = st.T_base_flange;
  } else if (!dry_run) {
    sim::RobotSim robot(rig.robot, 1);
    const auto state = robot.moveTo(plan.T_base_flange);
    if (!state) throw std::runtime_error("move: the virtual robot refused the pose");
    moved = state->T_base_flange_reported;
  }
  std::vector<double> joints_deg;
  for (Eigen::Index i = 0; i < plan.joints.size(); ++i)
    joints_deg.push_back(plan.joints[i] * 180 / M_PI);
  if (json) {
    nlohmann::json j;
    j["T_base_flange"] = rowMajorJson(plan.T_base_flange);
    j["flange_pose"] = {{"convention", rig.robot.convention},
                        {"values", poseValues(plan.T_base_flange, conv)}};
    j["T_base_tool"] = rowMajorJson(plan.T_base_tool);
    j["target_base_mm"] = vec3Json(plan.T_base_target.translation());
    j["joints_deg"] = joints_deg;
    j["orientation"] = o.orientation.toString();
    j["executed"] = moved.has_value();
    if (moved) j["reported_T_base_flange"] = rowMajorJson(*moved);
    printJson(j);
    return 0;
  }
  const Eigen::Vector3d t = plan.T_base_target.translation();
  std::printf("target in base: (%.3f, %.3f, %.3f) mm, orientation %s\n", t.x(), t.y(), t.z(),
              o.orientation.toString().c_str());
  std::printf("flange pose:    %s\n", formatPose(plan.T_base_flange, conv).c_str());
  std::printf("joints (deg):  ");
  for (double q : joints_deg) std::printf(" %9.4f", q);
  std::printf("\n");
  if (moved)
    std::printf("%s moved; controller reports %s\n",
                ur ? ur->description().c_str() : "virtual robot", formatPose(*moved, conv).c_str());
  else
    std::printf("%s: nothing moved\n", robot_name ? "--dry-run" : "no --robot given");
  return 0;
}

}  // namespace stria::cli
