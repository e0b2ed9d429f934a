#include "core/sim/capture.h"

#include "core/sim/capture_steps.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "core/io/atomic_write.h"
#include "core/io/laser_capture.h"
#include "core/io/session.h"
#include "core/sim/galvo_sim.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"
#include "core/stripe/stripe_exposure.h"

namespace stria::sim {
namespace fs = std::filesystem;

using capture_steps::boardPlaceable;
using capture_steps::BoardRegion;
using capture_steps::holdBoard;
using capture_steps::saveTruth;
using capture_steps::sceneWithBoard;
using capture_steps::stripeLengthOnBoard;
using capture_steps::writeFlangePose;

void captureCameraViews(CaptureContext& ctx, int views, const Progress& progress) {
  const Rig& rig = ctx.rig;
  fs::create_directories(ctx.session / session_files::kCameraDir);
  BoardViewPlanOptions plan;
  plan.views = views;
  plan.seed = ctx.seed;
  // Between ~650 mm and just above the table, which lies ~900 mm from the camera.
  plan.min_distance_mm = 650;
  plan.max_distance_mm = 880;
  // Strong tilts pin down the focal length and principal point (Zhang); up to the 45 deg an
  // engineer would use.
  plan.min_tilt_deg = 20;
  plan.max_tilt_deg = 45;
  const auto planned =
      planBoardViews(rig, plan, [&](const Pose& T) { return boardPlaceable(ctx, T); });
  for (int k = 0; k < views; ++k) {
    const std::string name = viewName("view", k);
    reportProgress(progress, static_cast<double>(k) / views, "camera view " + name);
    const auto [state, T_cam_board] = holdBoard(ctx, planned[k], name);
    const cv::Mat image = ctx.renderer.render(sceneWithBoard(rig, T_cam_board),
                                              ctx.seed * 1000003 + k, nullptr, ctx.noise);
    // Image and pose reach the disk before anything else happens.
    const fs::path dir = ctx.session / session_files::kCameraDir;
    writeImageAtomic(dir / (name + ".png"), image);
    writeFlangePose(ctx, state, dir / (name + ".yaml"));
    ctx.truth.camera_views.push_back({name, T_cam_board, state.T_base_flange_true});
    saveTruth(ctx);
  }
  reportProgress(progress, 1.0, "camera views done");
}

namespace {

// Plans the galvo set's board poses: alternately near the left and right of the field, far and
// near, each fully visible, above the table and reachable.
std::vector<Pose> planGalvoBoards(CaptureContext& ctx, int poses) {
  const Rig& rig = ctx.rig;
  const CameraModel& cam = rig.camera.model;
  std::mt19937_64 rng(ctx.seed * 31 + 7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : boardOutline(rig.board)) centre += p / 4.0;
  std::vector<Pose> out;
  for (int k = 0; k < poses; ++k) {
    bool found = false;
    for (int attempt = 0; attempt < 400 && !found; ++attempt) {
      // Start at the edge of the field and move inwards until the whole board is visible.
      const double inward = std::min(1.0, attempt / 300.0) * 0.3;
      const double side = (k % 2 == 0) ? 0.15 + inward : 0.85 - inward;
      const double u = cam.width * (side + 0.02 * (unit(rng) - 0.5));
      const double v = cam.height * (0.5 + 0.1 * (unit(rng) - 0.5));
      const double dist = ((k / 2) % 2 == 0 ? 850.0 : 670.0) + 30 * (unit(rng) - 0.5);
      const double tilt = (10 + 20 * unit(rng)) * M_PI / 180;
      const double axis = unit(rng) * 2 * M_PI;
      Pose T = Pose::Identity();
      T.linear() =
          Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(axis), std::sin(axis), 0)).matrix();
      T.translation() = cam.ray({u, v}) * dist - T.linear() * centre;
      if (boardFullyVisible(rig, T, 8) && boardPlaceable(ctx, T)) {
        out.push_back(T);
        found = true;
      }
    }
    if (!found)
      throw std::runtime_error("simulate: cannot place galvo board " + viewName("pose", k));
  }
  return out;
}

// The widest voltage interval in which the stripe crosses at least two boards over at least
// 40 % of the board's width, as an engineer checks on the live image before capturing.
std::pair<double, double> coveredVoltages(const Rig& rig, const std::vector<Pose>& boards) {
  const double min_length =
      0.4 * std::min(rig.board.spec.cols, rig.board.spec.rows) * rig.board.spec.spacing_mm;
  const int steps = 400;
  double best_lo = 0, best_hi = -1, lo = 0;
  bool in = false;
  for (int i = 0; i <= steps; ++i) {
    const double u =
        rig.galvo.voltage_min + (rig.galvo.voltage_max - rig.galvo.voltage_min) * i / steps;
    const LaserSheet sheet = laserSheetAtAngle(rig, mirrorAngle(rig.galvo, u));
    int hits = 0;
    for (const auto& T : boards)
      hits += stripeLengthOnBoard(rig, T, sheet, BoardRegion::Outline) >= min_length ? 1 : 0;
    if (hits >= 2 && !in) {
      in = true;
      lo = u;
    }
    if (in && (hits < 2 || i == steps)) {
      in = false;
      const double hi = hits >= 2 ? u : u - (rig.galvo.voltage_max - rig.galvo.voltage_min) / steps;
      if (hi - lo > best_hi - best_lo) {
        best_lo = lo;
        best_hi = hi;
      }
    }
  }
  if (best_hi <= best_lo)
    throw std::runtime_error(
        "simulate: no voltage range where the stripe crosses two galvo boards");
  return {best_lo, best_hi};
}

// The planned voltages whose stripe crosses the pattern (where calibration measures) of fewer
// than two boards over at least a quarter of its short side: the calibration will likely skip
// them. Names them, e.g. "-5.000 V (1 board), +3.600 V (0 boards)"; empty when none.
std::string voltagesWithoutTwoPatterns(const Rig& rig, const std::vector<Pose>& boards,
                                       const std::vector<double>& voltages) {
  const double min_length =
      0.25 * (std::min(rig.board.spec.cols, rig.board.spec.rows) - 1) * rig.board.spec.spacing_mm;
  std::string out;
  char buf[64];
  for (double u : voltages) {
    const LaserSheet sheet = laserSheetAtAngle(rig, mirrorAngle(rig.galvo, u));
    int hits = 0;
    for (const auto& T : boards)
      hits += stripeLengthOnBoard(rig, T, sheet, BoardRegion::Pattern) >= min_length ? 1 : 0;
    if (hits >= 2) continue;
    std::snprintf(buf, sizeof buf, "%+.3f V (%d board%s)", u, hits, hits == 1 ? "" : "s");
    out += (out.empty() ? "" : ", ") + std::string(buf);
  }
  return out;
}

}  // namespace

GalvoSetCoverage captureGalvoSet(CaptureContext& ctx, const GalvoCapturePlan& plan,
                                 const Progress& progress) {
  const Rig& rig = ctx.rig;
  if (plan.poses < 2 || plan.voltages < 2)
    throw std::invalid_argument("simulate: the galvo set needs >= 2 board poses and >= 2 voltages");
  GalvoSim galvo(rig, ctx.seed * 131 + 3);
  galvo.setJitterEnabled(ctx.noise);
  const std::vector<Pose> boards = planGalvoBoards(ctx, plan.poses);
  const auto [vmin, vmax] = coveredVoltages(rig, boards);
  std::vector<double> voltages;
  for (int i = 0; i < plan.voltages; ++i) {
    // Rounded to 0.1 mV, as a DAC would be commanded and as the file names show.
    const double u = vmin + (vmax - vmin) * i / (plan.voltages - 1);
    voltages.push_back(std::round(u * 1e4) / 1e4);
  }
  GalvoSetCoverage coverage{vmin, vmax, voltagesWithoutTwoPatterns(rig, boards, voltages)};
  if (!coverage.uncovered.empty())
    reportProgress(progress, 0.0,
                   "galvo set: the stripe crosses the pattern of fewer than two "
                   "boards at " +
                       coverage.uncovered);
  for (int k = 0; k < plan.poses; ++k) {
    const std::string name = viewName("pose", k);
    reportProgress(progress, static_cast<double>(k) / plan.poses, "galvo " + name);
    const auto [state, T_cam_board] = holdBoard(ctx, boards[k], name);
    const fs::path dir = ctx.session / kGalvoDir / name;
    fs::create_directories(dir);
    writeFlangePose(ctx, state, dir / "pose.yaml");
    const StaticScene scene(ctx.renderer, sceneWithBoard(rig, T_cam_board));
    const uint64_t base_seed = ctx.seed * 7777 + static_cast<uint64_t>(k) * 1000;
    LaserCaptureIndex index;
    index.exposure = plan.exposure;
    index.laser_off = "laser_off.png";
    // The board-pose image at full exposure (best corners); the laser images darker. The index
    // records both so the laser-off image can be scaled before it is subtracted.
    index.laser_off_exposure = 1.0;
    writeImageAtomic(
        dir / index.laser_off,
        ctx.renderer.expose(scene.baseRadiance(), base_seed, ctx.noise, index.laser_off_exposure));
    writeLaserCaptureIndex(dir / kGalvoIndexFile, index);
    GroundTruthGalvoPose gt;
    gt.name = name;
    gt.T_cam_board = T_cam_board;
    for (size_t i = 0; i < voltages.size(); ++i) {
      const LaserSheet sheet = galvo.command(voltages[i]);
      const std::string file = laserImageName(voltages[i]);
      writeImageAtomic(dir / file, ctx.renderer.expose(scene.radiance(sheet), base_seed + 1 + i,
                                                       ctx.noise, plan.exposure));
      index.voltages.push_back(voltages[i]);
      index.files.push_back(file);
      writeLaserCaptureIndex(dir / kGalvoIndexFile, index);
      gt.voltages.push_back(voltages[i]);
      gt.mirror_angles_rad.push_back(galvo.lastAngle());
    }
    ctx.truth.galvo_poses.push_back(std::move(gt));
    saveTruth(ctx);
  }
  reportProgress(progress, 1.0, "galvo set done");
  return coverage;
}

void captureScan(CaptureContext& ctx, const ScanPlan& plan, const Progress& progress) {
  const Rig& rig = ctx.rig;
  if (plan.steps < 2) throw std::invalid_argument("simulate: a scan needs >= 2 steps");
  GalvoSim galvo(rig, ctx.seed * 977 + 5);
  galvo.setJitterEnabled(ctx.noise);
  Scene scene;
  const Pose T_cam_base = rig.camera.T_base_cam.inverse();
  for (const auto& obj : rig.objects) addObjectSurfaces(obj, T_cam_base, scene);
  const StaticScene prepared(ctx.renderer, std::move(scene));
  const fs::path dir = ctx.session / kScanDir / plan.name;
  fs::create_directories(dir);
  double exposure = plan.exposure;
  if (plan.auto_exposure) {
    // As the scanner software would: test frames at a few voltages across the sweep.
    StripeExposureOptions eo;
    eo.full_scale_dn = std::ldexp(1.0, rig.camera.bit_depth) - 1;
    uint64_t test_seed = ctx.seed * 99991 + 888888;
    const StripeExposureResult e = chooseStripeExposure(
        plan.exposure,
        [&](double factor) {
          std::vector<cv::Mat> frames;
          for (double u : exposureTestVoltages(plan.from_volts, plan.to_volts))
            frames.push_back(ctx.renderer.expose(prepared.radiance(galvo.command(u)), test_seed++,
                                                 ctx.noise, factor));
          return frames;
        },
        eo);
    exposure = e.factor;
    reportProgress(progress, 0.0, describe(e));
  }
  LaserCaptureIndex index;
  index.exposure = exposure;
  if (plan.laser_off) {
    // The background frame first, at the sweep's exposure, as the scan processing expects.
    index.laser_off = "laser_off.png";
    index.laser_off_exposure = exposure;
    writeImageAtomic(dir / index.laser_off,
                     ctx.renderer.expose(prepared.baseRadiance(), ctx.seed * 99991 + 777777,
                                         ctx.noise, exposure));
    writeLaserCaptureIndex(dir / kScanIndexFile, index);
  }
  GroundTruthScan gt;
  gt.name = plan.name;
  for (int i = 0; i < plan.steps; ++i) {
    if (i % 10 == 0)
      reportProgress(progress, static_cast<double>(i) / plan.steps,
                     "scan frame " + std::to_string(i));
    const double u = plan.from_volts + (plan.to_volts - plan.from_volts) * i / (plan.steps - 1);
    const LaserSheet sheet = galvo.command(u);
    char file[32];
    std::snprintf(file, sizeof file, "frame_%04d.png", i);
    writeImageAtomic(dir / file, ctx.renderer.expose(prepared.radiance(sheet), ctx.seed * 99991 + i,
                                                     ctx.noise, exposure));
    index.voltages.push_back(u);
    index.files.push_back(file);
    gt.voltages.push_back(u);
    gt.mirror_angles_rad.push_back(galvo.lastAngle());
    writeLaserCaptureIndex(dir / kScanIndexFile, index);
  }
  ctx.truth.scans.push_back(std::move(gt));
  saveTruth(ctx);
  reportProgress(progress, 1.0, "scan done");
}

}  // namespace stria::sim
