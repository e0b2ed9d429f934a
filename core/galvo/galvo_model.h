#pragma once
// The galvo laser-plane model (paper 3.1, Eq. 1-4) and triangulation with it.
//
// Galvo frame w (pose T_cam_galvo): x_w = the mirror rotation axis, oriented so that phi grows
// with the voltage; y_w = the normal of the model plane at the reference voltage u0; z_w = x_w x
// y_w, which is the outgoing beam direction at u0 (it points from the axis to the scene). The
// origin lies on the axis; calibrateGalvo() puts it where the axis crosses the camera's oyz plane
// (x_c = 0, as the paper) unless the axis is within 15 deg of parallel to that plane, and then at
// the point of the axis nearest the camera centre. Sliding the origin along the axis changes
// nothing below.
//
// Plane at voltage U, in the galvo frame:  cos(phi) y + sin(phi) z = rho(U),
//   phi(U) = c0 + c1 (U - u0) [+ c2 (U - u0)^2]   (calibration fixes c0 = 0: y_w is the u0 normal)
//   Paper:  rho = 0 (every plane contains the axis).
//   Mirror: rho = 2 e cos(beta - phi/2). This is the exact reflection of a fixed fan plane that
//     contains the axis by a mirror whose surface lies e mm from the axis along its normal; the
//     mirror normal is at angle beta + phi/2 from y_w toward z_w (the mirror turns half as fast as
//     the beam). beta = 45 deg means 45 deg incidence with the laser arriving from the +y_w side.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/fit.h"
#include "core/geometry/named_table.h"
#include "core/geometry/transform.h"

namespace stria {

enum class GalvoModelType { Paper, Mirror };
// The table of galvo models (core/geometry/named_table.h); names and parsers come from it.
const std::vector<NamedValue<GalvoModelType>>& galvoModelTypes();
const char* toString(GalvoModelType type);  // "paper", "mirror"
// Accepts "paper" and "mirror"; throws std::invalid_argument otherwise.
GalvoModelType galvoModelTypeFromString(const std::string& name);

struct GalvoModel {
  GalvoModelType type = GalvoModelType::Paper;
  Pose T_cam_galvo = Pose::Identity();
  double u0 = 0;                         // reference voltage, V
  std::vector<double> phi_coeffs{0, 0};  // rad, rad/V [, rad/V^2]: 2 or 3 entries
  // Mirror model only (ignored by Paper):
  double mirror_offset_mm = 0;               // e: mirror surface to rotation axis
  double mirror_angle_rad = 0.785398163397;  // beta: mirror normal at u0 (from y_w toward z_w)

  double phi(double voltage) const;          // rad
  double planeOffset(double voltage) const;  // rho, mm (0 for Paper)
  Plane planeInGalvo(double voltage) const;  // galvo frame
  Plane planeAt(double voltage) const;       // camera frame
  // Throws std::invalid_argument naming the parameter when the model is unusable (non-finite
  // values, wrong coefficient count, rotation not orthonormal).
  void check() const;
};

// Eq. 4: the camera ray from the camera centre along `ray_dir_cam` (any length > 0) intersected
// with planeAt(voltage). nullopt when the ray is parallel to the plane or the plane is behind the
// camera. Throws std::invalid_argument for a zero or non-finite direction or voltage.
std::optional<Eigen::Vector3d> triangulate(const GalvoModel& model,
                                           const Eigen::Vector3d& ray_dir_cam, double voltage);
// The same for a distorted pixel (u, v) of `camera` (ray = camera.ray(uv)).
std::optional<Eigen::Vector3d> triangulate(const GalvoModel& model, const CameraModel& camera,
                                           const Eigen::Vector2d& uv, double voltage);

}  // namespace stria
