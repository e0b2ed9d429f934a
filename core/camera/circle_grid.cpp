#include "core/camera/circle_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/camera/circle_centres.h"

namespace stria {

namespace {

// Grey level below which `fraction` of the pixels lie.
int percentile(const cv::Mat& gray, double fraction) {
  int hist[256] = {0};
  for (int y = 0; y < gray.rows; ++y) {
    const uchar* row = gray.ptr<uchar>(y);
    for (int x = 0; x < gray.cols; ++x) ++hist[row[x]];
  }
  const double target = fraction * static_cast<double>(gray.total());
  double sum = 0;
  for (int g = 0; g < 256; ++g) {
    sum += hist[g];
    if (sum >= target) return g;
  }
  return 255;
}

// Removes blobs that overlap a larger one: two grid circles never overlap, so the smaller of an
// overlapping pair is a fragment (a circle cut by a laser line) or clutter.
std::vector<cv::KeyPoint> dropOverlapping(std::vector<cv::KeyPoint> blobs) {
  std::stable_sort(blobs.begin(), blobs.end(),
                   [](const cv::KeyPoint& a, const cv::KeyPoint& b) { return a.size > b.size; });
  std::vector<cv::KeyPoint> kept;
  for (const auto& k : blobs) {
    bool overlaps = false;
    for (const auto& o : kept)
      if (cv::norm(k.pt - o.pt) < 0.5 * (k.size + o.size)) {
        overlaps = true;
        break;
      }
    if (!overlaps) kept.push_back(k);
  }
  return kept;  // largest first
}

bool gridFromPoints(const std::vector<cv::Point2f>& pts, const BoardSpec& board, bool clustering,
                    std::vector<cv::Point2f>* out) {
  if (pts.size() < static_cast<size_t>(board.pointCount())) return false;
  int flags = board.type == BoardType::AsymmetricCircles ? cv::CALIB_CB_ASYMMETRIC_GRID
                                                         : cv::CALIB_CB_SYMMETRIC_GRID;
  if (clustering) flags |= cv::CALIB_CB_CLUSTERING;
  out->clear();
  // With no blob detector, findCirclesGrid takes the candidate centres in place of an image.
  const cv::Ptr<cv::FeatureDetector> none;
  try {
    return cv::findCirclesGrid(pts, board.patternSize(), *out, flags, none) &&
           out->size() == static_cast<size_t>(board.pointCount());
  } catch (const cv::Exception&) {
    return false;
  }
}

// Refines a found grid; accepts it when most circles pass the edge fit (or always, `trusted`).
bool acceptGrid(const cv::Mat& gray, const BoardSpec& board, std::vector<cv::Point2f> grid,
                bool trusted, std::vector<cv::Point2f>* centres) {
  const CircleRefinement r = refineCircleCentres(gray, board, &grid);
  if (!trusted && (r.refined < static_cast<int>(std::ceil(0.8 * board.pointCount())) ||
                   !circleGridConsistent(board, grid)))
    return false;
  *centres = std::move(grid);
  return true;
}

bool adaptivePass(const cv::Mat& gray, const BoardSpec& board, std::vector<cv::Point2f>* centres) {
  const CircleBlobLimits lim = circleBlobLimits(board, gray.size());
  cv::SimpleBlobDetector::Params p;
  p.minArea = lim.min_area;
  p.maxArea = lim.max_area;
  p.minDistBetweenBlobs = 2;  // overlapping detections are resolved by size below
  p.filterByInertia = true;
  p.minInertiaRatio = 0.05f;  // strongly foreshortened circles are thin ellipses
  p.filterByConvexity = true;
  p.minConvexity = 0.8f;  // a laser line or a glint notches a circle
  // Thresholds spread over the image's own grey range (dim, bright or low-contrast images).
  const int lo = std::max(5, percentile(gray, 0.005) + 2);
  const int hi = std::min(250, percentile(gray, 0.995) - 2);
  if (hi - lo < 16) return false;
  p.minThreshold = static_cast<float>(lo);
  p.maxThreshold = static_cast<float>(hi);
  p.thresholdStep = static_cast<float>(std::max(4, (hi - lo) / 20));
  std::vector<cv::KeyPoint> blobs;
  cv::SimpleBlobDetector::create(p)->detect(gray, blobs);
  blobs = dropOverlapping(std::move(blobs));
  const size_t n = static_cast<size_t>(board.pointCount());
  if (blobs.size() < n) return false;
  // A grid's circles have similar sizes (within a factor 2.5 for a strongly tilted board):
  // try size windows from the largest blobs down. OpenCV's grid search grows about cubically
  // with the candidates, so each window keeps at most `cap` blobs.
  const size_t cap = std::max(3 * n, n + 150);
  float last_top = std::numeric_limits<float>::infinity();
  int windows = 0;
  for (size_t i = 0; i + n <= blobs.size() && windows < 4; ++i) {
    const float top = blobs[i].size;
    if (top > last_top / 1.5f) continue;
    std::vector<cv::Point2f> pts;
    for (size_t k = i; k < blobs.size() && pts.size() < cap; ++k)
      if (blobs[k].size >= top / 2.5f) pts.push_back(blobs[k].pt);
    if (pts.size() < n) continue;
    last_top = top;
    ++windows;
    std::vector<cv::Point2f> grid;
    for (bool clustering : {false, true})
      if (gridFromPoints(pts, board, clustering, &grid) &&
          acceptGrid(gray, board, grid, false, centres))
        return true;
  }
  return false;
}

// OpenCV's plain pipeline: its default blob detector and grid search, as cv::findCirclesGrid
// runs them on an image.
bool openCVPass(const cv::Mat& gray, const BoardSpec& board, std::vector<cv::Point2f>* centres) {
  std::vector<cv::KeyPoint> blobs;
  cv::SimpleBlobDetector::create()->detect(gray, blobs);
  std::vector<cv::Point2f> pts;
  for (const auto& k : blobs) pts.push_back(k.pt);
  std::vector<cv::Point2f> grid;
  return gridFromPoints(pts, board, false, &grid) && acceptGrid(gray, board, grid, true, centres);
}

}  // namespace

CircleBlobLimits circleBlobLimits(const BoardSpec& board, cv::Size image) {
  const auto obj = board.objectPoints();
  float x0 = std::numeric_limits<float>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  double d_min = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < obj.size(); ++a) {
    x0 = std::min(x0, obj[a].x);
    y0 = std::min(y0, obj[a].y);
    x1 = std::max(x1, obj[a].x);
    y1 = std::max(y1, obj[a].y);
    for (size_t b = a + 1; b < obj.size(); ++b)
      d_min = std::min<double>(d_min, std::hypot(obj[a].x - obj[b].x, obj[a].y - obj[b].y));
  }
  const double diag_board = std::hypot(x1 - x0, y1 - y0);
  const double px_per_unit_max = 1.25 * std::hypot(image.width, image.height) / diag_board;
  const double d_max_px = d_min * px_per_unit_max;  // widest possible circle
  CircleBlobLimits lim;
  lim.min_area = 9;  // ~3.4 px across: smaller circles carry no usable centre
  lim.max_area = static_cast<float>(M_PI / 4 * d_max_px * d_max_px);
  return lim;
}

bool circleGridConsistent(const BoardSpec& board, const std::vector<cv::Point2f>& centres) {
  const auto obj = board.objectPoints();
  const size_t n = obj.size();
  if (centres.size() != n || n < 5) return false;
  double d_min = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b)
      d_min = std::min<double>(d_min, std::hypot(obj[a].x - obj[b].x, obj[a].y - obj[b].y));
  for (size_t k = 0; k < n; ++k) {
    std::vector<cv::Point2f> src, dst;
    for (size_t m = 0; m < n; ++m) {
      const double d = std::hypot(obj[m].x - obj[k].x, obj[m].y - obj[k].y);
      if (m != k && d <= 2.01 * d_min) {
        src.emplace_back(obj[m].x, obj[m].y);
        dst.push_back(centres[m]);
      }
    }
    if (src.size() < 5) {  // a small grid: all the others
      src.clear();
      dst.clear();
      for (size_t m = 0; m < n; ++m)
        if (m != k) {
          src.emplace_back(obj[m].x, obj[m].y);
          dst.push_back(centres[m]);
        }
    }
    const cv::Mat Hm = cv::findHomography(src, dst, 0);
    if (Hm.empty()) return false;
    std::vector<cv::Point2f> in = {cv::Point2f(obj[k].x, obj[k].y)}, out;
    std::vector<cv::Point2f> step = {cv::Point2f(obj[k].x + static_cast<float>(d_min), obj[k].y)};
    cv::perspectiveTransform(in, out, Hm);
    std::vector<cv::Point2f> out_step;
    cv::perspectiveTransform(step, out_step, Hm);
    const double spacing_px = cv::norm(out_step[0] - out[0]);
    if (!(cv::norm(out[0] - centres[k]) <= 0.2 * spacing_px)) return false;
  }
  return true;
}

bool findCircleGrid(const cv::Mat& gray, const BoardSpec& board,
                    std::vector<cv::Point2f>* centres) {
  centres->clear();
  if (adaptivePass(gray, board, centres)) return true;
  return openCVPass(gray, board, centres);
}

}  // namespace stria
