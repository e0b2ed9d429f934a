#include "core/handeye/pose_math.h"

#include <cmath>

namespace stria::handeye {

Eigen::Vector3d logRotation(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d expRotation(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

Pose perturbed(const Pose& P0, const Eigen::Matrix<double, 6, 1>& d) {
  Pose P = Pose::Identity();
  P.linear() = expRotation(d.head<3>()) * P0.linear();
  P.translation() = P0.translation() + d.tail<3>();
  return P;
}

Screw screwOf(const Pose& T) {
  Screw s;
  const Eigen::AngleAxisd aa(T.linear());
  s.angle = aa.angle();
  const Eigen::Vector3d t = T.translation();
  if (s.angle < 1e-12) {
    s.axis = t.norm() > 0 ? Eigen::Vector3d(t.normalized()) : Eigen::Vector3d::UnitZ();
    s.pitch = t.norm();
    return s;
  }
  s.axis = aa.axis();
  s.pitch = t.dot(s.axis);
  s.radius = (t - s.pitch * s.axis).norm() / (2 * std::sin(s.angle / 2));
  return s;
}

}  // namespace stria::handeye
