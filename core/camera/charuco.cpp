#include "core/camera/charuco.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace stria {

namespace {

cv::Ptr<cv::aruco::Dictionary> dictionaryOf(const BoardSpec& board) {
  if (board.type != BoardType::Charuco)
    throw std::invalid_argument("board " + board.toString() + " is not a ChArUco board");
  board.check();
  return cv::aruco::getPredefinedDictionary(findCharucoDictionary(board.dictionary)->opencv_id);
}

// True when the points' board positions span a plane (not all on one line).
bool spansPlane(const std::vector<cv::Point3f>& all, const std::vector<int>& ids, double square) {
  double mx = 0, my = 0;
  for (int id : ids) {
    mx += all[static_cast<size_t>(id)].x;
    my += all[static_cast<size_t>(id)].y;
  }
  const double n = static_cast<double>(ids.size());
  mx /= n;
  my /= n;
  double sxx = 0, syy = 0, sxy = 0;
  for (int id : ids) {
    const double dx = all[static_cast<size_t>(id)].x - mx, dy = all[static_cast<size_t>(id)].y - my;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  sxx /= n;
  syy /= n;
  sxy /= n;
  const double min_eig =
      0.5 * (sxx + syy) - std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  return min_eig > 0.01 * square * square;
}

// The corner as the point every edge pixel's gradient is orthogonal to (cornerSubPix's model),
// over the edge pixels of the X junction only: pixels whose board position lies within the white
// margin's width of one of the corner's two edge lines ("the cross", where all the gradient is),
// up to about half a square away, so neither the markers' edges nor the next corner take part.
// `H` maps board mm to pixels; `margin_mm` is the white margin around the markers.
bool refineOnCross(const cv::Mat& gray, const cv::Matx33d& H, double margin_mm, double square_mm,
                   double px_per_mm, cv::Point2f* corner) {
  const cv::Matx33d Hinv = H.inv();
  auto toBoard = [&](double u, double v) {
    const cv::Vec3d b = Hinv * cv::Vec3d(u, v, 1);
    return cv::Point2d(b[0] / b[2], b[1] / b[2]);
  };
  const double guard_mm = 1.5 / px_per_mm;  // blur and the marker corners' rounding
  const double half_width = margin_mm - guard_mm;
  if (half_width <= 0.5 / px_per_mm) return false;
  const double reach_mm = 0.45 * square_mm;
  const int radius = std::max(3, std::min(25, static_cast<int>(reach_mm * px_per_mm * 1.5)));
  cv::Point2d p = *corner;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const cv::Point2d pb = toBoard(p.x, p.y);
    cv::Matx22d A = cv::Matx22d::zeros();
    cv::Vec2d rhs(0, 0);
    int used = 0;
    const int x0 = std::max(1, static_cast<int>(std::floor(p.x)) - radius);
    const int x1 = std::min(gray.cols - 2, static_cast<int>(std::ceil(p.x)) + radius);
    const int y0 = std::max(1, static_cast<int>(std::floor(p.y)) - radius);
    const int y1 = std::min(gray.rows - 2, static_cast<int>(std::ceil(p.y)) + radius);
    for (int y = y0; y <= y1; ++y) {
      const uint8_t* row = gray.ptr<uint8_t>(y);
      const uint8_t* up = gray.ptr<uint8_t>(y - 1);
      const uint8_t* down = gray.ptr<uint8_t>(y + 1);
      for (int x = x0; x <= x1; ++x) {
        const cv::Point2d rel = toBoard(x, y) - pb;
        if (std::max(std::abs(rel.x), std::abs(rel.y)) > reach_mm) continue;
        if (std::abs(rel.x) >= half_width && std::abs(rel.y) >= half_width) continue;
        const double gx = 0.5 * (row[x + 1] - row[x - 1]), gy = 0.5 * (down[x] - up[x]);
        const double gxx = gx * gx, gxy = gx * gy, gyy = gy * gy;
        A(0, 0) += gxx;
        A(0, 1) += gxy;
        A(1, 1) += gyy;
        rhs[0] += gxx * x + gxy * y;
        rhs[1] += gxy * x + gyy * y;
        ++used;
      }
    }
    A(1, 0) = A(0, 1);
    const double det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
    if (used < 20 || !(det > 1e-9 * (A(0, 0) + A(1, 1)) * (A(0, 0) + A(1, 1)))) return false;
    const cv::Vec2d next = A.inv() * rhs;
    const cv::Point2d q(next[0], next[1]);
    const double step = cv::norm(q - p);
    p = q;
    if (step < 1e-4) break;
  }
  if (cv::norm(p - cv::Point2d(*corner)) > 1.5) return false;
  *corner = cv::Point2f(static_cast<float>(p.x), static_cast<float>(p.y));
  return true;
}

}  // namespace

cv::Ptr<cv::aruco::CharucoBoard> openCVCharucoBoard(const BoardSpec& board) {
  const auto dict = dictionaryOf(board);
  return cv::aruco::CharucoBoard::create(board.cols, board.rows,
                                         static_cast<float>(board.spacing_mm),
                                         static_cast<float>(board.marker_mm), dict);
}

cv::Mat charucoMarkerBits(const BoardSpec& board, int marker_id) {
  const auto dict = dictionaryOf(board);
  if (marker_id < 0 || marker_id >= dict->bytesList.rows)
    throw std::invalid_argument("charuco: marker id " + std::to_string(marker_id) +
                                " outside dictionary " + board.dictionary);
  return cv::aruco::Dictionary::getBitsFromByteList(
      dict->bytesList.rowRange(marker_id, marker_id + 1), dict->markerSize);
}

Detection detectCharuco(const cv::Mat& gray, const BoardSpec& board,
                        const CharucoDetectOptions& options) {
  if (gray.empty() || gray.type() != CV_8UC1)
    throw std::invalid_argument("detectCharuco: expected an 8-bit gray image");
  const cv::Ptr<cv::aruco::CharucoBoard> cv_board = openCVCharucoBoard(board);
  Detection d;
  auto params = cv::aruco::DetectorParameters::create();
  // Marker corners refined in a small window: a marker's corner is only the white margin away
  // from the dark squares' edges, and OpenCV's default window (5) reaches them (the corners'
  // starting points below were then 1.5-2.7 px off on tilted renders; with 2, within 0.25 px).
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  params->cornerRefinementWinSize = 2;
  std::vector<std::vector<cv::Point2f>> marker_corners, rejected;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(gray, cv_board->dictionary, marker_corners, marker_ids, params,
                           rejected);
  if (options.refine_markers && !marker_ids.empty())
    cv::aruco::refineDetectedMarkers(gray, cv_board, marker_corners, marker_ids, rejected,
                                     cv::noArray(), cv::noArray(), 10.f, 3.f, true, cv::noArray(),
                                     params);
  if (marker_ids.empty()) return d;
  // Which corners: OpenCV's choice (both markers beside a corner found).
  std::vector<cv::Point2f> cv_corners;
  std::vector<int> cv_ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, gray, cv_board, cv_corners,
                                       cv_ids);
  if (static_cast<int>(cv_ids.size()) < kCharucoMinCorners) return d;

  std::vector<int> marker_index(cv_board->ids.size(), -1);  // board marker -> detection
  for (size_t m = 0; m < marker_ids.size(); ++m)
    if (marker_ids[m] >= 0 && marker_ids[m] < static_cast<int>(marker_index.size()))
      marker_index[static_cast<size_t>(marker_ids[m])] = static_cast<int>(m);
  const double margin = 0.5 * (board.spacing_mm - board.marker_mm);
  std::vector<size_t> order(cv_ids.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cv_ids[a] < cv_ids[b]; });
  for (size_t k : order) {
    const int id = cv_ids[k];
    cv::Point2f p = cv_corners[k];
    if (options.subpix) {
      // OpenCV's corner comes from its own cornerSubPix, whose window reaches the markers beside
      // it when the white margin is a few pixels wide (0.7 px RMS from the truth on tilted
      // renders, single corners 4-7 px off). Start instead from the homography of the two
      // markers beside the corner and refine over the corner's own edge pixels (refineOnCross).
      std::vector<cv::Point2f> board_xy, image_xy;
      for (int marker : cv_board->nearestMarkerIdx[static_cast<size_t>(id)]) {
        const int m = marker_index[static_cast<size_t>(marker)];
        if (m < 0) continue;
        for (int c = 0; c < 4; ++c) {
          const cv::Point3f& o =
              cv_board->objPoints[static_cast<size_t>(marker)][static_cast<size_t>(c)];
          board_xy.emplace_back(o.x, o.y);
          image_xy.push_back(marker_corners[static_cast<size_t>(m)][static_cast<size_t>(c)]);
        }
      }
      if (board_xy.size() < 8) continue;
      const cv::Mat H = cv::findHomography(board_xy, image_xy, 0);
      if (H.empty()) continue;
      const cv::Point3f& c3 = cv_board->chessboardCorners[static_cast<size_t>(id)];
      const cv::Point2f c(c3.x, c3.y);
      const float mg = static_cast<float>(margin);
      std::vector<cv::Point2f> around{c, c + cv::Point2f(mg, 0), c - cv::Point2f(mg, 0),
                                      c + cv::Point2f(0, mg), c - cv::Point2f(0, mg)},
          mapped;
      cv::perspectiveTransform(around, mapped, H);
      double margin_px = std::numeric_limits<double>::infinity();
      for (size_t i = 1; i < mapped.size(); ++i)
        margin_px = std::min(margin_px, cv::norm(mapped[i] - mapped[0]));
      p = mapped[0];
      if (p.x < 2 || p.y < 2 || p.x > gray.cols - 3 || p.y > gray.rows - 3) continue;
      if (!refineOnCross(gray, cv::Matx33d(H), margin, board.spacing_mm, margin_px / margin, &p))
        continue;
    }
    d.ids.push_back(id);
    d.points.push_back(p);
  }
  if (static_cast<int>(d.ids.size()) < kCharucoMinCorners ||
      !spansPlane(board.objectPoints(), d.ids, board.spacing_mm)) {
    d.ids.clear();
    d.points.clear();
    return d;
  }
  d.found = true;
  d.method = "charuco";
  d.orientation_unique = true;
  return d;
}

}  // namespace stria
