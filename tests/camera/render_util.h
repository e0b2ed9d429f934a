#pragma once
// Test-only image synthesis: flat board images warped into a camera image by a homography.
// Header-only because only tests/camera/*_test.cpp files are compiled into camera_tests.
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace stria::test {

struct RenderedBoard {
  cv::Mat image;                   // CV_8UC1
  std::vector<cv::Point2f> truth;  // true point positions in `image`, objectPoints() order
};

// Supersampling factor of the flat image, so that the warp averages over sharp edges.
inline constexpr int kFlatScale = 4;

namespace detail {

inline RenderedBoard warpFlat(const cv::Mat& flat, const std::vector<cv::Point2f>& flat_pts,
                              const cv::Matx33d& H, cv::Size size, double blur, double noise) {
  RenderedBoard r;
  // Blur (anti-aliasing plus optical blur) in the supersampled flat image, then warp.
  cv::Mat smooth, warped;
  cv::GaussianBlur(flat, smooth, cv::Size(0, 0), kFlatScale * std::max(0.5, blur));
  cv::warpPerspective(smooth, warped, cv::Mat(H), size, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                      cv::Scalar(200));
  cv::Mat n(size, CV_32F);
  cv::RNG rng(12345);
  rng.fill(n, cv::RNG::NORMAL, 0, noise);
  cv::Mat f;
  warped.convertTo(f, CV_32F);
  f += n;
  f.convertTo(r.image, CV_8U);
  cv::perspectiveTransform(flat_pts, r.truth, cv::Mat(H));
  return r;
}

}  // namespace detail

// A chessboard with `cols` x `rows` inner corners (squares `square_px` wide before the warp,
// one white square of margin), mapped by homography H (flat board pixels at scale 1 -> image).
inline RenderedBoard renderChessboard(int cols, int rows, int square_px, const cv::Matx33d& H,
                                      cv::Size size, double blur = 0.8, double noise = 2.0) {
  const int s = square_px * kFlatScale;
  cv::Mat flat((rows + 3) * s, (cols + 3) * s, CV_8U, cv::Scalar(230));
  for (int i = 0; i < rows + 1; ++i)
    for (int j = 0; j < cols + 1; ++j)
      if ((i + j) % 2 == 0) flat(cv::Rect((j + 1) * s, (i + 1) * s, s, s)).setTo(cv::Scalar(25));
  std::vector<cv::Point2f> pts;
  // Flat pixel k covers [k - 0.5, k + 0.5]: an edge at pixel index e lies at e - 0.5.
  const double k = kFlatScale;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      pts.emplace_back(static_cast<float>((j + 2) * s - 0.5),
                       static_cast<float>((i + 2) * s - 0.5));
  const cv::Matx33d down(1 / k, 0, 0.5 / k - 0.5, 0, 1 / k, 0.5 / k - 0.5, 0, 0, 1);
  return detail::warpFlat(flat, pts, H * down, size, blur, noise);
}

// Black circles of `radius_px` on white, centres spaced `spacing_px` (before the warp);
// asymmetric grids follow OpenCV ((2*j + i%2) * spacing, i * spacing).
inline RenderedBoard renderCircles(int cols, int rows, bool asymmetric, int spacing_px,
                                   int radius_px, const cv::Matx33d& H, cv::Size size,
                                   double blur = 0.8, double noise = 2.0) {
  const int s = spacing_px * kFlatScale, rad = radius_px * kFlatScale;
  const int w = ((asymmetric ? 2 * cols : cols) + 1) * s, h = (rows + 1) * s;
  cv::Mat flat(h, w, CV_8U, cv::Scalar(230));
  std::vector<cv::Point2f> pts;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const int x = (asymmetric ? (2 * j + i % 2) : j) * s + s, y = i * s + s;
      cv::circle(flat, cv::Point(x * 16, y * 16), rad * 16, cv::Scalar(25), cv::FILLED, cv::LINE_AA,
                 4);
      pts.emplace_back(static_cast<float>(x), static_cast<float>(y));
    }
  const double k = kFlatScale;
  const cv::Matx33d down(1 / k, 0, 0.5 / k - 0.5, 0, 1 / k, 0.5 / k - 0.5, 0, 0, 1);
  return detail::warpFlat(flat, pts, H * down, size, blur, noise);
}

// Homography placing a flat image of `flat` size (scale-1 pixels) centred into `size`, scaled
// by `scale`, rotated by `angle` (radians) and with a mild perspective `tilt` (1/px).
inline cv::Matx33d placement(cv::Size flat, cv::Size size, double scale, double angle,
                             double tilt) {
  const cv::Matx33d centre_flat(1, 0, -flat.width / 2.0, 0, 1, -flat.height / 2.0, 0, 0, 1);
  const double c = std::cos(angle) * scale, s = std::sin(angle) * scale;
  const cv::Matx33d rot(c, -s, 0, s, c, 0, tilt, 0.3 * tilt, 1);
  const cv::Matx33d to_image(1, 0, size.width / 2.0, 0, 1, size.height / 2.0, 0, 0, 1);
  return to_image * rot * centre_flat;
}

}  // namespace stria::test
