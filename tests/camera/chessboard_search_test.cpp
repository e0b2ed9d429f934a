// Large chessboards: the default detector picks the classic search first (on a reduced image
// where the squares allow) and refines at full resolution, so a 28x17 board at 1928x1208 costs
// milliseconds, not the seconds of the sector-based detector.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>

#include "core/camera/chessboard_search.h"
#include "core/camera/detect.h"
#include "tests/camera/render_util.h"

namespace stria {
namespace {

TEST(ChessboardSearch, PlanFollowsTheBoardAndTheImage) {
  const ChessboardSearchPlan big =
      planChessboardSearch(BoardSpec::parse("chessboard:28x17:20"), cv::Size(1928, 1208));
  EXPECT_TRUE(big.classic_first);
  EXPECT_EQ(big.scale, 1);  // 66 px squares at most: 13 px at half size for a 40 % board
  const ChessboardSearchPlan medium =
      planChessboardSearch(BoardSpec::parse("chessboard:17x11:30"), cv::Size(1928, 1208));
  EXPECT_TRUE(medium.classic_first);
  EXPECT_EQ(medium.scale, 2);  // 100 px squares at most: 20 px at half size
  const ChessboardSearchPlan small =
      planChessboardSearch(BoardSpec::parse("chessboard:9x6:25"), cv::Size(800, 600));
  EXPECT_FALSE(small.classic_first);
  const ChessboardSearchPlan huge =
      planChessboardSearch(BoardSpec::parse("chessboard:9x6:25"), cv::Size(4000, 3000));
  EXPECT_TRUE(huge.classic_first);
  EXPECT_EQ(huge.scale, 4);
  const ChessboardSearchPlan dense_small_image =
      planChessboardSearch(BoardSpec::parse("chessboard:28x17:20"), cv::Size(640, 480));
  EXPECT_TRUE(dense_small_image.classic_first);
  EXPECT_EQ(dense_small_image.scale, 1);  // 22 px squares at most: no room to reduce
}

TEST(ChessboardSearch, LargeBoardFoundOnTheFirstTryWithFullResolutionAccuracy) {
  const BoardSpec board = BoardSpec::parse("chessboard:28x17:20");
  const cv::Size image(1928, 1208);
  const int square = 24;
  const cv::Matx33d H = test::placement(cv::Size(31 * square, 20 * square), image, 2.3, 0.12, 1e-4);
  const test::RenderedBoard r = test::renderChessboard(28, 17, square, H, image, 0.9, 2.0);
  const auto t0 = std::chrono::steady_clock::now();
  const Detection d = detectBoard(r.image, board);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(d.found);
  EXPECT_EQ(d.method, "classic");
  // The sector-based detector alone takes 2-3 s on such an image: a fraction of that shows it
  // did not run first.
  EXPECT_LT(s, 0.5);
  double worst = 0, sum = 0;
  for (size_t k = 0; k < r.truth.size(); ++k) {
    const double e = std::min(cv::norm(d.points[k] - r.truth[k]),
                              cv::norm(d.points[k] - r.truth[r.truth.size() - 1 - k]));
    worst = std::max(worst, e);
    sum += e * e;
  }
  EXPECT_LT(worst, 0.15);
  EXPECT_LT(std::sqrt(sum / static_cast<double>(r.truth.size())), 0.06);
  // The corners of the classic search refined to 1e-4 px steps, up to the 0.1 px stopping step
  // of the large-board path (detect.cpp: ~0.012 px measured).
  const Detection c = detectBoard(r.image, board, ChessboardDetector::Classic);
  ASSERT_TRUE(c.found);
  double diff = 0;
  for (size_t k = 0; k < c.points.size(); ++k)
    diff = std::max(diff, static_cast<double>(cv::norm(c.points[k] - d.points[k])));
  std::printf(
      "28x17 at 1928x1208: %.1f ms, worst corner error %.4f px, %.4f px from the "
      "full-resolution classic search\n",
      1000 * s, worst, diff);
  EXPECT_LT(diff, 0.03);
}

TEST(ChessboardSearch, ReducedSearchMapsCornersToFullResolution) {
  const BoardSpec board = BoardSpec::parse("chessboard:28x17:20");
  const cv::Size image(1928, 1208);
  const int square = 24;
  const cv::Matx33d H = test::placement(cv::Size(31 * square, 20 * square), image, 2.3, -0.2, 0);
  const test::RenderedBoard r = test::renderChessboard(28, 17, square, H, image, 0.9, 2.0);
  std::vector<cv::Point2f> pts;
  ASSERT_TRUE(findChessboardReduced(r.image, board, 2, &pts));
  ASSERT_EQ(pts.size(), r.truth.size());
  // Corners from the half-size image: within about a full-size pixel, no offset.
  double mean_u = 0, mean_v = 0;
  for (size_t k = 0; k < pts.size(); ++k) {
    const cv::Point2f e0 = pts[k] - r.truth[k], e1 = pts[k] - r.truth[pts.size() - 1 - k];
    const cv::Point2f e = cv::norm(e0) < cv::norm(e1) ? e0 : e1;
    EXPECT_LT(cv::norm(e), 1.0) << k;
    mean_u += e.x;
    mean_v += e.y;
  }
  EXPECT_LT(std::abs(mean_u / pts.size()), 0.1);
  EXPECT_LT(std::abs(mean_v / pts.size()), 0.1);
  // An image without the board: not found.
  cv::Mat blank(image, CV_8U, cv::Scalar(128));
  EXPECT_FALSE(findChessboardReduced(blank, board, 2, &pts));
}

}  // namespace
}  // namespace stria
