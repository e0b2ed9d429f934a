#include "core/ops/calibrate_laser.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "core/camera/board_pose.h"
#include "core/camera/detect.h"
#include "core/galvo/laser_plane.h"
#include "core/io/calibration_file.h"
#include "core/io/laser_capture.h"
#include "core/io/session.h"
#include "core/ops/provenance.h"
#include "core/ops/step_files.h"
#include "core/stripe/background.h"

namespace stria::ops {
namespace fs = std::filesystem;

void CalibrateLaserOptions::check() const {
  checkStepFiles("calibrate laser", calib, session, out);
  if (!(inlier_threshold_mm > 0) || !std::isfinite(inlier_threshold_mm))
    throw std::invalid_argument("calibrate laser: --inlier-mm must be > 0");
  stripe.check();
}

namespace {

cv::Mat readImage(const fs::path& file) {
  const cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty())
    throw std::runtime_error("calibrate laser: '" + file.string() + "' is missing or not an image");
  if (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)
    throw std::runtime_error("calibrate laser: '" + file.string() +
                             "' is neither a mono nor a colour image");
  return image;
}

// The pose folders to read: laser/ first, else galvo/ when it holds a single voltage.
std::vector<fs::path> poseFolders(const fs::path& session, std::string* source) {
  auto poses = listIndexedFolders(session / kLaserDir, kGalvoIndexFile);
  if (!poses.empty()) {
    *source = kLaserDir;
    for (const auto& p : poses) {
      const LaserCaptureIndex index = readLaserCaptureIndex(p / kGalvoIndexFile);
      if (index.files.size() != 1)
        throw std::runtime_error("calibrate laser: '" + (p / kGalvoIndexFile).string() +
                                 "' lists " + std::to_string(index.files.size()) +
                                 " laser images; a fixed-laser pose has exactly one");
    }
    return poses;
  }
  poses = listIndexedFolders(session / kGalvoDir, kGalvoIndexFile);
  if (poses.empty())
    throw std::runtime_error(
        "calibrate laser: no laser captures in '" + (session / kLaserDir).string() + "' nor '" +
        (session / kGalvoDir).string() + "' (pose folders with " + kGalvoIndexFile + ")");
  *source = kGalvoDir;
  double voltage = 0;
  bool first = true;
  for (const auto& p : poses) {
    const LaserCaptureIndex index = readLaserCaptureIndex(p / kGalvoIndexFile);
    for (double u : index.voltages) {
      if (!first && u != voltage)
        throw std::runtime_error(
            "calibrate laser: '" + (session / kGalvoDir).string() +
            "' holds images at more than one galvo voltage (e.g. in '" +
            (p / kGalvoIndexFile).string() +
            "'); a fixed laser has one plane: use `stria calibrate galvo`, or a laser/ set");
      voltage = u;
      first = false;
    }
  }
  return poses;
}

}  // namespace

CalibrateLaserResult calibrateLaserFromSession(const CalibrateLaserOptions& o,
                                               const Progress& progress) {
  o.check();
  const auto start = std::chrono::steady_clock::now();
  RigCalibration calib = readCalibration(o.calib);
  if (!calib.camera)
    throw std::runtime_error("calibrate laser: '" + o.calib.string() +
                             "' has no camera section; run `stria calibrate camera` first");
  const CameraModel& camera = calib.camera->model;
  const BoardSpec board = sessionBoard(o.session);
  CalibrateLaserResult r;
  const auto poses = poseFolders(o.session, &r.source);

  LaserPlaneObservation obs;
  for (size_t k = 0; k < poses.size(); ++k) {
    const std::string pose_name = poses[k].filename().string();
    reportProgress(progress, 0.9 * k / poses.size(), "laser " + pose_name);
    const LaserCaptureIndex index = readLaserCaptureIndex(poses[k] / kGalvoIndexFile);
    if (index.laser_off.empty()) {
      r.skipped_poses.push_back(pose_name + ": no laser-off image listed");
      continue;
    }
    const cv::Mat off_raw = readImage(poses[k] / index.laser_off);
    if (off_raw.cols != camera.width || off_raw.rows != camera.height)
      throw std::runtime_error("calibrate laser: '" + (poses[k] / index.laser_off).string() +
                               "' is " + std::to_string(off_raw.cols) + "x" +
                               std::to_string(off_raw.rows) + " but the camera is calibrated for " +
                               std::to_string(camera.width) + "x" + std::to_string(camera.height));
    LaserChannel channel = o.channel;
    std::vector<cv::Mat> ons;
    for (const auto& f : index.files) {
      ons.push_back(readImage(poses[k] / f));
      if (ons.back().size() != off_raw.size() || ons.back().type() != off_raw.type())
        throw std::runtime_error("calibrate laser: '" + (poses[k] / f).string() +
                                 "' differs in size or type from " + index.laser_off);
    }
    if (off_raw.channels() > 1 && channel == LaserChannel::Auto)
      channel = ons.empty() ? LaserChannel::Gray : pickLaserChannel(ons.front(), off_raw);
    const std::string channel_name = off_raw.channels() > 1 ? toString(channel) : "mono";
    if (std::find(r.channels.begin(), r.channels.end(), channel_name) == r.channels.end())
      r.channels.push_back(channel_name);
    const cv::Mat off = laserChannelImage(off_raw, channel);
    const Detection det = detectBoard(off, board);
    if (!det.found) {
      r.skipped_poses.push_back(pose_name + ": board " + board.toString() + " not found in " +
                                index.laser_off);
      continue;
    }
    const BoardPose bp = estimateBoardPose(camera, board, det.points);
    const Eigen::Vector3d n = bp.T_cam_board.linear().col(2);
    const Plane board_plane{n, -n.dot(bp.T_cam_board.translation())};
    StripeOptions stripe = o.stripe;
    stripe.mask = brightPrintMask(off, boardPatternMask(camera, board, bp.T_cam_board),
                                  3 * stripe.sigma_px + 2);
    int points = 0;
    for (const cv::Mat& on_raw : ons) {
      const cv::Mat laser = subtractLaserOff(laserChannelImage(on_raw, channel), off,
                                             index.exposure, index.laser_off_exposure);
      for (const auto& p : extractStripe(laser, stripe).points) {
        const auto hit =
            intersectRayPlane(Eigen::Vector3d::Zero(), camera.ray({p.u, p.v}), board_plane);
        if (!hit) continue;
        obs.points_cam.push_back(*hit);
        obs.pose_index.push_back(static_cast<int>(k));
        ++points;
      }
    }
    if (points < 10) {
      obs.points_cam.resize(obs.points_cam.size() - points);
      obs.pose_index.resize(obs.pose_index.size() - points);
      r.skipped_poses.push_back(pose_name + ": stripe not on the board (" + std::to_string(points) +
                                " points)");
      continue;
    }
    ++r.poses_used;
  }
  if (r.poses_used < 2)
    throw std::runtime_error("calibrate laser: the stripe is on the board in only " +
                             std::to_string(r.poses_used) +
                             " board pose(s); at least 2 are needed (tilt and move the board "
                             "between poses)");
  reportProgress(progress, 0.9, "fitting the laser plane");
  LaserPlaneFit fit;
  try {
    fit = fitLaserPlane(obs, o.inlier_threshold_mm);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("calibrate laser: ") + e.what());
  }
  r.plane = fit.plane;
  r.rms_mm = fit.rms_mm;
  r.points = fit.points;
  r.inliers = fit.inliers;
  // Least-squares uncertainty from the inliers' spread in the plane.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i : fit.inlier_indices) c += obs.points_cam[i];
  c /= fit.inliers;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (int i : fit.inlier_indices)
    S += (obs.points_cam[i] - c) * (obs.points_cam[i] - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);  // ascending: [0] ~ across the plane
  const double spread = std::max(es.eigenvalues()(1), 1e-12);
  r.std_angle_deg = fit.rms_mm / std::sqrt(spread) * 180 / M_PI;
  r.std_offset_mm = fit.rms_mm / std::sqrt(static_cast<double>(fit.inliers));

  LaserSection section;
  section.normal = r.plane.normal.normalized();
  section.d_mm = -r.plane.d / r.plane.normal.norm();
  section.rms_mm = r.rms_mm;
  section.std_angle_deg = r.std_angle_deg;
  section.std_offset_mm = r.std_offset_mm;
  section.poses_used = r.poses_used;
  section.points = r.points;
  for (const auto& ch : r.channels) section.channel += (section.channel.empty() ? "" : ",") + ch;
  section.solved_at = utcNowIso8601();
  section.provenance =
      newProvenance("plane-fit", "inlier_threshold_mm=" + formatReal(o.inlier_threshold_mm));
  recordSessionCaptures(section.provenance, o.session, r.source);
  recordInputSection(section.provenance, calib, "camera");
  RigCalibration out = calibrationToUpdate(o.out, o.calib, calib);
  out.camera = calib.camera;  // the plane belongs to the camera it was solved with
  out.laser = section;
  out.software_version.clear();
  writeCalibration(o.out, out);
  reportProgress(progress, 1.0, "done");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace stria::ops
