// Circle grids on real-like photos: found wherever OpenCV's plain pipeline finds them, and with
// centres at least as accurate (perspective-corrected, robust to a laser line).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <vector>

#include "core/camera/circle_centres.h"
#include "core/camera/circle_grid.h"
#include "core/camera/detect.h"
#include "tests/camera/real_like_render.h"

namespace stria {
namespace {

using test::RealLikeView;

// RMS distance of each found point to its nearest true centre (the detectors may number the
// grid from different ends; the circles are far apart, so the nearest one is the right one).
double rmsToTruth(const std::vector<cv::Point2f>& found, const std::vector<cv::Point2f>& truth) {
  double sum = 0;
  for (const auto& p : found) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : truth) best = std::min(best, static_cast<double>(cv::norm(p - t)));
    sum += best * best;
  }
  return std::sqrt(sum / static_cast<double>(found.size()));
}

struct Comparison {
  int opencv_found = 0, stria_found = 0;
  double opencv_sum2 = 0, stria_sum2 = 0;  // over the views OpenCV finds
};

// Renders the views and compares Stria with cv::findCirclesGrid (default blob detector).
Comparison compare(const BoardSpec& board, double radius_mm,
                   const std::vector<RealLikeView>& views) {
  const cv::Size size(1920, 1080);
  const int flags = board.type == BoardType::AsymmetricCircles ? cv::CALIB_CB_ASYMMETRIC_GRID
                                                               : cv::CALIB_CB_SYMMETRIC_GRID;
  Comparison c;
  for (size_t k = 0; k < views.size(); ++k) {
    const test::RealLikeImage r =
        test::renderRealLike(board, radius_mm, size, 1500, views[k], 7 + k);
    std::vector<cv::Point2f> cv_pts;
    const bool cv_found = cv::findCirclesGrid(r.image, board.patternSize(), cv_pts, flags);
    const Detection d = detectBoard(r.image, board);
    const double cv_rms = cv_found ? rmsToTruth(cv_pts, r.truth) : -1;
    const double st_rms = d.found ? rmsToTruth(d.points, r.truth) : -1;
    std::printf("%s view %zu: opencv %s rms %.4f px, stria %s rms %.4f px\n",
                board.toString().c_str(), k, cv_found ? "found" : "missed", cv_rms,
                d.found ? "found" : "missed", st_rms);
    c.stria_found += d.found;
    if (d.found) {
      EXPECT_LT(st_rms, 0.15) << "view " << k;
    }
    if (!cv_found) continue;
    ++c.opencv_found;
    EXPECT_TRUE(d.found) << "view " << k << ": OpenCV finds the grid, Stria does not";
    if (!d.found) continue;
    EXPECT_LE(st_rms, cv_rms) << "view " << k;
    c.opencv_sum2 += cv_rms * cv_rms;
    c.stria_sum2 += st_rms * st_rms;
  }
  return c;
}

// Large circles (up to ~100 px across), tilts up to 50 degrees, a red laser line across the
// board, vignetting, blur, a bright cluttered background.
std::vector<RealLikeView> views() {
  std::vector<RealLikeView> v;
  const struct {
    double tx, ty, roll, dist, sx, sy, laser, offset, blur;
  } spec[] = {
      {0.05, -0.05, 0.0, 620, 0, 0, 0.3, 0, 1.2},    {0.6, 0.0, 0.2, 600, -80, 0, 0.1, 40, 1.5},
      {0.0, 0.7, -0.3, 620, 60, 30, 1.2, -30, 1.8},  {-0.5, 0.5, 0.6, 560, 0, -20, 0.5, 10, 1.4},
      {0.4, -0.6, -0.8, 650, -30, 20, -0.4, 0, 2.0}, {0.2, 0.3, 1.4, 470, 0, 0, 0.9, 60, 1.6},
      {-0.3, -0.2, 0.1, 440, 40, 10, 0.0, -50, 1.3}, {0.8, 0.1, 0.4, 700, 100, -40, 1.5, 0, 1.5},
      {-0.2, 0.85, 0.0, 680, -60, 50, 0.2, 20, 1.7}, {0.1, 0.1, 2.6, 520, 20, 10, -0.8, -20, 1.2},
  };
  for (const auto& s : spec) {
    RealLikeView r;
    r.tilt_x = s.tx;
    r.tilt_y = s.ty;
    r.roll = s.roll;
    r.distance_mm = s.dist;
    r.shift_x_mm = s.sx;
    r.shift_y_mm = s.sy;
    r.laser_angle = s.laser;
    r.laser_offset_px = s.offset;
    r.blur_px = s.blur;
    v.push_back(r);
  }
  return v;
}

TEST(CircleGridRealLike, SymmetricGridFoundWhereverOpenCVFindsItAndMoreAccurately) {
  const BoardSpec board = BoardSpec::parse("circles:7x7:37.5");
  const Comparison c = compare(board, 13.0, views());
  std::printf("symmetric: opencv %d views rms %.4f px, stria %d views rms %.4f px\n",
              c.opencv_found, std::sqrt(c.opencv_sum2 / std::max(1, c.opencv_found)), c.stria_found,
              std::sqrt(c.stria_sum2 / std::max(1, c.opencv_found)));
  EXPECT_GE(c.opencv_found, 4);  // the comparison covers enough views to mean something
  EXPECT_GE(c.stria_found, c.opencv_found);
  EXPECT_LT(c.stria_sum2, 0.5 * c.opencv_sum2);
}

TEST(CircleGridRealLike, AsymmetricGridFoundWhereverOpenCVFindsItAndMoreAccurately) {
  const BoardSpec board = BoardSpec::parse("acircles:4x11:20");
  const Comparison c = compare(board, 9.0, views());
  std::printf("asymmetric: opencv %d views rms %.4f px, stria %d views rms %.4f px\n",
              c.opencv_found, std::sqrt(c.opencv_sum2 / std::max(1, c.opencv_found)), c.stria_found,
              std::sqrt(c.stria_sum2 / std::max(1, c.opencv_found)));
  EXPECT_GE(c.opencv_found, 4);
  EXPECT_GE(c.stria_found, c.opencv_found);
  EXPECT_LT(c.stria_sum2, 0.5 * c.opencv_sum2);
}

// The refinement alone: centres started 1.5 px off on a strongly tilted view return to the
// images of the true centres, which differ from the ellipse centres (perspective bias).
TEST(CircleCentres, PerspectiveBiasIsCorrected) {
  const BoardSpec board = BoardSpec::parse("circles:7x7:37.5");
  RealLikeView v;
  v.tilt_x = 0.8;
  v.tilt_y = 0.3;
  v.distance_mm = 450;
  v.laser_offset_px = 2000;  // no laser in this view
  v.blur_px = 1.0;
  const test::RealLikeImage r = test::renderRealLike(board, 15.0, cv::Size(1920, 1080), 1500, v, 3);
  cv::Mat gray;
  cv::cvtColor(r.image, gray, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> pts = r.truth;
  cv::RNG rng(5);
  for (auto& p : pts) p += cv::Point2f(rng.uniform(-1.5f, 1.5f), rng.uniform(-1.5f, 1.5f));
  const CircleRefinement ref = refineCircleCentres(gray, board, &pts);
  EXPECT_EQ(ref.refined, 49);
  EXPECT_GT(ref.iterations, 1);
  double worst = 0;
  for (size_t k = 0; k < pts.size(); ++k)
    worst = std::max(worst, static_cast<double>(cv::norm(pts[k] - r.truth[k])));
  EXPECT_LT(worst, 0.1);
  // Unrefinable input is left alone: wrong point count.
  std::vector<cv::Point2f> few(10, cv::Point2f(5, 5));
  EXPECT_EQ(refineCircleCentres(gray, board, &few).refined, 0);
  EXPECT_EQ(few[0], cv::Point2f(5, 5));
}

TEST(CircleGrid, ConsistencyCatchesMisnumberedGridsNotDistortion) {
  const BoardSpec board = BoardSpec::parse("circles:7x7:37.5");
  RealLikeView v;
  v.tilt_x = 0.5;
  v.roll = 0.3;
  const test::RealLikeImage r = test::renderRealLike(board, 13.0, cv::Size(1920, 1080), 1500, v, 3);
  EXPECT_TRUE(circleGridConsistent(board, r.truth));
  // Strong barrel distortion about the image centre (~9 px at the grid's corners) is fine.
  std::vector<cv::Point2f> barrel = r.truth;
  for (auto& p : barrel) {
    const cv::Point2f c(959.5f, 539.5f), d = p - c;
    p = c + d * static_cast<float>(1 - 0.15 * d.dot(d) / (960.0 * 960.0));
  }
  EXPECT_TRUE(circleGridConsistent(board, barrel));
  // Two circles swapped, or one replaced by a blob half a spacing away: not a grid.
  std::vector<cv::Point2f> swapped = r.truth;
  std::swap(swapped[10], swapped[11]);
  EXPECT_FALSE(circleGridConsistent(board, swapped));
  std::vector<cv::Point2f> moved = r.truth;
  moved[24] += 0.5f * (r.truth[25] - r.truth[24]);
  EXPECT_FALSE(circleGridConsistent(board, moved));
  EXPECT_FALSE(circleGridConsistent(board, std::vector<cv::Point2f>(3)));
}

TEST(CircleGrid, BlobLimitsFollowTheGridAndTheImage) {
  const cv::Size hd(1920, 1080);
  const CircleBlobLimits big = circleBlobLimits(BoardSpec::parse("circles:4x3:100"), hd);
  const CircleBlobLimits fine = circleBlobLimits(BoardSpec::parse("circles:7x7:37.5"), hd);
  const CircleBlobLimits many = circleBlobLimits(BoardSpec::parse("circles:20x15:10"), hd);
  // A 4x3 grid may fill the image with ~0.5 Mpx circles; a 20x15 one cannot.
  EXPECT_GT(big.max_area, 150000);
  EXPECT_LT(fine.max_area, 0.25 * 1920 * 1080);
  EXPECT_GT(fine.max_area, 20000);
  EXPECT_LT(many.max_area, 0.2 * fine.max_area);
  EXPECT_GT(many.min_area, 0);
  // Twice the image, twice the circle diameter.
  const CircleBlobLimits fine2 =
      circleBlobLimits(BoardSpec::parse("circles:7x7:37.5"), cv::Size(3840, 2160));
  EXPECT_NEAR(fine2.max_area / fine.max_area, 4.0, 1e-3);
}

}  // namespace
}  // namespace stria
