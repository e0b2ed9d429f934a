#include "core/ops/accuracy.h"

#include <cmath>
#include <stdexcept>

#include "core/sim/galvo_sim.h"

namespace stria::ops {

PlaneErrors galvoPlaneErrors(const sim::Rig& rig, const GalvoModel& model,
                             const std::vector<double>& voltages) {
  PlaneErrors e;
  for (double u : voltages) {
    const sim::LaserSheet truth = sim::laserSheetAtAngle(rig, sim::mirrorAngle(rig.galvo, u));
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
