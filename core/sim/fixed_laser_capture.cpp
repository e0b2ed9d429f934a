#include "core/sim/fixed_laser_capture.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/io/atomic_write.h"
#include "core/io/laser_capture.h"
#include "core/io/session.h"
#include "core/sim/capture_steps.h"
#include "core/sim/galvo_sim.h"
#include "core/sim/view_plan.h"

namespace stria::sim {
namespace fs = std::filesystem;

namespace {

void requireFixedLaser(const Rig& rig, const char* what) {
  if (rig.has_galvo)
    throw std::invalid_argument(std::string("simulate: ") + what + " needs a rig with a fixed " +
                                "laser (galvo: none); rig '" + rig.name + "' has a galvo");
}

// A pose whose z axis is tilted `tilt` (rad) from the camera's z about an in-plane axis at
// `axis` (rad), centred on the point of the laser sheet that the image point (u, v) sees at
// depth `depth_mm` along the sheet.
Pose tiltedPoseOnSheet(const CameraModel& cam, const LaserSheet& sheet, double v, double depth_mm,
                       double tilt, double axis) {
  // The image row v's ray that meets the sheet: search along the row for the sheet's crossing.
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_gap = 1e18;
  for (int u = 0; u < cam.width; u += 4) {
    const Eigen::Vector3d ray = cam.ray({u, v});
    const double denom = sheet.normal.dot(ray);
    if (std::abs(denom) < 1e-9) continue;
    const double t = -sheet.d / denom;
    if (t <= 0) continue;
    const Eigen::Vector3d p = ray * t;
    const double gap = std::abs(p.z() - depth_mm);
    if (gap < best_gap) {
      best_gap = gap;
      best = p;
    }
  }
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(axis), std::sin(axis), 0)).matrix();
  T.translation() = best;
  return T;
}

// Board poses for the laser set: the line across the pattern's middle band, at depths spread
// over the working range and tilted about varied axes (tilts and depths pin the plane down).
std::vector<Pose> planLaserBoards(CaptureContext& ctx, int poses, const LaserSheet& sheet) {
  const Rig& rig = ctx.rig;
  const CameraModel& cam = rig.camera.model;
  std::mt19937_64 rng(ctx.seed * 53 + 11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : boardOutline(rig.board)) centre += p / 4.0;
  const double min_length =
      0.6 * (std::min(rig.board.spec.cols, rig.board.spec.rows) - 1) * rig.board.spec.spacing_mm;
  std::vector<Pose> out;
  for (int k = 0; k < poses; ++k) {
    bool found = false;
    for (int attempt = 0; attempt < 600 && !found; ++attempt) {
      const double depth = 700 + 180 * ((k % 3) / 2.0) + 30 * (unit(rng) - 0.5);
      const double v = cam.height * (0.35 + 0.3 * unit(rng));
      Pose T = tiltedPoseOnSheet(cam, sheet, v, depth, (10 + 20 * unit(rng)) * M_PI / 180,
                                 unit(rng) * 2 * M_PI);
      // The line crosses the board off its centre by up to a third of its width either way,
      // which also keeps near boards inside the image.
      T.translation() += sheet.normal * (0.66 * centre.x() * (2 * unit(rng) - 1));
      T.translation() -= T.linear() * centre;
      if (capture_steps::stripeLengthOnBoard(rig, T, sheet, capture_steps::BoardRegion::Pattern) >=
              min_length &&
          boardFullyVisible(rig, T, 8) && capture_steps::boardPlaceable(ctx, T)) {
        out.push_back(T);
        found = true;
      }
    }
    if (!found)
      throw std::runtime_error("simulate: cannot place laser board " + viewName("pose", k) +
                               " where the fixed laser's line crosses it");
  }
  return out;
}

}  // namespace

void captureLaserSet(CaptureContext& ctx, const LaserCapturePlan& plan, const Progress& progress) {
  const Rig& rig = ctx.rig;
  requireFixedLaser(rig, "a laser set");
  if (plan.poses < 2) throw std::invalid_argument("simulate: the laser set needs >= 2 board poses");
  const LaserSheet sheet = fixedLaserSheet(rig);
  const std::vector<Pose> boards = planLaserBoards(ctx, plan.poses, sheet);
  ctx.truth.fixed_laser = true;
  ctx.truth.laser_plane_normal = sheet.normal;
  ctx.truth.laser_plane_d_mm = -sheet.d;
  for (int k = 0; k < plan.poses; ++k) {
    const std::string name = viewName("pose", k);
    reportProgress(progress, static_cast<double>(k) / plan.poses, "laser " + name);
    const auto [state, T_cam_board] = capture_steps::holdBoard(ctx, boards[k], name);
    const fs::path dir = ctx.session / kLaserDir / name;
    fs::create_directories(dir);
    capture_steps::writeFlangePose(ctx, state, dir / "pose.yaml");
    const StaticScene scene(ctx.renderer, capture_steps::sceneWithBoard(rig, T_cam_board));
    const uint64_t seed = ctx.seed * 8111 + static_cast<uint64_t>(k) * 100;
    LaserCaptureIndex index;
    index.exposure = plan.exposure;
    index.laser_off = "laser_off.png";
    index.laser_off_exposure = 1.0;  // the board image at full exposure (best corners)
    writeImageAtomic(dir / index.laser_off,
                     ctx.renderer.expose(scene.baseRadiance(), seed, ctx.noise, 1.0));
    index.voltages = {0.0};  // a fixed laser: the voltage is ignored (docs/session-layout.md)
    index.files = {"laser_on.png"};
    writeImageAtomic(dir / index.files[0], ctx.renderer.expose(scene.radiance(sheet), seed + 1,
                                                               ctx.noise, plan.exposure));
    writeLaserCaptureIndex(dir / kGalvoIndexFile, index);
    ctx.truth.laser_poses.push_back({name, T_cam_board, {0.0}, {0.0}});
    capture_steps::saveTruth(ctx);
  }
  reportProgress(progress, 1.0, "laser set done");
}

void capturePlates(CaptureContext& ctx, const PlateCapturePlan& plan, const Progress& progress) {
  const Rig& rig = ctx.rig;
  requireFixedLaser(rig, "plate captures");
  const CameraModel& cam = rig.camera.model;
  const LaserSheet sheet = fixedLaserSheet(rig);
  std::mt19937_64 rng(ctx.seed * 67 + 13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double hx = plan.size_x_mm / 2, hy = plan.size_y_mm / 2;
  const std::vector<Eigen::Vector3d> corners{
      {-hx, -hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0}};
  for (int k = 0; k < plan.plates; ++k) {
    const std::string name = viewName("plate", k);
    reportProgress(progress, static_cast<double>(k) / plan.plates, "plate " + name);
    // Depths across the working range, tilts of 5 to 25 deg about varied axes; the whole plate
    // in view and above the table.
    Pose T_cam_plate = Pose::Identity();
    bool found = false;
    for (int attempt = 0; attempt < 600 && !found; ++attempt) {
      const double depth = 680 + 180 * (plan.plates > 1 ? k / (plan.plates - 1.0) : 0.5);
      T_cam_plate = tiltedPoseOnSheet(cam, sheet, cam.height * (0.4 + 0.2 * unit(rng)), depth,
                                      (5 + 20 * unit(rng)) * M_PI / 180, unit(rng) * 2 * M_PI);
      found = true;
      for (const auto& c : corners) {
        const Eigen::Vector3d p = T_cam_plate * c;
        const Eigen::Vector2d px = cam.project(p);
        if (p.z() <= 0 || px.x() < 8 || px.y() < 8 || px.x() > cam.width - 8 ||
            px.y() > cam.height - 8 || (rig.camera.T_base_cam * p).z() < 20)
          found = false;
      }
    }
    if (!found) throw std::runtime_error("simulate: cannot place " + name + " under the laser");
    Scene scene;
    Surface plate;
    plate.T_cam_surface = T_cam_plate;
    for (const auto& c : corners) plate.polygon.emplace_back(c.x(), c.y());
    plate.albedo = plan.albedo;
    scene.surfaces.push_back(plate);
    const Pose T_cam_base = rig.camera.T_base_cam.inverse();
    for (const auto& obj : rig.objects) addObjectSurfaces(obj, T_cam_base, scene);
    const StaticScene prepared(ctx.renderer, std::move(scene));
    const fs::path dir = ctx.session / kScanDir / name;
    fs::create_directories(dir);
    const uint64_t seed = ctx.seed * 9001 + static_cast<uint64_t>(k) * 100;
    LaserCaptureIndex index;
    index.exposure = plan.exposure;
    index.laser_off = "laser_off.png";
    index.laser_off_exposure = plan.exposure;
    writeImageAtomic(dir / index.laser_off,
                     ctx.renderer.expose(prepared.baseRadiance(), seed, ctx.noise, plan.exposure));
    index.voltages = {0.0};
    index.files = {"frame_0000.png"};
    writeImageAtomic(dir / index.files[0], ctx.renderer.expose(prepared.radiance(sheet), seed + 1,
                                                               ctx.noise, plan.exposure));
    writeLaserCaptureIndex(dir / kScanIndexFile, index);
    GroundTruthScan gt;
    gt.name = name;
    gt.voltages = {0.0};
    gt.mirror_angles_rad = {0.0};
    gt.has_plate = true;
    gt.T_cam_plate = T_cam_plate;
    ctx.truth.scans.push_back(std::move(gt));
    capture_steps::saveTruth(ctx);
  }
  reportProgress(progress, 1.0, "plates done");
}

}  // namespace stria::sim
