#pragma once
// Small rotation/pose helpers shared by the hand-eye solvers, checks and cost functions.
// Pose perturbations are "delta" 6-vectors d = (w, v) applied in the parent frame:
//   perturbed(P0, d) = (Exp(w) * R0, t0 + v),
// so w are small angles about the parent frame's axes (rad) and v a translation in it (mm).
// The templated versions work with ceres::Jet for autodiff.
#include <ceres/rotation.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/transform.h"

namespace stria::handeye {

// Rotation vector (axis * angle, angle in [0, pi]) of R, and its inverse.
Eigen::Vector3d logRotation(const Eigen::Matrix3d& R);
Eigen::Matrix3d expRotation(const Eigen::Vector3d& w);

// perturbed(P0, d) for a double delta (6-vector: w, v).
Pose perturbed(const Pose& P0, const Eigen::Matrix<double, 6, 1>& d);

// Screw decomposition of a rigid motion: angle in [0, pi] (rad), unit axis (any when the angle
// is ~0), pitch = translation along the axis (mm), radius = distance of the screw axis from the
// origin (mm; 0 for a pure translation).
struct Screw {
  double angle = 0;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double pitch = 0;
  double radius = 0;
};
Screw screwOf(const Pose& T);

template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

// Rotation matrix of a rotation vector (autodiff-safe at zero).
template <typename T>
Mat3<T> expRotationT(const T* w) {
  Mat3<T> R;
  ceres::AngleAxisToRotationMatrix(w, R.data());  // column-major, as Eigen's default
  return R;
}

// Rotation vector of a rotation matrix (autodiff-safe at the identity).
template <typename T>
Vec3<T> logRotationT(const Mat3<T>& R) {
  Vec3<T> w;
  ceres::RotationMatrixToAngleAxis(R.data(), w.data());
  return w;
}

// perturbed(P0, d) with d = (w, v) as 6 scalars.
template <typename T>
void perturbedT(const Pose& P0, const T* d, Mat3<T>* R, Vec3<T>* t) {
  *R = expRotationT(d) * P0.linear().cast<T>();
  *t = P0.translation().cast<T>() + Vec3<T>(d[3], d[4], d[5]);
}

}  // namespace stria::handeye
