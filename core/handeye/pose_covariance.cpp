#include "core/handeye/pose_covariance.h"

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

}  // namespace stria::handeye
