#pragma once
// Pinhole camera with Brown-Conrady distortion (k1 k2 p1 p2 k3), the model OpenCV calibrates.
// Pixel convention: (u, v) with the origin at the centre of the top-left pixel.
#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace stria {

struct Distortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  bool operator==(const Distortion& o) const {
    return k1 == o.k1 && k2 == o.k2 && p1 == o.p1 && p2 == o.p2 && k3 == o.k3;
  }
};

struct CameraModel {
  int width = 0;                          // pixels
  int height = 0;                         // pixels
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
  Distortion dist;

  // Throws std::invalid_argument naming the offending field when the model is unusable.
  void check() const;

  cv::Mat cameraMatrix() const;  // 3x3 CV_64F
  cv::Mat distCoeffs() const;    // 5x1 CV_64F: k1 k2 p1 p2 k3
  // From OpenCV matrices; `dist` may have 4, 5 or more entries (entries past k3 must be zero).
  static CameraModel fromOpenCV(const cv::Mat& K, const cv::Mat& dist, cv::Size size);

  // Normalized undistorted (x, y) -> normalized distorted coordinates.
  Eigen::Vector2d distortNormalized(const Eigen::Vector2d& xy) const;
  // Distorted pixel -> normalized undistorted coordinates (Newton iteration to ~1e-15).
  Eigen::Vector2d undistortToNormalized(const Eigen::Vector2d& uv) const;
  // Distorted pixel -> undistorted pixel (same K, no distortion).
  Eigen::Vector2d undistortPixel(const Eigen::Vector2d& uv) const;
  // A point in the camera frame (mm, z > 0) -> distorted pixel.
  Eigen::Vector2d project(const Eigen::Vector3d& p_cam) const;
  // Distorted pixel -> unit ray direction in the camera frame.
  Eigen::Vector3d ray(const Eigen::Vector2d& uv) const;
};

}  // namespace stria
