#include "core/ops/accuracy.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/sim/galvo_sim.h"

namespace stria::ops {

PlaneErrors galvoPlaneErrors(const sim::Rig& rig, const GalvoModel& model,
                             const std::vector<double>& voltages, const Eigen::Matrix3d& R_frame) {
  PlaneErrors e;
  for (double u : voltages) {
    sim::LaserSheet truth = sim::laserSheetAtAngle(rig, sim::mirrorAngle(rig.galvo, u));
    truth.normal = R_frame * truth.normal;  // a rotation about the camera centre keeps d
    const Plane est = model.planeAt(u);
    const double c = std::min(1.0, std::abs(truth.normal.dot(est.normal)));
    Eigen::Vector3d p(0, 0, 900);
    p -= truth.normal * (truth.normal.dot(p) + truth.d);
    e.worst_angle_deg = std::max(e.worst_angle_deg, std::acos(c) * 180 / M_PI);
    e.worst_offset_mm = std::max(e.worst_offset_mm, std::abs(est.signedDistance(p)));
  }
  return e;
}

SurfaceErrors planeScanErrors(const OrganizedCloud& cloud, const Plane& truth, double band_mm) {
  SurfaceErrors e;
  double sum_plane = 0, sum_point = 0;
  std::vector<Eigen::Vector3d> pts;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.valid(i)) continue;
    const Eigen::Vector3d p = cloud.xyz[i].cast<double>();
    const double d = truth.signedDistance(p);
    if (std::abs(d) > band_mm) continue;
    sum_plane += d * d;
    const Eigen::Vector3d ray = p.normalized();
    sum_point += (p - ray * (-truth.d / truth.normal.dot(ray))).squaredNorm();
    pts.push_back(p);
  }
  e.points = pts.size();
  if (pts.size() < 3) return e;
  e.rms_to_plane_mm = std::sqrt(sum_plane / pts.size());
  e.point_rms_mm = std::sqrt(sum_point / pts.size());
  e.flatness_mm = fitPlane(pts).rms;
  return e;
}

SurfaceErrors tableScanErrors(const OrganizedCloud& cloud, const sim::Rig& rig, double band_mm,
                              double margin_mm) {
  OrganizedCloud table = cloud;
  for (const auto& o : rig.objects) {
    if (o.type != sim::ObjectType::Prism) continue;
    const Pose T_obj_cam = o.T_base_object.inverse() * rig.camera.T_base_cam;
    for (size_t i = 0; i < table.size(); ++i) {
      if (!table.valid(i)) continue;
      const Eigen::Vector3d p = T_obj_cam * table.xyz[i].cast<double>();
      if (std::abs(p.x()) <= 0.5 * o.width_mm + margin_mm &&
          std::abs(p.y()) <= 0.5 * o.length_mm + margin_mm)
        table.xyz[i].setConstant(std::numeric_limits<float>::quiet_NaN());
    }
  }
  return planeScanErrors(table, tablePlaneInCamera(rig), band_mm);
}

Eigen::Matrix3d calibratedCameraFrame(const CameraModel& truth, const CameraModel& calibrated) {
  // The calibrated model reads pixel u as the ray x = (u - cx') / fx', i.e. the true ray shifted
  // by -(cx' - cx) / fx: a turn about y by -that (and about x by the cy shift), to first order.
  const double about_y = -(calibrated.cx - truth.cx) / truth.fx;
  const double about_x = (calibrated.cy - truth.cy) / truth.fy;
  return (Eigen::AngleAxisd(about_x, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(about_y, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Plane tablePlaneInCamera(const sim::Rig& rig) {
  for (const auto& o : rig.objects)
    if (o.type == sim::ObjectType::Plane) {
      const Pose T = rig.camera.T_base_cam.inverse() * o.T_base_object;
      const Eigen::Vector3d n = T.linear().col(2);
      return {n, -n.dot(T.translation())};
    }
  throw std::invalid_argument("rig '" + rig.name + "' has no plane object");
}

}  // namespace stria::ops
