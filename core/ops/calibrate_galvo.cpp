#include "core/ops/calibrate_galvo.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "core/camera/board_pose.h"
#include "core/camera/detect.h"
#include "core/io/calibration_file.h"
#include "core/io/laser_capture.h"
#include "core/io/session.h"
#include "core/ops/provenance.h"
#include "core/ops/step_files.h"
#include "core/stripe/background.h"
#include "core/stripe/laser_channel.h"

namespace stria::ops {
namespace fs = std::filesystem;

void GalvoSolveParams::check() const {
  if (!(inlier_threshold_mm > 0))
    throw std::invalid_argument("calibrate galvo: inlier threshold must be > 0");
  stripe.check();
}

void CalibrateGalvoOptions::check() const {
  checkStepFiles("calibrate galvo", calib, session, out);
  GalvoSolveParams::check();
}

namespace {

cv::Mat readImage(const fs::path& file) {
  const cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw std::runtime_error("'" + file.string() + "' is missing or not an image");
  return image;
}

// A loaded image that is neither mono nor colour is refused naming it.
cv::Mat checkedChannels(cv::Mat image, const std::string& label) {
  if (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)
    throw std::runtime_error("'" + label + "' is neither a mono nor a colour image (" +
                             std::to_string(image.channels()) + " channels)");
  return image;
}

GalvoCalibration solve(const std::vector<LaserPlaneObservation>& obs, const GalvoSolveParams& o,
                       GalvoModelType model) {
  GalvoCalibrationOptions g;
  g.model = model;
  g.quadratic_phi = o.quadratic_phi;
  g.inlier_threshold_mm = o.inlier_threshold_mm;
  g.model_jitter = o.model_jitter;
  if (model == GalvoModelType::Paper) return calibrateGalvo(obs, g);
  // The mirror model needs the side the laser comes from (incidence +45 or -45 degrees in the
  // galvo frame); the data tell which, so fit both and keep the better one.
  g.mirror_angle_rad = M_PI / 4;
  GalvoCalibration plus = calibrateGalvo(obs, g);
  g.mirror_angle_rad = -M_PI / 4;
  GalvoCalibration minus = calibrateGalvo(obs, g);
  return plus.rms_mm <= minus.rms_mm ? plus : minus;
}

}  // namespace

std::vector<GalvoPoseImages> readGalvoSession(const fs::path& session) {
  const auto folders = listIndexedFolders(session / kGalvoDir, kGalvoIndexFile);
  if (folders.empty())
    throw std::runtime_error("calibrate galvo: no galvo captures in '" +
                             (session / kGalvoDir).string() + "' (pose folders with " +
                             kGalvoIndexFile + ")");
  std::vector<GalvoPoseImages> poses;
  for (const fs::path& folder : folders) {
    const LaserCaptureIndex index = readLaserCaptureIndex(folder / kGalvoIndexFile);
    GalvoPoseImages p;
    p.name = folder.filename().string();
    p.off_name = index.laser_off;
    p.off_label = (folder / index.laser_off).string();
    if (index.laser_off.empty()) p.problem = "no laser-off image listed";
    p.laser_off = [file = folder / index.laser_off] { return readImage(file); };
    p.exposure = index.exposure;
    p.laser_off_exposure = index.laser_off_exposure;
    p.voltages = index.voltages;
    std::vector<fs::path> files;
    for (const auto& f : index.files) {
      files.push_back(folder / f);
      p.labels.push_back(files.back().string());
    }
    p.laser_image = [files](size_t i) { return readImage(files.at(i)); };
    poses.push_back(std::move(p));
  }
  return poses;
}

CalibrateGalvoResult solveGalvo(const std::vector<GalvoPoseImages>& poses,
                                const CameraModel& camera, const BoardSpec& board,
                                const GalvoSolveParams& o, const Progress& progress) {
  o.check();
  const auto start = std::chrono::steady_clock::now();
  if (poses.empty()) throw std::runtime_error("calibrate galvo: no galvo captures");
  CalibrateGalvoResult r;
  std::map<double, LaserPlaneObservation> by_voltage;
  for (size_t k = 0; k < poses.size(); ++k) {
    const GalvoPoseImages& pose = poses[k];
    const std::string& pose_name = pose.name;
    reportProgress(progress, 0.8 * k / poses.size(), "galvo " + pose_name);
    if (!pose.problem.empty()) {
      r.skipped_poses.push_back(pose_name + ": " + pose.problem);
      continue;
    }
    const cv::Mat off_raw = checkedChannels(pose.laser_off(), pose.off_label);
    // Colour images: the laser's channel (auto: where the first laser image outshines the
    // laser-off image most), the same for every image of the pose.
    LaserChannel channel = o.channel;
    if (off_raw.channels() > 1 && channel == LaserChannel::Auto) {
      if (pose.voltages.empty()) {
        channel = LaserChannel::Gray;
      } else {
        const cv::Mat first = checkedChannels(pose.laser_image(0), pose.labels[0]);
        if (first.size() != off_raw.size() || first.type() != off_raw.type())
          throw std::runtime_error("calibrate galvo: '" + pose.labels[0] +
                                   "' differs in size or type from " + pose.off_name);
        channel = pickLaserChannel(first, off_raw);
      }
    }
    const std::string channel_name = off_raw.channels() > 1 ? toString(channel) : "mono";
    if (std::find(r.channels.begin(), r.channels.end(), channel_name) == r.channels.end())
      r.channels.push_back(channel_name);
    const cv::Mat off = laserChannelImage(off_raw, channel);
    if (off.cols != camera.width || off.rows != camera.height)
      throw std::runtime_error("calibrate galvo: '" + pose.off_label + "' is " +
                               std::to_string(off.cols) + "x" + std::to_string(off.rows) +
                               " but the camera is calibrated for " + std::to_string(camera.width) +
                               "x" + std::to_string(camera.height));
    const Detection det = detectBoard(off, board);
    if (!det.found) {
      r.skipped_poses.push_back(pose_name + ": board " + board.toString() + " not found in " +
                                pose.off_name);
      continue;
    }
    const BoardPose bp = estimateBoardPose(camera, board, det);
    const Eigen::Vector3d n = bp.T_cam_board.linear().col(2);
    const Plane board_plane{n, -n.dot(bp.T_cam_board.translation())};
    StripeOptions stripe = o.stripe;
    // Only the bright print, away from its edges by the stripe's half-width and then some.
    stripe.mask = brightPrintMask(off, boardPatternMask(camera, board, bp.T_cam_board),
                                  3 * stripe.sigma_px + 2);
    ++r.poses_used;
    r.board_poses.push_back(bp.T_cam_board);
    for (size_t i = 0; i < pose.voltages.size(); ++i) {
      GalvoImageReport rep;
      rep.pose = pose_name;
      rep.file = fs::path(pose.labels[i]).filename().string();
      rep.voltage = pose.voltages[i];
      const cv::Mat on_raw = checkedChannels(pose.laser_image(i), pose.labels[i]);
      if (on_raw.size() != off_raw.size() || on_raw.type() != off_raw.type())
        throw std::runtime_error("calibrate galvo: '" + pose.labels[i] +
                                 "' differs in size or type from " + pose.off_name);
      const cv::Mat on = laserChannelImage(on_raw, channel);
      if (on.size() != off.size() || on.type() != off.type())
        throw std::runtime_error("calibrate galvo: '" + pose.labels[i] +
                                 "' differs in size or depth from " + pose.off_name);
      // The laser alone: the board's print and the ambient light cancel out (the laser-off
      // image scaled to the laser image's exposure).
      const cv::Mat laser = subtractLaserOff(on, off, pose.exposure, pose.laser_off_exposure);
      const StripeResult sr = extractStripe(laser, stripe);
      auto& obs = by_voltage[pose.voltages[i]];
      obs.voltage = pose.voltages[i];
      for (const auto& p : sr.points) {
        const Eigen::Vector3d ray = camera.ray({p.u, p.v});
        const auto hit = intersectRayPlane(Eigen::Vector3d::Zero(), ray, board_plane);
        if (!hit) continue;
        obs.points_cam.push_back(*hit);
        obs.pose_index.push_back(static_cast<int>(k));
        ++rep.points;
      }
      if (rep.points < 10)
        rep.skipped = "stripe not on the board (" + std::to_string(rep.points) + " points)";
      r.images.push_back(rep);
    }
  }
  std::vector<LaserPlaneObservation> observations;
  for (auto& [u, obs] : by_voltage) {
    // Drop the points of poses whose stripe missed the board: too few to mean anything.
    std::map<int, int> count;
    for (int p : obs.pose_index) ++count[p];
    LaserPlaneObservation kept;
    kept.voltage = u;
    for (size_t j = 0; j < obs.points_cam.size(); ++j)
      if (count[obs.pose_index[j]] >= 10) {
        kept.points_cam.push_back(obs.points_cam[j]);
        kept.pose_index.push_back(obs.pose_index[j]);
      }
    std::map<int, int> kept_poses;
    for (int p : kept.pose_index) ++kept_poses[p];
    if (kept_poses.size() < 2) {
      r.skipped_voltages.push_back(voltageLabel(u) + ": stripe on " +
                                   std::to_string(kept_poses.size()) +
                                   " board pose(s); at least 2 are needed");
      continue;
    }
    observations.push_back(std::move(kept));
  }
  if (observations.size() < 3)
    throw std::runtime_error("calibrate galvo: only " + std::to_string(observations.size()) +
                             " voltages have the stripe on at least 2 board poses; at least 3 "
                             "are needed (move the boards so each voltage's stripe crosses two)");
  reportProgress(progress, 0.8, "fitting the galvo model");
  const GalvoModelType other_type =
      o.model == GalvoModelType::Paper ? GalvoModelType::Mirror : GalvoModelType::Paper;
  r.calibration = solve(observations, o, o.model);
  reportProgress(progress, 0.9, "fitting the other model for comparison");
  r.other = solve(observations, o, other_type);
  if (o.choose_better_model) {
    auto score = [](const GalvoCalibration& c) {
      return std::isfinite(c.holdout_rms_mm) ? c.holdout_rms_mm : c.rms_mm;
    };
    if (score(r.other) < score(r.calibration)) std::swap(r.calibration, r.other);
  }
  const GalvoModelType saved_other = r.other.model.type;
  // Voltages the galvo step itself skipped (no plane from their points), once each.
  for (const auto* c : {&r.calibration, &r.other})
    for (const auto& s : c->skipped_voltages)
      if (std::find(r.skipped_voltages.begin(), r.skipped_voltages.end(), s) ==
          r.skipped_voltages.end())
        r.skipped_voltages.push_back(s);

  GalvoSection& section = r.section;
  section.model = r.calibration.model;
  for (const auto& p : r.calibration.planes) section.voltages.push_back(p.voltage);
  section.plane_rms_mm = r.calibration.plane_rms_mm;
  section.phi_residuals_rad = r.calibration.phi_residuals_rad;
  section.rms_mm = r.calibration.rms_mm;
  section.holdout_rms_mm = r.calibration.holdout_rms_mm;
  section.other_model = toString(saved_other);
  section.other_rms_mm = r.other.rms_mm;
  section.other_holdout_rms_mm = r.other.holdout_rms_mm;
  section.solved_at = utcNowIso8601();
  section.provenance = newProvenance(
      toString(section.model.type),
      std::string("choose_better_model=") + (o.choose_better_model ? "1" : "0") +
          " quadratic_phi=" + (o.quadratic_phi ? "1" : "0") +
          " inlier_threshold_mm=" + formatReal(o.inlier_threshold_mm) +
          " model_jitter=" + (o.model_jitter ? "1" : "0") + " channel=" + toString(o.channel));
  reportProgress(progress, 1.0, "done");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

RigCalibration withGalvoResult(RigCalibration calib, const CameraSection& camera,
                               const CalibrateGalvoResult& result) {
  calib.camera = camera;  // the planes belong to the camera they were solved with
  calib.galvo = result.section;
  // Provenance: the camera section the planes were solved with (a solve without one, from
  // older code, stays without provenance).
  if (calib.galvo->provenance.known())
    calib.galvo->provenance.setInput("camera", sectionHash(camera));
  calib.software_version.clear();  // the writer's own version
  return calib;
}

CalibrateGalvoResult calibrateGalvoFromSession(const CalibrateGalvoOptions& o,
                                               const Progress& progress) {
  o.check();
  const auto start = std::chrono::steady_clock::now();
  RigCalibration calib = readCalibration(o.calib);
  if (!calib.camera)
    throw std::runtime_error("calibrate galvo: '" + o.calib.string() +
                             "' has no camera section; run `stria calibrate camera` first");
  const BoardSpec board = sessionBoard(o.session);
  const std::vector<GalvoPoseImages> poses = readGalvoSession(o.session);
  CalibrateGalvoResult r = solveGalvo(poses, calib.camera->model, board, o, progress);
  recordSessionCaptures(r.section.provenance, o.session, "galvo");
  // Re-read the output (it may be another file than --calib) to keep its other sections.
  const RigCalibration out = calibrationToUpdate(o.out, o.calib, calib);
  writeCalibration(o.out, withGalvoResult(out, *calib.camera, r));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace stria::ops
