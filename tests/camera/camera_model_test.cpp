// CameraModel against OpenCV: projection and undistortion over the full image.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <vector>

#include "core/camera/camera_model.h"

namespace stria {
namespace {

CameraModel stronglyDistorted() {
  CameraModel m;
  m.width = 1280;
  m.height = 1024;
  m.fx = 1050;
  m.fy = 1040;
  m.cx = 645.3;
  m.cy = 508.7;
  m.dist = {-0.32, 0.12, 0.0012, -0.0009, -0.02};
  return m;
}

CameraModel opencvLeft() {
  // left_intrinsics.yml of the opencv-left sample data.
  CameraModel m;
  m.width = 640;
  m.height = 480;
  m.fx = m.fy = 5.3591573396163199e+02;
  m.cx = 3.4228315473308373e+02;
  m.cy = 2.3557082909788173e+02;
  m.dist = {-2.6637260909660682e-01, -3.8588898922304653e-02, 1.7831947042852964e-03,
            -2.8122100441115472e-04, 2.3839153080878486e-01};
  return m;
}

// Every `step` pixels over the whole image, including the last row and column.
std::vector<cv::Point2d> pixelGrid(const CameraModel& m, int step) {
  std::vector<cv::Point2d> pts;
  for (int v = 0;; v += step) {
    v = std::min(v, m.height - 1);
    for (int u = 0;; u += step) {
      u = std::min(u, m.width - 1);
      pts.emplace_back(u, v);
      if (u == m.width - 1) break;
    }
    if (v == m.height - 1) break;
  }
  return pts;
}

class CameraModelVsOpenCV : public ::testing::TestWithParam<int> {
 protected:
  CameraModel model() const { return GetParam() == 0 ? stronglyDistorted() : opencvLeft(); }
};

TEST_P(CameraModelVsOpenCV, UndistortAgreesWithUndistortPoints) {
  const CameraModel m = model();
  const std::vector<cv::Point2d> px = pixelGrid(m, 16);
  std::vector<cv::Point2d> normalized, pixels;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-15);
  cv::undistortPoints(px, normalized, m.cameraMatrix(), m.distCoeffs(), cv::noArray(),
                      cv::noArray(), criteria);
  cv::undistortPoints(px, pixels, m.cameraMatrix(), m.distCoeffs(), cv::noArray(), m.cameraMatrix(),
                      criteria);
  double worst_norm_px = 0, worst_pixel = 0;
  for (size_t i = 0; i < px.size(); ++i) {
    const Eigen::Vector2d xy = m.undistortToNormalized({px[i].x, px[i].y});
    const Eigen::Vector2d uv = m.undistortPixel({px[i].x, px[i].y});
    // Normalized difference expressed in pixels.
    worst_norm_px = std::max(worst_norm_px, std::hypot((xy.x() - normalized[i].x) * m.fx,
                                                       (xy.y() - normalized[i].y) * m.fy));
    worst_pixel = std::max(worst_pixel, std::hypot(uv.x() - pixels[i].x, uv.y() - pixels[i].y));
  }
  EXPECT_LT(worst_norm_px, 1e-6);
  EXPECT_LT(worst_pixel, 1e-6);
}

TEST_P(CameraModelVsOpenCV, ProjectAgreesWithProjectPoints) {
  const CameraModel m = model();
  const std::vector<cv::Point2d> px = pixelGrid(m, 16);
  std::vector<cv::Point3d> points;
  for (size_t i = 0; i < px.size(); ++i) {
    const Eigen::Vector3d r = m.ray({px[i].x, px[i].y});
    const double depth = 300.0 + 7.0 * static_cast<double>(i % 100);  // mm
    points.emplace_back(r.x() * depth, r.y() * depth, r.z() * depth);
  }
  std::vector<cv::Point2d> projected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), m.cameraMatrix(),
                    m.distCoeffs(), projected);
  double worst_cv = 0, worst_roundtrip = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d uv = m.project({points[i].x, points[i].y, points[i].z});
    worst_cv = std::max(worst_cv, std::hypot(uv.x() - projected[i].x, uv.y() - projected[i].y));
    worst_roundtrip = std::max(worst_roundtrip, std::hypot(uv.x() - px[i].x, uv.y() - px[i].y));
  }
  EXPECT_LT(worst_cv, 1e-6);
  EXPECT_LT(worst_roundtrip, 1e-6);  // project(ray(uv)) == uv
}

INSTANTIATE_TEST_SUITE_P(Cameras, CameraModelVsOpenCV, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return info.param == 0 ? std::string("Distorted1280x1024")
                                                  : std::string("OpenCVLeft");
                         });

}  // namespace
}  // namespace stria
