#include "core/handeye/pose_covariance.h"

#include "core/handeye/pose_math.h"

#include <ceres/covariance.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace stria::handeye {

Eigen::Matrix<double, 12, 12> poseCovariance(ceres::Problem& problem, const double* x,
                                             const double* y, const std::string& what) {
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  options.null_space_rank = 0;
  ceres::Covariance covariance(options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{x, x}, {x, y}, {y, y}};
  if (!covariance.Compute(blocks, &problem))
    throw std::runtime_error(what +
                             ": the covariance of X and Y cannot be computed (the Jacobian is "
                             "rank-deficient: the motion does not determine X and Y)");
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> xx, xy, yy;
  covariance.GetCovarianceBlock(x, x, xx.data());
  covariance.GetCovarianceBlock(x, y, xy.data());
  covariance.GetCovarianceBlock(y, y, yy.data());
  Eigen::Matrix<double, 12, 12> C;
  C.topLeftCorner<6, 6>() = xx;
  C.topRightCorner<6, 6>() = xy;
  C.bottomLeftCorner<6, 6>() = xy.transpose();
  C.bottomRightCorner<6, 6>() = yy;
  if (!C.allFinite()) throw std::runtime_error(what + ": the covariance is not finite");
  return C;
}

PoseStd poseStd(const Eigen::Matrix<double, 6, 6>& cov) {
  PoseStd s;
  for (int k = 0; k < 3; ++k) {
    s.rot_deg[k] = std::sqrt(std::max(0.0, cov(k, k))) * 180 / M_PI;
    s.trans_mm[k] = std::sqrt(std::max(0.0, cov(3 + k, 3 + k)));
  }
  return s;
}

Eigen::Matrix<double, 6, 6> composedCovariance(const Pose& P, const Pose& M,
                                               const Eigen::Matrix<double, 6, 6>& cov_P) {
  const Eigen::Vector3d a = P.linear() * M.translation();
  Eigen::Matrix3d ax;
  ax << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Identity();
  J.bottomLeftCorner<3, 3>() = -ax;
  return J * cov_P * J.transpose();
}

Eigen::Matrix<double, 6, 6> drawingCovariance(const Pose& P, const Pose& M, double rot_sigma_rad,
                                              double trans_sigma_mm) {
  const Pose base = P * M.inverse();
  auto delta = [&](const Eigen::Matrix<double, 6, 1>& e) {
    Pose E = Pose::Identity();
    E.linear() = expRotation(e.head<3>());
    E.translation() = e.tail<3>();
    const Pose f = P * (M * E).inverse();
    Eigen::Matrix<double, 6, 1> d;
    d.head<3>() = logRotation(f.linear() * base.linear().transpose());
    d.tail<3>() = f.translation() - base.translation();
    return d;
  };
  Eigen::Matrix<double, 6, 6> J;
  for (int k = 0; k < 6; ++k) {
    const double h = k < 3 ? 1e-6 : 1e-4;
    Eigen::Matrix<double, 6, 1> e = Eigen::Matrix<double, 6, 1>::Zero();
    e(k) = h;
    J.col(k) = (delta(e) - delta(-e)) / (2 * h);
  }
  Eigen::Matrix<double, 6, 1> var;
  var << Eigen::Vector3d::Constant(rot_sigma_rad * rot_sigma_rad),
      Eigen::Vector3d::Constant(trans_sigma_mm * trans_sigma_mm);
  return J * var.asDiagonal() * J.transpose();
}

}  // namespace stria::handeye
