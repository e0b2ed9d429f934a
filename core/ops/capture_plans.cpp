#include "core/ops/capture_plans.h"

#include <stdexcept>

#include "core/camera/detect.h"
#include "core/ops/handeye_captures.h"

namespace stria::ops {
namespace fs = std::filesystem;

namespace {
devices::Robot& requireRobot(const CaptureDevices& d, const char* what) {
  if (!d.camera) throw std::invalid_argument(std::string(what) + ": no camera connected");
  if (!d.robot) throw std::invalid_argument(std::string(what) + ": needs a robot");
  return *d.robot;
}

void moveOrThrow(devices::Robot& robot, const MotionCommand& c, const MotionOptions& o,
                 const Progress& progress) {
  const MotionResult r = moveAndSettle(robot, c, o, progress);
  if (r.outcome == MotionOutcome::Cancelled) throw Cancelled();
  requireArrived(r);
}

// The board's corners in a fresh image with the arm settled; empty when not found.
std::vector<cv::Point2f> cornersNow(const CaptureDevices& d, const BoardSpec& board,
                                    const MotionOptions& o) {
  const StandstillResult still = waitForStandstill(*d.robot, o, 0);
  if (!still.still) throw std::runtime_error("capture plan: " + still.why);
  const Detection det = detectBoard(d.camera->grab().image, board);
  return det.found ? det.points : std::vector<cv::Point2f>{};
}
}  // namespace

void CameraPlanCaptureOptions::check() const {
  if (board_spec.empty()) throw std::invalid_argument("capture camera: the board is required");
  BoardSpec::parse(board_spec);
  if (views < 1 || views > 200)
    throw std::invalid_argument("capture camera: --plan must be 1..200");
  if (!(probe_speed_mm_s > 0) || !(joint_speed_deg_s > 0))
    throw std::invalid_argument("capture camera: speeds must be positive");
  motion.check();
}

void HandEyePlanCaptureOptions::check() const {
  if (board_spec.empty()) throw std::invalid_argument("capture handeye: the board is required");
  BoardSpec::parse(board_spec);
  if (poses < 4 || poses > 200)
    throw std::invalid_argument("capture handeye: --plan must be 4..200");
  if (!(joint_speed_deg_s > 0)) throw std::invalid_argument("capture handeye: speed must be > 0");
  motion.check();
}

CameraViewPlanFromHere planCameraViewsFromHere(const CaptureDevices& d, cv::Size image,
                                               const CameraPlanCaptureOptions& o,
                                               const Progress& progress) {
  o.check();
  devices::Robot& robot = requireRobot(d, "capture camera");
  const BoardSpec board = BoardSpec::parse(o.board_spec);
  requireKeepOutDeclared(robot.workspace().keep_out, "capture camera");
  const devices::RobotStatus start = robot.status();
  reportProgress(progress, 0.0, "probing: the board where it is now");
  const std::vector<cv::Point2f> start_corners = cornersNow(d, board, o.motion);
  if (start_corners.empty())
    throw std::runtime_error(
        "capture camera: the board is not in view at the robot's current pose; jog the robot so "
        "that the camera sees the whole board, then capture again");
  std::vector<std::vector<cv::Point2f>> probe_corners;
  const std::vector<Pose> probes = probePoses(start.T_base_flange, o.probes);
  for (size_t i = 0; i < probes.size(); ++i) {
    reportProgress(
        progress, 0.1 * i / probes.size(),
        "probing: small move " + std::to_string(i + 1) + " of " + std::to_string(probes.size()));
    moveOrThrow(robot, MotionCommand::toPose(probes[i], o.probe_speed_mm_s), o.motion, progress);
    probe_corners.push_back(cornersNow(d, board, o.motion));
  }
  moveOrThrow(robot, MotionCommand::toJoints(start.joints, o.joint_speed_deg_s), o.motion,
              progress);
  CameraViewPlanFromHere out{
      fitBoardImageModel(board, image, start.T_base_flange, start_corners, o.probes, probe_corners),
      {},
      {},
      start.joints};
  ViewPlanOptions plan_options = o.plan;
  plan_options.views = o.views;
  out.plan = planCameraViews(out.model, robot.kinematics(), robot.workspace(), start.joints,
                             plan_options, &out.refusals);
  return out;
}

PlanCaptureResult capturePlannedCameraViews(const CaptureDevices& d, const fs::path& session,
                                            const CameraPlanCaptureOptions& o,
                                            const Progress& progress) {
  o.check();
  devices::Robot& robot = requireRobot(d, "capture camera");
  requireKeepOutDeclared(robot.workspace().keep_out, "capture camera");
  const SessionInfo info = openCaptureSession(session, d, o.board_spec);
  const CameraViewPlanFromHere planned =
      planCameraViewsFromHere(d, cv::Size(info.image_width, info.image_height), o, progress);
  const std::vector<PlannedView>& plan = planned.plan;
  PlanCaptureResult r;
  r.keep_out_refused = planned.refusals.keep_out;
  r.last_keep_out = planned.refusals.last_keep_out;
  r.planned = static_cast<int>(plan.size());
  for (size_t i = 0; i < plan.size(); ++i) {
    const std::string station =
        "view " + std::to_string(i + 1) + " of " + std::to_string(plan.size());
    reportProgress(progress, 0.1 + 0.9 * i / plan.size(), station);
    const MotionResult m = moveAndSettle(
        robot, MotionCommand::toJoints(plan[i].joints, o.joint_speed_deg_s), o.motion, progress);
    if (m.outcome == MotionOutcome::Cancelled) throw Cancelled();
    if (!m.arrived()) {
      r.skipped.push_back(station + ": " + m.message);
      if (m.outcome != MotionOutcome::Refused) break;  // a motion that failed ends the run
      continue;
    }
    r.captured.push_back(captureCameraView(d, session, {o.motion}).name);
  }
  reportProgress(progress, 1.0, std::to_string(r.captured.size()) + " views captured");
  return r;
}

PlanCaptureResult capturePlannedHandEyePoses(const CaptureDevices& d, const fs::path& session,
                                             const CameraModel& camera,
                                             const HandEyePlanCaptureOptions& o,
                                             const Progress& progress) {
  o.check();
  devices::Robot& robot = requireRobot(d, "capture handeye");
  const BoardSpec board = BoardSpec::parse(o.board_spec);
  openCaptureSession(session, d, o.board_spec);
  requireKeepOutDeclared(robot.workspace().keep_out, "capture handeye");
  const devices::RobotStatus centre = robot.status();
  HandEyePlanInput in;
  in.kinematics = &robot.kinematics();
  in.workspace = robot.workspace();
  in.centre_joints = centre.joints;
  in.T_base_centre = centre.T_base_flange;
  in.setup = o.setup;
  in.camera = camera;
  in.board = board;
  HandEyePlanOptions plan_options = o.plan;
  plan_options.poses = o.poses;
  PlanCaptureResult r;
  auto visit = [&](const std::vector<PlannedPose>& poses, int done_before, int total) {
    for (size_t i = 0; i < poses.size(); ++i) {
      const std::string station =
          "pose " + std::to_string(done_before + i + 1) + " of " + std::to_string(total);
      reportProgress(progress, static_cast<double>(done_before + i) / total, station);
      const MotionResult m = moveAndSettle(
          robot, MotionCommand::toJoints(poses[i].joints, o.joint_speed_deg_s), o.motion, progress);
      if (m.outcome == MotionOutcome::Cancelled) throw Cancelled();
      if (!m.arrived()) {
        r.skipped.push_back(station + ": " + m.message);
        if (m.outcome != MotionOutcome::Refused) return false;
        continue;
      }
      r.captured.push_back(captureHandEyePose(d, session, {o.motion}).name);
    }
    return true;
  };
  // Probe stations first (where the board sits on the flange is not known yet) ...
  const HandEyePlan probes = planHandEyePoses(in, plan_options);
  r.planned = static_cast<int>(probes.poses.size()) + probes.deferred;
  r.keep_out_refused = probes.keep_out;
  r.last_keep_out = probes.last_keep_out;
  if (!visit(probes.poses, 0, r.planned) || probes.deferred == 0) return r;
  // ... then the rest from the estimate those captures give.
  const HandEyeChecks checks =
      checkHandEyeCaptures(loadHandEyeCaptures(session, board, &camera), o.setup);
  if (!checks.estimate)
    throw std::runtime_error("capture handeye: the probe captures give no estimate (" +
                             (checks.motion_problem.empty()
                                  ? std::to_string(checks.usable) + " usable poses"
                                  : checks.motion_problem) +
                             "); " + std::to_string(r.captured.size()) + " poses are on disk");
  in.estimate = checks.estimate;
  moveOrThrow(robot, MotionCommand::toJoints(centre.joints, o.joint_speed_deg_s), o.motion,
              progress);
  HandEyePlanOptions rest = plan_options;
  rest.poses = probes.deferred;
  rest.seed = plan_options.seed + 1;
  const HandEyePlan plan = planHandEyePoses(in, rest);
  r.planned = static_cast<int>(probes.poses.size() + plan.poses.size());
  r.keep_out_refused += plan.keep_out;
  if (!plan.last_keep_out.empty()) r.last_keep_out = plan.last_keep_out;
  visit(plan.poses, static_cast<int>(probes.poses.size()), r.planned);
  reportProgress(progress, 1.0, std::to_string(r.captured.size()) + " poses captured");
  return r;
}

}  // namespace stria::ops
