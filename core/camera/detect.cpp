#include "core/camera/detect.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/camera/charuco.h"
#include "core/camera/chessboard_search.h"
#include "core/camera/circle_grid.h"

namespace stria {

namespace {

// Smallest distance between neighbouring points of the grid (pixels).
double minNeighbourSpacing(const std::vector<cv::Point2f>& pts, int cols, int rows) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const cv::Point2f& p = pts[static_cast<size_t>(i * cols + j)];
      if (j + 1 < cols)
        best = std::min(best, cv::norm(pts[static_cast<size_t>(i * cols + j + 1)] - p));
      if (i + 1 < rows)
        best = std::min(best, cv::norm(pts[static_cast<size_t>((i + 1) * cols + j)] - p));
    }
  return best;
}

// Reverses every row when the grid is mirrored in the image (see detect.h).
void makeRightHanded(std::vector<cv::Point2f>* pts, int cols, int rows) {
  if (cols < 2 || rows < 2) return;
  const cv::Point2f& p0 = (*pts)[0];
  const cv::Point2f ex = (*pts)[static_cast<size_t>(cols - 1)] - p0;
  const cv::Point2f ey = (*pts)[static_cast<size_t>((rows - 1) * cols)] - p0;
  if (ex.x * ey.y - ex.y * ey.x >= 0) return;  // u x v orientation already
  for (int i = 0; i < rows; ++i)
    std::reverse(pts->begin() + i * cols, pts->begin() + (i + 1) * cols);
}

// Mean grey value of the chessboard square whose corners are points (i, j), (i, j+1), (i+1, j),
// (i+1, j+1), sampled in a small window at its centre.
double squareBrightness(const cv::Mat& gray, const std::vector<cv::Point2f>& pts, int cols, int i,
                        int j) {
  const auto at = [&](int r, int c) { return pts[static_cast<size_t>(r * cols + c)]; };
  const cv::Point2f centre = (at(i, j) + at(i, j + 1) + at(i + 1, j) + at(i + 1, j + 1)) * 0.25f;
  cv::Mat patch;
  cv::getRectSubPix(gray, cv::Size(3, 3), centre, patch, CV_32F);
  return cv::mean(patch)[0];
}

// When cols + rows is odd a half turn changes the colour pattern, so the colours fix which end is
// point 0: the square between points 0, 1, cols and cols + 1 is dark (detect.h). Votes over all
// squares, so a reflection or a shadow on a few squares cannot flip it. Returns true when the
// orientation is fixed this way.
bool makeOriginSquareDark(const cv::Mat& gray, std::vector<cv::Point2f>* pts, int cols, int rows) {
  if (cols < 2 || rows < 2 || (cols + rows) % 2 == 0) return false;
  double score = 0;  // > 0: the current order has dark squares where the convention wants them
  for (int i = 0; i + 1 < rows; ++i)
    for (int j = 0; j + 1 < cols; ++j) {
      const double b = squareBrightness(gray, *pts, cols, i, j);
      score += ((i + j) % 2 == 0) ? -b : b;
    }
  if (score < 0) std::reverse(pts->begin(), pts->end());  // a half turn in the board plane
  return true;
}

bool detectSB(const cv::Mat& gray, const BoardSpec& board, std::vector<cv::Point2f>* pts) {
  return cv::findChessboardCornersSB(
      gray, board.patternSize(), *pts,
      cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY);
}

// Gradient-based sub-pixel refinement. Its window comes from the corner spacing: large enough
// to average over the corner, small enough never to reach the neighbouring corner. Run to a
// tight tolerance (`tolerance_px`, the last step) so that SB and classic starting points
// converge to the same corner. The large-board path starts from the classic detector's own
// corners and stops at 0.1 px steps, like OpenCV's calibration sample: on rendered 28x17 boards
// its corners end within ~0.012 px of the 1e-4 ones, equally far from the truth (0.038 px RMS),
// in a third of the time (tests/camera/chessboard_search_test.cpp, stria bench detect).
void refineCorners(const cv::Mat& gray, const BoardSpec& board, std::vector<cv::Point2f>* pts,
                   double tolerance_px = 1e-4) {
  const double spacing = minNeighbourSpacing(*pts, board.cols, board.rows);
  const int half = std::max(2, std::min(11, static_cast<int>(spacing / 3)));
  cv::cornerSubPix(
      gray, *pts, cv::Size(half, half), cv::Size(-1, -1),
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, tolerance_px));
}

bool detectClassic(const cv::Mat& gray, const BoardSpec& board, std::vector<cv::Point2f>* pts) {
  // FAST_CHECK: without a board in view the full search takes minutes on a 1.3 Mpx image
  // (measured ~260 s); the quick corner test ends it in milliseconds.
  if (!cv::findChessboardCorners(
          gray, board.patternSize(), *pts,
          cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK))
    return false;
  refineCorners(gray, board, pts);
  return true;
}

}  // namespace

cv::Mat toGray8(const cv::Mat& image) {
  if (image.empty()) throw std::invalid_argument("detectBoard: image is empty");
  const int ch = image.channels();
  if (ch != 1 && ch != 3 && ch != 4)
    throw std::invalid_argument("detectBoard: image has " + std::to_string(ch) +
                                " channels (expected 1, 3 or 4)");
  cv::Mat gray;
  if (ch == 1)
    gray = image;
  else
    cv::cvtColor(image, gray, ch == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  if (gray.depth() == CV_8U) return gray;
  if (gray.depth() != CV_16U)
    throw std::invalid_argument("detectBoard: image depth must be 8-bit or 16-bit unsigned");
  double max_value = 0;
  cv::minMaxLoc(gray, nullptr, &max_value);
  cv::Mat out;
  gray.convertTo(out, CV_8U, max_value > 0 ? 255.0 / max_value : 1.0);
  return out;
}

Detection detectBoard(const cv::Mat& image, const BoardSpec& board, ChessboardDetector detector) {
  board.check();
  const cv::Mat gray = toGray8(image);
  if (board.type == BoardType::Charuco) return detectCharuco(gray, board);  // any part of it
  Detection d;
  std::vector<cv::Point2f> pts;
  if (board.type == BoardType::Chessboard) {
    const ChessboardSearchPlan plan = planChessboardSearch(board, gray.size());
    if (detector == ChessboardDetector::Auto && plan.classic_first) {
      // Dense board or huge image (chessboard_search.h): the classic search (on a reduced image
      // where the squares allow) refined at full resolution, then the classic search with
      // OpenCV's own quick test, and only then SB.
      if (findChessboardReduced(gray, board, plan.scale, &pts)) {
        refineCorners(gray, board, &pts, 0.1);
        d.method = "classic";
      } else {
        pts.clear();
        if (detectClassic(gray, board, &pts)) {
          d.method = "classic";
        } else {
          pts.clear();
          if (detectSB(gray, board, &pts)) {
            refineCorners(gray, board, &pts);
            d.method = "sb+subpix";
          }
        }
      }
    } else if (detector != ChessboardDetector::Classic && detectSB(gray, board, &pts)) {
      d.method = "sb";
      // SB finds boards the classic detector misses, but its own corner estimate is biased by
      // up to ~0.3 px on large or tilted squares (measured on the virtual rig and on
      // opencv-left); the same refinement as the classic path removes that.
      if (detector == ChessboardDetector::Auto) {
        refineCorners(gray, board, &pts);
        d.method = "sb+subpix";
      }
    } else if (detector != ChessboardDetector::SectorBased) {
      pts.clear();
      if (detectClassic(gray, board, &pts)) d.method = "classic";
    }
  } else if (findCircleGrid(gray, board, &pts)) {
    d.method = "circles";
  }
  if (d.method.empty() || pts.size() != static_cast<size_t>(board.pointCount())) {
    d.method.clear();
    return d;
  }
  if (board.type != BoardType::AsymmetricCircles) makeRightHanded(&pts, board.cols, board.rows);
  if (board.type == BoardType::Chessboard)
    d.orientation_unique = makeOriginSquareDark(gray, &pts, board.cols, board.rows);
  else
    d.orientation_unique = board.type == BoardType::AsymmetricCircles;
  d.found = true;
  d.points = std::move(pts);
  return d;
}

std::vector<cv::Point3f> detectedObjectPoints(const BoardSpec& board, const Detection& detection) {
  const std::vector<cv::Point3f> all = board.objectPoints();
  if (detection.ids.empty()) {
    if (detection.points.size() != all.size())
      throw std::invalid_argument("detection: " + std::to_string(detection.points.size()) +
                                  " points for board " + board.toString() + " of " +
                                  std::to_string(all.size()) + " and no ids");
    return all;
  }
  if (detection.ids.size() != detection.points.size())
    throw std::invalid_argument("detection: " + std::to_string(detection.points.size()) +
                                " points but " + std::to_string(detection.ids.size()) + " ids");
  std::vector<cv::Point3f> out;
  out.reserve(detection.ids.size());
  for (int id : detection.ids) {
    if (id < 0 || id >= static_cast<int>(all.size()))
      throw std::invalid_argument("detection: point id " + std::to_string(id) + " outside board " +
                                  board.toString());
    out.push_back(all[id]);
  }
  return out;
}

}  // namespace stria
