#include <signal.h>

#include <cmath>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/devices/device_set.h"
#include "core/devices/ur_robot.h"
#include "core/io/robot_model_file.h"
#include "core/ops/motion.h"
#include "core/ops/move.h"
#include "core/ops/status.h"
#include "core/sim/virtual_cell.h"

namespace stria::cli {

namespace {
WorkspaceBox parseWorkspace(const std::string& v) {
  double b[6];
  char tail = 0;
  if (std::sscanf(v.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf%c", &b[0], &b[1], &b[2], &b[3], &b[4], &b[5],
                  &tail) != 6 ||
      !(b[0] < b[3] && b[1] < b[4] && b[2] < b[5]))
    throw UsageError(
        "move: --workspace must be xmin,ymin,zmin,xmax,ymax,zmax in mm (base), "
        "each min below its max; got '" +
        v + "'");
  WorkspaceBox box;
  box.min = Eigen::Vector3d(b[0], b[1], b[2]);
  box.max = Eigen::Vector3d(b[3], b[4], b[5]);
  return box;
}

std::optional<RobotModel> robotModelOption(const std::optional<std::string>& name) {
  if (!name) return std::nullopt;
  try {
    return loadRobotModel(*name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--robot-model: ") + e.what());
  }
}
}  // namespace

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
  if (auto v = args.value("--workspace")) o.workspace = parseWorkspace(*v);
  const auto robot_name = args.value("--robot");
  const bool real_robot = robot_name && robot_name->rfind("ur://", 0) == 0;
  if (robot_name && *robot_name != "virtual" && !real_robot)
    throw UsageError("move: --robot must be 'virtual' or ur://host[:rtde_port[:secondary_port]]");
  const std::optional<RobotModel> model = robotModelOption(args.value("--robot-model"));
  sim::Rig rig = rigOption(args);
  const bool dry_run = args.flag("--dry-run") || !robot_name;
  const bool yes = args.flag("--yes");
  const double joint_speed = args.number("--joint-speed", 10);
  ops::MotionOptions motion;
  motion.settle_s = args.number("--settle", motion.settle_s);
  motion.arrival_mm = args.number("--arrival-mm", motion.arrival_mm);
  motion.arrival_deg = args.number("--arrival-deg", motion.arrival_deg);
  const bool json = args.flag("--json");
  const bool allow_stale = args.flag("--allow-stale");
  args.finish();
  if (real_robot && !dry_run && !yes)
    throw UsageError("move: moving a real robot needs --yes (or plan only with --dry-run)");
  if (!(joint_speed > 0)) throw UsageError("move: --joint-speed must be > 0 (deg/s)");
  try {
    motion.check();
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("move: ") + e.what());
  }
  // A stale section (computed from one that changed since) is refused before anything connects,
  // unless --allow-stale; a missing or unreadable file is reported by the planning below.
  std::vector<ops::SectionStatus> stale;
  if (std::filesystem::exists(o.calib)) {
    std::optional<RigCalibration> calib;
    try {
      calib = readCalibration(o.calib);
    } catch (const std::exception&) {
    }
    if (calib) {
      ops::refuseStaleForMove(*calib, o.calib, allow_stale);
      stale = ops::staleSections(*calib, {"camera", "galvo", "laser", "handeye", "tool"});
      for (const auto& s : stale)
        std::fprintf(stderr, "move: WARNING the %s section is stale (--allow-stale): %s\n",
                     s.name.c_str(), s.reason.c_str());
    }
  }
  // The virtual rig's arm (or the model asked for) plans a dry run without --robot and drives
  // --robot virtual; a real robot is planned with its controller's kinematics only.
  if (model && !real_robot) sim::useRobotModel(rig, *model);

  // Ctrl-C / SIGTERM while a real robot moves must send a stop, not just end the process: the
  // signals are blocked in every thread (before the driver starts its threads) and polled.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  if (real_robot) pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  std::unique_ptr<devices::UrRobot> ur;
  std::unique_ptr<sim::VirtualCell> cell;
  devices::Robot* robot = nullptr;
  if (real_robot) {
    const devices::UrAddress a = devices::parseUrAddress(*robot_name);
    devices::UrRobotOptions uo;
    uo.rtde_port = a.rtde_port;
    uo.secondary_port = a.secondary_port;
    uo.workspace = o.workspace;
    uo.model = model;
    ur = std::make_unique<devices::UrRobot>(a.host, uo);
    ur->connect();
    robot = ur.get();
  } else if (!dry_run) {
    sim::VirtualCellOptions vo;
    cell = std::make_unique<sim::VirtualCell>(rig, vo);
    cell->robot().setWorkspace(o.workspace);
    robot = &cell->robot();
  }
  if (robot) {
    o.robot = robot->kinematics();  // throws, naming why, when a real robot has none
    o.current_joints = robot->status().joints;
  } else {
    o.robot = rig.robot.nominal;
    o.current_joints = rig.robot.home_joints;
  }
  const std::string convention_name = robot ? robot->convention() : rig.robot.convention;
  checkUsage(o);
  const RotationConvention conv = parseRotationConvention(convention_name);
  const ops::MovePlan plan = ops::planMove(o);

  std::optional<ops::MotionResult> moved;
  if (!dry_run && robot) {
    // The one motion executor: send, wait for the end of the move and the arm's standstill,
    // check arrival; a signal cancels it (and sends a stop).
    const timespec no_wait{0, 0};
    const Progress interrupt = [&](double, std::string_view) {
      return !real_robot || sigtimedwait(&stop_signals, nullptr, &no_wait) <= 0;
    };
    moved = ops::moveAndSettle(*robot, ops::MotionCommand::toJoints(plan.joints, joint_speed),
                               motion, interrupt);
    if (moved->outcome == ops::MotionOutcome::Cancelled)
      throw std::runtime_error("move: interrupted; stop sent to " + robot->description());
    ops::requireArrived(*moved);
  }
  std::vector<double> joints_deg;
  for (Eigen::Index i = 0; i < plan.joints.size(); ++i)
    joints_deg.push_back(plan.joints[i] * 180 / M_PI);
  if (json) {
    nlohmann::json j;
    j["T_base_flange"] = rowMajorJson(plan.T_base_flange);
    j["flange_pose"] = {{"convention", convention_name},
                        {"values", poseValues(plan.T_base_flange, conv)}};
    j["T_base_tool"] = rowMajorJson(plan.T_base_tool);
    j["target_base_mm"] = vec3Json(plan.T_base_target.translation());
    j["joints_deg"] = joints_deg;
    j["orientation"] = o.orientation.toString();
    j["executed"] = moved.has_value();
    j["kinematics_source"] = robot ? robot->kinematicsSource() : "virtual:" + rig.robot.model_name;
    predictedErrorJson(plan.predicted_error, j);
    if (!stale.empty()) {
      j["stale_sections"] = nlohmann::json::array();
      for (const auto& s : stale)
        j["stale_sections"].push_back({{"name", s.name}, {"reason", s.reason}});
    }
    if (moved) {
      j["reported_T_base_flange"] = rowMajorJson(moved->final_status.T_base_flange);
      j["arrival_error_mm"] = moved->arrival_error_mm;
      j["arrival_error_deg"] = moved->arrival_error_deg;
      j["settle_s"] = moved->settle_s;
      j["motion_s"] = moved->motion_s;
    }
    printJson(j);
    return 0;
  }
  const Eigen::Vector3d t = plan.T_base_target.translation();
  std::printf("target in base: (%.3f, %.3f, %.3f) mm, orientation %s\n", t.x(), t.y(), t.z(),
              o.orientation.toString().c_str());
  std::printf("flange pose:    %s\n", formatPose(plan.T_base_flange, conv).c_str());
  printPredictedError(plan.predicted_error, "flange");
  std::printf("joints (deg):  ");
  for (double q : joints_deg) std::printf(" %9.4f", q);
  std::printf("\n");
  std::printf("kinematics:     %s\n",
              (robot ? robot->kinematicsSource() : "virtual:" + rig.robot.model_name).c_str());
  if (moved)
    std::printf(
        "%s moved; controller reports %s\narrival error %.4f mm / %.5f deg, settled in "
        "%.2f s\n",
        robot->description().c_str(), formatPose(moved->final_status.T_base_flange, conv).c_str(),
        moved->arrival_error_mm, moved->arrival_error_deg, moved->settle_s);
  else
    std::printf("%s: nothing moved\n", robot_name ? "--dry-run" : "no --robot given");
  return 0;
}

}  // namespace stria::cli
