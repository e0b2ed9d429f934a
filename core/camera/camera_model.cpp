#include "core/camera/camera_model.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stria {

void CameraModel::check() const {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("camera model: width and height must be positive (got " +
                                std::to_string(width) + "x" + std::to_string(height) + ")");
  if (!(fx > 0) || !(fy > 0))
    throw std::invalid_argument("camera model: fx and fy must be positive");
  if (!std::isfinite(cx) || !std::isfinite(cy))
    throw std::invalid_argument("camera model: cx and cy must be finite");
  for (double k : {dist.k1, dist.k2, dist.p1, dist.p2, dist.k3})
    if (!std::isfinite(k)) throw std::invalid_argument("camera model: distortion must be finite");
}

cv::Mat CameraModel::cameraMatrix() const {
  return (cv::Mat_<double>(3, 3) << fx, 0, cx, 0, fy, cy, 0, 0, 1);
}

cv::Mat CameraModel::distCoeffs() const {
  return (cv::Mat_<double>(5, 1) << dist.k1, dist.k2, dist.p1, dist.p2, dist.k3);
}

CameraModel CameraModel::fromOpenCV(const cv::Mat& K, const cv::Mat& d, cv::Size size) {
  if (K.rows != 3 || K.cols != 3) throw std::invalid_argument("camera matrix must be 3x3");
  cv::Mat K64, d64;
  K.convertTo(K64, CV_64F);
  CameraModel m;
  m.width = size.width;
  m.height = size.height;
  m.fx = K64.at<double>(0, 0);
  m.fy = K64.at<double>(1, 1);
  m.cx = K64.at<double>(0, 2);
  m.cy = K64.at<double>(1, 2);
  if (!d.empty()) {
    d.reshape(1, static_cast<int>(d.total())).convertTo(d64, CV_64F);
    const int n = static_cast<int>(d64.total());
    if (n < 4)
      throw std::invalid_argument("distortion must have at least 4 coefficients (k1 k2 p1 p2)");
    auto at = [&](int i) { return i < n ? d64.at<double>(i) : 0.0; };
    m.dist = {at(0), at(1), at(2), at(3), at(4)};
    for (int i = 5; i < n; ++i)
      if (at(i) != 0.0)
        throw std::invalid_argument("distortion coefficient " + std::to_string(i) +
                                    " is not zero: only k1 k2 p1 p2 k3 are supported");
  }
  return m;
}

Eigen::Vector2d CameraModel::distortNormalized(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (dist.k1 + r2 * (dist.k2 + r2 * dist.k3));
  return {x * radial + 2 * dist.p1 * x * y + dist.p2 * (r2 + 2 * x * x),
          y * radial + dist.p1 * (r2 + 2 * y * y) + 2 * dist.p2 * x * y};
}

Eigen::Vector2d CameraModel::undistortToNormalized(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d target((uv.x() - cx) / fx, (uv.y() - cy) / fy);
  Eigen::Vector2d xy = target;
  // Newton on f(xy) = distort(xy) - target; the Jacobian is computed analytically.
  for (int it = 0; it < 50; ++it) {
    const double x = xy.x(), y = xy.y();
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (dist.k1 + r2 * (dist.k2 + r2 * dist.k3));
    const double dradial = dist.k1 + r2 * (2 * dist.k2 + 3 * r2 * dist.k3);  // d radial / d r2
    const Eigen::Vector2d f = distortNormalized(xy) - target;
    Eigen::Matrix2d J;
    J(0, 0) = radial + 2 * x * x * dradial + 2 * dist.p1 * y + 6 * dist.p2 * x;
    J(0, 1) = 2 * x * y * dradial + 2 * dist.p1 * x + 2 * dist.p2 * y;
    J(1, 0) = 2 * x * y * dradial + 2 * dist.p1 * x + 2 * dist.p2 * y;
    J(1, 1) = radial + 2 * y * y * dradial + 6 * dist.p1 * y + 2 * dist.p2 * x;
    const Eigen::Vector2d step = J.partialPivLu().solve(f);
    xy -= step;
    if (step.squaredNorm() < 1e-30) break;
  }
  return xy;
}

Eigen::Vector2d CameraModel::undistortPixel(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d xy = undistortToNormalized(uv);
  return {fx * xy.x() + cx, fy * xy.y() + cy};
}

Eigen::Vector2d CameraModel::project(const Eigen::Vector3d& p) const {
  const Eigen::Vector2d d = distortNormalized({p.x() / p.z(), p.y() / p.z()});
  return {fx * d.x() + cx, fy * d.y() + cy};
}

Eigen::Vector3d CameraModel::ray(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d xy = undistortToNormalized(uv);
  return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

}  // namespace stria
