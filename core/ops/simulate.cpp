#include "core/ops/simulate.h"

#include <chrono>
#include <stdexcept>

#include "core/io/calibration_file.h"
#include "core/io/session.h"
#include "core/sim/capture.h"
#include "core/sim/fixed_laser_capture.h"
#include "core/sim/ground_truth.h"
#include "core/sim/renderer.h"
#include "core/sim/robot_sim.h"
#include "stria/version.h"

namespace stria::ops {
namespace fs = std::filesystem;

void SimulateOptions::check() const {
  if (out_dir.empty()) throw std::invalid_argument("simulate: --out is required");
  auto range = [](const char* flag, int v, int lo, int hi) {
    if (v != 0 && (v < lo || v > hi))
      throw std::invalid_argument(std::string("simulate: ") + flag + " must be 0 or between " +
                                  std::to_string(lo) + " and " + std::to_string(hi) + " (got " +
                                  std::to_string(v) + ")");
  };
  range("--views", camera_views, 3, 500);
  range("--galvo-poses", galvo_poses, 2, 50);
  range("--scan-steps", scan_steps, 2, 10000);
  range("--handeye-poses", handeye_poses, 3, 500);
  if (galvo_poses != 0 && (galvo_voltages < 2 || galvo_voltages > 1000))
    throw std::invalid_argument("simulate: --galvo-voltages must be between 2 and 1000");
  if (fs::exists(out_dir) && !fs::is_directory(out_dir))
    throw std::invalid_argument("simulate: --out '" + out_dir.string() + "' is a file");
  if (fs::exists(out_dir / session_files::kInfo))
    throw std::invalid_argument("simulate: '" + out_dir.string() +
                                "' already holds a session; choose an empty folder");
  if (fs::is_directory(out_dir) && !fs::is_empty(out_dir))
    throw std::invalid_argument("simulate: --out '" + out_dir.string() +
                                "' is not empty; choose a new or empty folder");
}

SimulateResult simulate(const SimulateOptions& o, const Progress& progress) {
  o.check();
  const auto start = std::chrono::steady_clock::now();
  const sim::Rig& rig = o.rig;
  fs::create_directories(o.out_dir);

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
  truth.T_tool_board = rig.robot.T_tool_board;
  if (rig.has_galvo) truth.T_cam_galvo = rig.galvo.T_cam_galvo;

  reportProgress(progress, 0.0, "preparing the virtual camera");
  const sim::Renderer renderer(rig.camera);
  sim::RobotSim robot(rig.robot, o.seed * 7919 + 11);
  robot.setRepeatabilityEnabled(o.noise);
  sim::CaptureContext ctx{rig, renderer, robot, truth, o.out_dir, o.seed, o.noise};
  // Rough shares of the time, for the progress bar.
  const double w_cam = o.camera_views * 0.4,
               w_galvo = o.galvo_poses * (0.4 + 0.08 * o.galvo_voltages),
               w_he = o.handeye_poses * 0.5, w_scan = o.scan_steps * 0.08,
               total = w_cam + w_galvo + w_he + w_scan + 1e-9;
  SimulateResult r;
  if (o.camera_views > 0) {
    sim::captureCameraViews(ctx, o.camera_views, scaledProgress(progress, 0, w_cam / total));
    r.camera_views = o.camera_views;
  }
  if (o.galvo_poses > 0 && !rig.has_galvo) {
    // A fixed line laser: its plane's set (laser/) instead of the galvo's, one laser image each.
    sim::LaserCapturePlan plan;
    plan.poses = o.galvo_poses;
    sim::captureLaserSet(ctx, plan,
                         scaledProgress(progress, w_cam / total, (w_cam + w_galvo) / total));
    r.laser_images = o.galvo_poses * 2;
  } else if (o.galvo_poses > 0) {
    sim::GalvoCapturePlan plan;
    plan.poses = o.galvo_poses;
    plan.voltages = o.galvo_voltages;
    const sim::GalvoSetCoverage coverage = sim::captureGalvoSet(
        ctx, plan, scaledProgress(progress, w_cam / total, (w_cam + w_galvo) / total));
    r.galvo_from_volts = coverage.from_volts;
    r.galvo_to_volts = coverage.to_volts;
    r.galvo_uncovered = coverage.uncovered;
    r.galvo_images = o.galvo_poses * (o.galvo_voltages + 1);
  }
  if (o.handeye_poses > 0) {
    sim::HandEyeCapturePlan plan;
    plan.poses = o.handeye_poses;
    sim::captureHandEyeSet(
        ctx, plan,
        scaledProgress(progress, (w_cam + w_galvo) / total, (w_cam + w_galvo + w_he) / total));
    r.handeye_poses = o.handeye_poses;
  }
  if (o.scan_steps > 0 && !rig.has_galvo) {
    // A fixed laser sweeps nothing: plain plates at three depths under the line instead.
    sim::PlateCapturePlan plan;
    sim::capturePlates(ctx, plan, scaledProgress(progress, (w_cam + w_galvo + w_he) / total, 1.0));
    r.plates = plan.plates;
  } else if (o.scan_steps > 0) {
    sim::ScanPlan plan;
    plan.from_volts = rig.galvo.voltage_min;
    plan.to_volts = rig.galvo.voltage_max;
    plan.steps = o.scan_steps;
    sim::captureScan(ctx, plan, scaledProgress(progress, (w_cam + w_galvo + w_he) / total, 1.0));
    r.scan_frames = o.scan_steps;
  }
  sim::writeGroundTruth(o.out_dir / session_files::kGroundTruth, truth);
  reportProgress(progress, 1.0, "done");
  r.session_dir = o.out_dir;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace stria::ops
