#include "core/camera/detect.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "tests/camera/render_util.h"

namespace stria {
namespace {

using test::placement;
using test::renderChessboard;
using test::renderCircles;

// Worst point error, allowing for the board's 180-degree symmetry (reversed order).
double worstError(const std::vector<cv::Point2f>& found, const std::vector<cv::Point2f>& truth,
                  bool* reversed = nullptr) {
  double direct = 0, flipped = 0;
  const size_t n = truth.size();
  for (size_t k = 0; k < n; ++k) {
    direct = std::max(direct, static_cast<double>(cv::norm(found[k] - truth[k])));
    flipped = std::max(flipped, static_cast<double>(cv::norm(found[k] - truth[n - 1 - k])));
  }
  if (reversed) *reversed = flipped < direct;
  return std::min(direct, flipped);
}

double rmsError(const std::vector<cv::Point2f>& found, const std::vector<cv::Point2f>& truth) {
  bool reversed = false;
  worstError(found, truth, &reversed);
  double sum = 0;
  const size_t n = truth.size();
  for (size_t k = 0; k < n; ++k) {
    const cv::Point2f e = found[k] - truth[reversed ? n - 1 - k : k];
    sum += e.dot(e);
  }
  return std::sqrt(sum / static_cast<double>(n));
}

const cv::Size kImage(800, 600);

test::RenderedBoard tiltedChessboard() {
  const int cols = 9, rows = 6, square = 40;
  const cv::Matx33d H =
      placement(cv::Size((cols + 3) * square, (rows + 3) * square), kImage, 1.1, 0.3, 2e-4);
  return renderChessboard(cols, rows, square, H, kImage);
}

TEST(DetectBoard, ChessboardSubPixelWithEveryDetector) {
  const BoardSpec board = BoardSpec::parse("chessboard:9x6:25");
  const test::RenderedBoard r = tiltedChessboard();
  for (auto det :
       {ChessboardDetector::Auto, ChessboardDetector::SectorBased, ChessboardDetector::Classic}) {
    const Detection d = detectBoard(r.image, board, det);
    ASSERT_TRUE(d.found) << static_cast<int>(det);
    const char* expected = det == ChessboardDetector::Classic       ? "classic"
                           : det == ChessboardDetector::SectorBased ? "sb"
                                                                    : "sb+subpix";
    EXPECT_EQ(d.method, expected);
    ASSERT_EQ(d.points.size(), 54u);
    // cornerSubPix (classic and auto) is near-exact on this clean synthetic edge model; raw
    // SB corners scatter by ~0.1 px here, so its bound is looser.
    const bool refined = d.method != "sb";
    EXPECT_LT(worstError(d.points, r.truth), refined ? 0.1 : 0.3) << d.method;
    EXPECT_LT(rmsError(d.points, r.truth), refined ? 0.05 : 0.15) << d.method;
  }
}

TEST(DetectBoard, MirroredOrderIsMadeRightHanded) {
  // Mirror the image: OpenCV would return a left-handed order, detectBoard must not.
  const BoardSpec board = BoardSpec::parse("chessboard:9x6:25");
  const test::RenderedBoard r = tiltedChessboard();
  cv::Mat mirrored;
  cv::flip(r.image, mirrored, 1);
  for (auto det : {ChessboardDetector::SectorBased, ChessboardDetector::Classic}) {
    const Detection d = detectBoard(mirrored, board, det);
    ASSERT_TRUE(d.found);
    const cv::Point2f ex = d.points[8] - d.points[0], ey = d.points[45] - d.points[0];
    EXPECT_GT(ex.x * ey.y - ex.y * ey.x, 0) << d.method;
  }
  // Same for the original image, and the order equals the truth up to 180 degrees.
  const Detection d = detectBoard(r.image, board);
  const cv::Point2f ex = d.points[8] - d.points[0], ey = d.points[45] - d.points[0];
  EXPECT_GT(ex.x * ey.y - ex.y * ey.x, 0);
}

// A 9x6 board (cols + rows odd): the colours fix point 0 whatever the board's rotation in the
// image, including half turns, so the order matches the truth without the symmetry allowance.
TEST(DetectBoard, OddChessboardOriginIsTheDarkSquareAtAnyRotation) {
  const BoardSpec board = BoardSpec::parse("chessboard:9x6:25");
  const int cols = 9, rows = 6, square = 40;
  for (double angle : {0.3, 0.3 + M_PI, 1.9, 1.9 + M_PI, -1.2}) {
    const cv::Matx33d H =
        placement(cv::Size((cols + 3) * square, (rows + 3) * square), kImage, 1.0, angle, 1e-4);
    const test::RenderedBoard r = renderChessboard(cols, rows, square, H, kImage);
    for (auto det : {ChessboardDetector::Auto, ChessboardDetector::Classic}) {
      const Detection d = detectBoard(r.image, board, det);
      ASSERT_TRUE(d.found) << angle;
      EXPECT_TRUE(d.orientation_unique);
      double direct = 0;
      for (size_t k = 0; k < r.truth.size(); ++k)
        direct = std::max(direct, static_cast<double>(cv::norm(d.points[k] - r.truth[k])));
      EXPECT_LT(direct, 0.3) << "angle " << angle << ": point 0 is not at the dark origin square";
    }
  }
}

// With cols + rows even a half turn looks the same, so the detector cannot tell.
TEST(DetectBoard, EvenChessboardOrientationIsNotUnique) {
  const BoardSpec board = BoardSpec::parse("chessboard:8x6:25");
  const int cols = 8, rows = 6, square = 40;
  const cv::Matx33d H =
      placement(cv::Size((cols + 3) * square, (rows + 3) * square), kImage, 1.0, 0.4, 1e-4);
  const Detection d = detectBoard(renderChessboard(cols, rows, square, H, kImage).image, board);
  ASSERT_TRUE(d.found);
  EXPECT_FALSE(d.orientation_unique);
}

TEST(DetectBoard, SixteenBitAndColourImages) {
  const BoardSpec board = BoardSpec::parse("chessboard:9x6:25");
  const test::RenderedBoard r = tiltedChessboard();
  // 12-bit data in a 16-bit container (max well below 65535): scaled by its max.
  cv::Mat img16;
  r.image.convertTo(img16, CV_16U, 4095.0 / 255.0);
  const Detection d16 = detectBoard(img16, board);
  ASSERT_TRUE(d16.found);
  EXPECT_LT(worstError(d16.points, r.truth), 0.3);
  const Detection c16 = detectBoard(img16, board, ChessboardDetector::Classic);
  ASSERT_TRUE(c16.found);
  EXPECT_LT(worstError(c16.points, r.truth), 0.1);

  cv::Mat bgr16;
  cv::cvtColor(img16, bgr16, cv::COLOR_GRAY2BGR);
  EXPECT_TRUE(detectBoard(bgr16, board, ChessboardDetector::Classic).found);
  cv::Mat bgr;
  cv::cvtColor(r.image, bgr, cv::COLOR_GRAY2BGR);
  EXPECT_TRUE(detectBoard(bgr, board).found);

  const cv::Mat gray8 = toGray8(img16);
  EXPECT_EQ(gray8.type(), CV_8UC1);
  double mx = 0;
  cv::minMaxLoc(gray8, nullptr, &mx);
  EXPECT_EQ(mx, 255);
}

TEST(DetectBoard, NoBoardIsNotFoundAndDoesNotCrash) {
  // Small images: the classic detector takes seconds to give up on a 640x480 noise image.
  cv::Mat noise(240, 320, CV_8U);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat shapes(240, 320, CV_8U, cv::Scalar(128));
  cv::rectangle(shapes, cv::Rect(50, 50, 40, 30), cv::Scalar(0), cv::FILLED);
  cv::circle(shapes, cv::Point(200, 150), 25, cv::Scalar(255), cv::FILLED);
  for (int k = 0; k < 20; ++k)
    cv::circle(shapes, cv::Point(20 + 14 * k, 200), 4, cv::Scalar(0), cv::FILLED);
  const cv::Mat black = cv::Mat::zeros(240, 320, CV_16U);  // all-zero 16-bit: max 0
  for (const cv::Mat* img : std::vector<const cv::Mat*>{&noise, &shapes, &black})
    for (const char* spec : {"chessboard:9x6:25", "circles:7x7:30", "acircles:4x11:20"})
      for (auto det : {ChessboardDetector::Auto, ChessboardDetector::Classic}) {
        const Detection d = detectBoard(*img, BoardSpec::parse(spec), det);
        EXPECT_FALSE(d.found) << spec;
        EXPECT_TRUE(d.points.empty());
        EXPECT_TRUE(d.method.empty());
      }
  // A board bigger than the one in the image is not found either.
  EXPECT_FALSE(detectBoard(tiltedChessboard().image, BoardSpec::parse("chessboard:10x7:25")).found);
}

TEST(DetectBoard, UnusableImagesThrow) {
  const BoardSpec board = BoardSpec::parse("chessboard:9x6:25");
  EXPECT_THROW(detectBoard(cv::Mat(), board), std::invalid_argument);
  EXPECT_THROW(detectBoard(cv::Mat(10, 10, CV_32F, cv::Scalar(0)), board), std::invalid_argument);
  EXPECT_THROW(detectBoard(cv::Mat(10, 10, CV_8UC2, cv::Scalar(0)), board), std::invalid_argument);
}

TEST(DetectBoard, SymmetricCircleGrid) {
  const BoardSpec board = BoardSpec::parse("circles:7x6:30");
  const int spacing = 60;
  const cv::Matx33d H = placement(cv::Size(8 * spacing, 7 * spacing), kImage, 1.0, -0.2, 1e-4);
  const test::RenderedBoard r = renderCircles(7, 6, false, spacing, 18, H, kImage);
  const Detection d = detectBoard(r.image, board);
  ASSERT_TRUE(d.found);
  EXPECT_EQ(d.method, "circles");
  EXPECT_LT(worstError(d.points, r.truth), 0.3);
}

TEST(DetectBoard, LargeCircles) {
  // Circles of ~20000 px^2 each, far above SimpleBlobDetector's default maxArea (5000).
  const BoardSpec board = BoardSpec::parse("circles:4x3:100");
  const int spacing = 240;
  const cv::Size image(1280, 1024);
  const cv::Matx33d H = placement(cv::Size(5 * spacing, 4 * spacing), image, 0.95, 0.1, 0);
  const test::RenderedBoard r = renderCircles(4, 3, false, spacing, 80, H, image);
  const Detection d = detectBoard(r.image, board);
  ASSERT_TRUE(d.found);
  EXPECT_LT(worstError(d.points, r.truth), 0.5);
}

TEST(DetectBoard, AsymmetricCircleGridKeepsOpenCVLayout) {
  const BoardSpec board = BoardSpec::parse("acircles:4x11:20");
  const int spacing = 36;
  const cv::Matx33d H = placement(cv::Size(9 * spacing, 12 * spacing), kImage, 1.0, 0.15, 1e-4);
  const test::RenderedBoard r = renderCircles(4, 11, true, spacing, 11, H, kImage);
  const Detection d = detectBoard(r.image, board);
  ASSERT_TRUE(d.found);
  ASSERT_EQ(d.points.size(), 44u);
  // The asymmetric layout fixes the order up to what the pattern allows; check the geometry
  // agrees with objectPoints() by a homography fit.
  std::vector<cv::Point2f> obj2;
  for (const auto& p : board.objectPoints()) obj2.emplace_back(p.x, p.y);
  const cv::Mat Hf = cv::findHomography(obj2, d.points);
  ASSERT_FALSE(Hf.empty());
  std::vector<cv::Point2f> mapped;
  cv::perspectiveTransform(obj2, mapped, Hf);
  double worst = 0;
  for (size_t k = 0; k < mapped.size(); ++k)
    worst = std::max(worst, static_cast<double>(cv::norm(mapped[k] - d.points[k])));
  EXPECT_LT(worst, 0.3);
  EXPECT_LT(worstError(d.points, r.truth), 0.3);
}

}  // namespace
}  // namespace stria
