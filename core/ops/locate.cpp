#include "core/ops/locate.h"

#include <chrono>
#include <stdexcept>

#include "core/io/calibration_file.h"
#include "core/io/target_file.h"
#include "core/scan/cloud_io.h"

namespace stria::ops {
namespace fs = std::filesystem;

const char* locateTargetName(LocateTargetKind kind) {
  return kind == LocateTargetKind::Prism ? "prism" : "point";
}

LocateTargetKind parseLocateTarget(const std::string& name) {
  if (name == "prism") return LocateTargetKind::Prism;
  if (name == "point") return LocateTargetKind::Point;
  throw std::invalid_argument("locate: --target must be prism or point (got '" + name + "')");
}

void LocateParams::check() const {
  if (target == LocateTargetKind::Point && !point)
    throw std::invalid_argument(
        "locate: --target point needs --point x,y,z (in the cloud's frame)");
  if (!(radius_mm > 0)) throw std::invalid_argument("locate: --radius must be > 0");
  prism.check();
}

void LocateOptions::check() const {
  if (cloud.empty()) throw std::invalid_argument("locate: --cloud is required");
  if (!fs::exists(cloud))
    throw std::invalid_argument("locate: cloud '" + cloud.string() + "' does not exist");
  if (!calib.empty() && !fs::exists(calib))
    throw std::invalid_argument("locate: --calib '" + calib.string() + "' does not exist");
  LocateParams params;
  params.target = parseLocateTarget(target);
  params.point = point;
  params.radius_mm = radius_mm;
  params.prism = prism;
  params.check();
}

LocateResult locateInCloud(const OrganizedCloud& cloud, const std::optional<Pose>& T_base_cam,
                           const LocateParams& params, const Progress& progress) {
  params.check();
  const auto start = std::chrono::steady_clock::now();
  LocateResult r;
  r.target = locateTargetName(params.target);
  r.cloud_frame = cloud.frame;
  if (cloud.frame != "cam" && cloud.frame != "base")
    throw std::runtime_error("locate: the cloud is in frame '" + cloud.frame +
                             "'; expected cam or base");
  if (cloud.frame == "base" && !T_base_cam)
    throw std::runtime_error(
        "locate: the cloud is in the base frame; a hand-eye (eye-to-hand) calibration is needed "
        "to relate it to the camera");
  // The cloud's frame in cam.
  const Pose T_cam_cloud = cloud.frame == "cam" ? Pose::Identity() : T_base_cam->inverse();
  const std::vector<Eigen::Vector3d> points = cloud.validPoints();
  Pose T_cloud_target = Pose::Identity();
  if (params.target == LocateTargetKind::Prism) {
    r.prism = locatePrism(points, params.prism, scaledProgress(progress, 0.1, 0.95));
    T_cloud_target = r.prism->T_frame_target;
    r.warnings = r.prism->warnings;
  } else {
    // The camera centre in the cloud's frame: the normal is turned towards the side it saw.
    const Eigen::Vector3d camera_centre = T_cam_cloud.inverse().translation();
    r.picked = pickedPointTarget(points, *params.point, camera_centre, params.radius_mm);
    T_cloud_target = r.picked->T_frame_target;
  }
  r.T_cam_target = T_cam_cloud * T_cloud_target;
  if (T_base_cam)
    r.T_base_target = *T_base_cam * r.T_cam_target;
  else
    r.warnings.push_back("no hand-eye calibration: the target is known in the camera frame only");
  reportProgress(progress, 1.0, "done");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

LocateResult locateTarget(const LocateOptions& o, const Progress& progress) {
  o.check();
  const auto start = std::chrono::steady_clock::now();
  std::optional<Pose> T_base_cam;
  std::optional<RigCalibration> calib;
  if (!o.calib.empty()) {
    calib = readCalibration(o.calib);
    if (calib->handeye && calib->handeye->eyeToHand()) T_base_cam = calib->handeye->X;
  }
  reportProgress(progress, 0.0, "reading " + o.cloud.filename().string());
  const OrganizedCloud cloud = readCloud(o.cloud);
  // The file's name in the messages a wrong frame gives.
  if (cloud.frame != "cam" && cloud.frame != "base")
    throw std::runtime_error("locate: '" + o.cloud.string() + "' is in frame '" + cloud.frame +
                             "'; expected cam or base");
  if (cloud.frame == "base" && !T_base_cam)
    throw std::runtime_error("locate: '" + o.cloud.string() +
                             "' is in the base frame; give --calib with a hand-eye (eye-to-hand) "
                             "calibration to relate it to the camera");
  LocateParams params;
  params.target = parseLocateTarget(o.target);
  params.prism = o.prism;
  params.point = o.point;
  params.radius_mm = o.radius_mm;
  LocateResult r = locateInCloud(cloud, T_base_cam, params, scaledProgress(progress, 0.1, 1.0));
  if (calib)
    r.predicted_error = predictTargetError(*calib, r.T_cam_target.translation());
  else
    r.predicted_error.reason = "no calibration file given (--calib)";
  if (!o.out.empty()) writeTarget(o.out, {o.target, r.T_cam_target, r.T_base_target});
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace stria::ops
