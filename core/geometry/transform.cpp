#include "core/geometry/transform.h"

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>

namespace stria {

std::array<double, 16> toRowMajor(const Pose& T) {
  std::array<double, 16> m{};
  const Eigen::Matrix4d M = T.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r * 4 + c] = M(r, c);
  return m;
}

Pose fromRowMajor(const std::array<double, 16>& m) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = m[r * 4 + c];
  for (double v : m)
    if (!std::isfinite(v)) throw std::invalid_argument("4x4 transform has a non-finite entry");
  if (std::abs(M(3, 0)) > 1e-9 || std::abs(M(3, 1)) > 1e-9 || std::abs(M(3, 2)) > 1e-9 ||
      std::abs(M(3, 3) - 1) > 1e-9)
    throw std::invalid_argument("4x4 transform: last row must be 0 0 0 1");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
    throw std::invalid_argument("4x4 transform: rotation block is not a proper rotation");
  Pose T = Pose::Identity();
  // A rotation stored at full precision reads back exactly as it was (so a section's content
  // hash survives a write and a read, core/io/provenance.h); anything less exact is projected.
  const bool exact = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12;
  T.linear() = exact ? R : orthonormalize(R);
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

double rotationDistance(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

double translationDistance(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}

Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

}  // namespace stria
