#pragma once
// Test-only colour renders of circle grids that look like real calibration photos: a board
// seen in true perspective by a pinhole camera, large circles, optical blur, vignetting, a
// bright cluttered background, a red laser line across the board, tinted light and sensor
// noise. Header-only like render_util.h.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/camera/board.h"

namespace stria::test {

struct RealLikeView {
  double tilt_x = 0, tilt_y = 0, roll = 0;  // board rotation (radians)
  double distance_mm = 600;                 // camera to board centre
  double shift_x_mm = 0, shift_y_mm = 0;    // board centre off the optical axis
  double laser_angle = 0.3;                 // laser line direction in the image (radians)
  double laser_offset_px = 0;               // laser line offset from the image centre
  double blur_px = 1.5;                     // optical blur (1 sigma)
};

struct RealLikeImage {
  cv::Mat image;                   // CV_8UC3, BGR
  std::vector<cv::Point2f> truth;  // images of the circle centres, objectPoints() order
};

// Board `spec` (circles or acircles) with circle radius `radius_mm`, camera focal length `f_px`
// with the principal point at the image centre.
inline RealLikeImage renderRealLike(const BoardSpec& spec, double radius_mm, cv::Size size,
                                    double f_px, const RealLikeView& v, uint64_t seed) {
  // Flat board image, `ppm` pixels per mm, one spacing plus a margin around the circles.
  const auto obj = spec.objectPoints();
  float x1 = 0, y1 = 0;
  for (const auto& p : obj) {
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const double margin = spec.spacing_mm * 1.2, ppm = 3.0;
  const int fw = static_cast<int>((x1 + 2 * margin) * ppm),
            fh = static_cast<int>((y1 + 2 * margin) * ppm);
  cv::Mat flat(fh, fw, CV_32F, cv::Scalar(1.0));
  for (const auto& p : obj)
    cv::circle(flat,
               cv::Point(cvRound((p.x + margin) * ppm * 16), cvRound((p.y + margin) * ppm * 16)),
               cvRound(radius_mm * ppm * 16), cv::Scalar(0.07), cv::FILLED, cv::LINE_AA, 4);
  cv::GaussianBlur(flat, flat, cv::Size(0, 0), 0.6 * ppm / 2);  // anti-aliasing before the warp

  // Homography flat pixel -> image: K [r1 r2 t] * (flat pixel -> board mm centred on the grid).
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(v.roll, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(v.tilt_y, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(v.tilt_x, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d t(v.shift_x_mm, v.shift_y_mm, v.distance_mm);
  Eigen::Matrix3d K;
  K << f_px, 0, (size.width - 1) / 2.0, 0, f_px, (size.height - 1) / 2.0, 0, 0, 1;
  Eigen::Matrix3d Rt;
  Rt.col(0) = R.col(0);
  Rt.col(1) = R.col(1);
  Rt.col(2) = t;
  Eigen::Matrix3d flat_to_mm;  // flat pixel (centre at integer k) -> board mm about the grid centre
  flat_to_mm << 1 / ppm, 0, -margin - x1 / 2, 0, 1 / ppm, -margin - y1 / 2, 0, 0, 1;
  const Eigen::Matrix3d H_mm = K * Rt;  // centred board mm -> image
  const Eigen::Matrix3d H = H_mm * flat_to_mm;
  cv::Matx33d Hcv;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Hcv(r, c) = H(r, c);
  cv::Mat board, mask;
  cv::warpPerspective(flat, board, cv::Mat(Hcv), size, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                      cv::Scalar(-1));
  cv::threshold(board, mask, -0.5, 1.0, cv::THRESH_BINARY);  // 1 on the board

  // Bright background with clutter: a gradient, dark bars and dots of several sizes.
  cv::Mat bg(size, CV_32F);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      bg.at<float>(y, x) = static_cast<float>(0.8 + 0.15 * x / size.width - 0.05 * y / size.height);
  cv::RNG rng(seed);
  for (int k = 0; k < 12; ++k) {
    const cv::Point c(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const int r = rng.uniform(4, 60);
    cv::circle(bg, c, r, cv::Scalar(rng.uniform(0.05, 0.4)), cv::FILLED, cv::LINE_AA);
  }
  cv::rectangle(bg, cv::Rect(0, size.height - 90, size.width / 3, 40), cv::Scalar(0.1), cv::FILLED);
  cv::Mat grey = board.mul(mask) + bg.mul(1.0 - mask);

  // Tinted light on each channel, the laser (mostly red, saturating), vignetting.
  std::vector<cv::Mat> ch(3);
  const double tint[3] = {0.86, 0.93, 1.0};  // B G R
  const double laser[3] = {0.12, 0.25, 1.6};
  const double ca = std::cos(v.laser_angle), sa = std::sin(v.laser_angle);
  const double cx = size.width / 2.0, cy = size.height / 2.0;
  const double corner2 = cx * cx + cy * cy;
  cv::Mat line(size, CV_32F), vignette(size, CV_32F);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      const double d = -(x - cx) * sa + (y - cy) * ca - v.laser_offset_px;
      line.at<float>(y, x) = static_cast<float>(std::exp(-d * d / (2 * 4.0 * 4.0)));
      const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / corner2;
      vignette.at<float>(y, x) = static_cast<float>(1.0 - 0.4 * r2);
    }
  for (int c = 0; c < 3; ++c) {
    ch[static_cast<size_t>(c)] = (grey * tint[c] + line.mul(grey) * laser[c]).mul(vignette);
    cv::GaussianBlur(ch[static_cast<size_t>(c)], ch[static_cast<size_t>(c)], cv::Size(0, 0),
                     v.blur_px);
    cv::Mat noise(size, CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0, 2.0);
    ch[static_cast<size_t>(c)] = ch[static_cast<size_t>(c)] * 235.0 + 6.0 + noise;
  }
  cv::Mat bgr;
  cv::merge(ch, bgr);
  RealLikeImage out;
  bgr.convertTo(out.image, CV_8UC3);  // saturates

  for (const auto& p : obj) {
    const Eigen::Vector3d q = H_mm * Eigen::Vector3d(p.x - x1 / 2, p.y - y1 / 2, 1);
    out.truth.emplace_back(static_cast<float>(q.x() / q.z()), static_cast<float>(q.y() / q.z()));
  }
  return out;
}

}  // namespace stria::test
