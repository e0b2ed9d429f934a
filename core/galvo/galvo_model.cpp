#include "core/galvo/galvo_model.h"

#include <cmath>
#include <stdexcept>

#include "core/galvo/laser_plane.h"

namespace stria {

const std::vector<NamedValue<GalvoModelType>>& galvoModelTypes() {
  static const std::vector<NamedValue<GalvoModelType>> table = {
      {GalvoModelType::Paper, "paper"},
      {GalvoModelType::Mirror, "mirror"},
  };
  return table;
}

const char* toString(GalvoModelType type) { return tableName(galvoModelTypes(), type); }

GalvoModelType galvoModelTypeFromString(const std::string& name) {
  for (const auto& e : galvoModelTypes())
    if (name == e.name) return e.value;
  throw std::invalid_argument("unknown galvo model \"" + name + "\" (expected " +
                              tableNames(galvoModelTypes(), ", ", " or ") + ")");
}

double GalvoModel::phi(double voltage) const {
  const double du = voltage - u0;
  double p = 0, x = 1;
  for (double c : phi_coeffs) {
    p += c * x;
    x *= du;
  }
  return p;
}

double GalvoModel::planeOffset(double voltage) const {
  if (type != GalvoModelType::Mirror) return 0;
  return 2 * mirror_offset_mm * std::cos(mirror_angle_rad - 0.5 * phi(voltage));
}

Plane GalvoModel::planeInGalvo(double voltage) const {
  const double p = phi(voltage);
  Plane plane;
  plane.normal = Eigen::Vector3d(0, std::cos(p), std::sin(p));
  plane.d = -planeOffset(voltage);
  return plane;
}

Plane GalvoModel::planeAt(double voltage) const {
  const Plane g = planeInGalvo(voltage);
  Plane c;
  c.normal = T_cam_galvo.linear() * g.normal;
  c.d = g.d - c.normal.dot(T_cam_galvo.translation());
  return c;
}

void GalvoModel::check() const {
  if (phi_coeffs.size() != 2 && phi_coeffs.size() != 3)
    throw std::invalid_argument(
        "GalvoModel: phi_coeffs must have 2 (linear) or 3 (quadratic) "
        "entries, got " +
        std::to_string(phi_coeffs.size()));
  for (size_t i = 0; i < phi_coeffs.size(); ++i)
    if (!std::isfinite(phi_coeffs[i]))
      throw std::invalid_argument("GalvoModel: phi_coeffs[" + std::to_string(i) +
                                  "] is not finite");
  if (!std::isfinite(u0)) throw std::invalid_argument("GalvoModel: u0 is not finite");
  if (!T_cam_galvo.matrix().allFinite())
    throw std::invalid_argument("GalvoModel: T_cam_galvo is not finite");
  const Eigen::Matrix3d R = T_cam_galvo.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
    throw std::invalid_argument("GalvoModel: T_cam_galvo rotation is not a proper rotation");
  if (type == GalvoModelType::Mirror &&
      (!std::isfinite(mirror_offset_mm) || !std::isfinite(mirror_angle_rad)))
    throw std::invalid_argument("GalvoModel: mirror_offset_mm / mirror_angle_rad not finite");
}

std::optional<Eigen::Vector3d> triangulate(const GalvoModel& model,
                                           const Eigen::Vector3d& ray_dir_cam, double voltage) {
  if (!std::isfinite(voltage)) throw std::invalid_argument("triangulate: voltage is not finite");
  if (!ray_dir_cam.allFinite() || !(ray_dir_cam.norm() > 0))
    throw std::invalid_argument("triangulate (" + voltageLabel(voltage) +
                                "): the ray direction must be finite and non-zero");
  return intersectRayPlane(Eigen::Vector3d::Zero(), ray_dir_cam, model.planeAt(voltage));
}

std::optional<Eigen::Vector3d> triangulate(const GalvoModel& model, const CameraModel& camera,
                                           const Eigen::Vector2d& uv, double voltage) {
  return triangulate(model, camera.ray(uv), voltage);
}

}  // namespace stria
