#include "core/ops/simulate.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/io/atomic_write.h"
#include "core/io/calibration_file.h"
#include "core/io/session.h"
#include "core/sim/ground_truth.h"
#include "core/sim/renderer.h"
#include "core/sim/robot_sim.h"
#include "core/sim/view_plan.h"
#include "stria/version.h"

namespace stria::ops {
namespace fs = std::filesystem;

void SimulateOptions::check() const {
  if (out_dir.empty()) throw std::invalid_argument("simulate: --out is required");
  if (camera_views < 3 || camera_views > 500)
    throw std::invalid_argument("simulate: --views must be between 3 and 500 (got " +
                                std::to_string(camera_views) + ")");
  if (fs::exists(out_dir) && !fs::is_directory(out_dir))
    throw std::invalid_argument("simulate: --out '" + out_dir.string() + "' is a file");
  if (fs::exists(out_dir / session_files::kInfo))
    throw std::invalid_argument("simulate: '" + out_dir.string() +
                                "' already holds a session; choose an empty folder");
}

static std::vector<double> toDegrees(const Eigen::VectorXd& q) {
  std::vector<double> out;
  for (Eigen::Index i = 0; i < q.size(); ++i) out.push_back(q[i] * 180.0 / M_PI);
  return out;
}

SimulateResult simulate(const SimulateOptions& o, const Progress& progress) {
  o.check();
  const auto start = std::chrono::steady_clock::now();
  const sim::Rig& rig = o.rig;
  fs::create_directories(o.out_dir / session_files::kCameraDir);

  SessionInfo info;
  info.software_version = kVersion;
  info.created_at = utcNowIso8601();
  info.source = "virtual rig '" + rig.name + "' (seed " + std::to_string(o.seed) + ")";
  info.board = rig.board.spec.toString();
  info.image_width = rig.camera.model.width;
  info.image_height = rig.camera.model.height;
  info.bit_depth = rig.camera.bit_depth;
  info.robot_convention = rig.robot.convention;
  writeSessionInfo(o.out_dir, info);

  sim::GroundTruth truth;
  truth.rig = rig.name;
  truth.seed = o.seed;
  truth.camera = rig.camera.model;
  truth.T_base_cam = rig.camera.T_base_cam;
  truth.T_flange_board = rig.robot.T_flange_board;
  truth.T_flange_tool = rig.robot.T_flange_tool;

  reportProgress(progress, 0.0, "planning board views");
  sim::RobotSim robot(rig.robot, o.seed * 7919 + 11);
  robot.setRepeatabilityEnabled(o.noise);
  const Pose T_cam_base = rig.camera.T_base_cam.inverse();
  const Pose T_board_flange = rig.robot.T_flange_board.inverse();
  const auto outline = sim::boardOutline(rig.board);
  auto reachable = [&](const Pose& T_cam_board) {
    // The board must stay above the table (base z = 0) and the robot must reach it.
    for (const auto& p : outline)
      if ((rig.camera.T_base_cam * T_cam_board * p).z() < 20) return false;
    const Pose target = rig.camera.T_base_cam * T_cam_board * T_board_flange;
    return rig.robot.truth.inverse(target, robot.state().joints).has_value();
  };
  sim::BoardViewPlanOptions plan;
  plan.views = o.camera_views;
  plan.seed = o.seed;
  // Between ~650 mm and just above the table, which lies ~900 mm from the camera.
  plan.min_distance_mm = 650;
  plan.max_distance_mm = 880;
  const auto planned = sim::planBoardViews(rig, plan, reachable);

  const sim::Renderer renderer(rig.camera);
  for (int k = 0; k < o.camera_views; ++k) {
    const std::string name = viewName("view", k);
    reportProgress(progress, static_cast<double>(k) / o.camera_views, "rendering " + name);
    const Pose target = rig.camera.T_base_cam * planned[k] * T_board_flange;
    const auto state = robot.placeTrueFlange(target);
    if (!state) throw std::runtime_error("simulate: robot cannot reach " + name);
    // The board is where the real (perturbed) flange put it, not where it was planned.
    const Pose T_cam_board = T_cam_base * state->T_base_flange_true * rig.robot.T_flange_board;
    sim::Scene scene;
    scene.surfaces.push_back(sim::boardSurface(rig.board, T_cam_board));
    for (const auto& obj : rig.objects) sim::addObjectSurfaces(obj, T_cam_base, scene);
    const cv::Mat image = renderer.render(scene, o.seed * 1000003 + k, nullptr, o.noise);
    // Image and pose reach the disk before anything else happens.
    writeImageAtomic(o.out_dir / session_files::kCameraDir / (name + ".png"), image);
    RobotPoseRecord pose;
    pose.convention = rig.robot.convention;
    pose.T_base_flange = state->T_base_flange_reported;
    pose.joints_deg = toDegrees(state->joints);
    writeRobotPose(o.out_dir / session_files::kCameraDir / (name + ".yaml"), pose);
    truth.camera_views.push_back({name, T_cam_board, state->T_base_flange_true});
    sim::writeGroundTruth(o.out_dir / session_files::kGroundTruth, truth);
  }
  reportProgress(progress, 1.0, "done");
  SimulateResult r;
  r.session_dir = o.out_dir;
  r.camera_views = o.camera_views;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace stria::ops
