#include "core/camera/calibrate.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <stdexcept>

namespace stria {

namespace {

std::string viewLabel(const std::vector<ViewObservation>& views, size_t i) {
  std::string s = "view " + std::to_string(i);
  if (!views[i].name.empty()) s += " (\"" + views[i].name + "\")";
  return s;
}

void checkImageSize(cv::Size image_size, const char* where) {
  if (image_size.width <= 0 || image_size.height <= 0)
    throw std::invalid_argument(std::string(where) + ": image size must be positive (got " +
                                std::to_string(image_size.width) + "x" +
                                std::to_string(image_size.height) + ")");
}

void checkViews(const std::vector<ViewObservation>& views, const BoardSpec& board,
                const char* where) {
  board.check();
  const size_t n = static_cast<size_t>(board.pointCount());
  for (size_t i = 0; i < views.size(); ++i) {
    const auto& pts = views[i].image_points;
    const auto& ids = views[i].ids;
    if (ids.empty() && pts.size() != n)
      throw std::invalid_argument(std::string(where) + ": " + viewLabel(views, i) + " has " +
                                  std::to_string(pts.size()) + " points, board " +
                                  board.toString() + " has " + std::to_string(n) +
                                  (pts.empty() ? " (board not detected?)" : ""));
    if (!ids.empty()) {
      if (ids.size() != pts.size())
        throw std::invalid_argument(std::string(where) + ": " + viewLabel(views, i) + " has " +
                                    std::to_string(pts.size()) + " points but " +
                                    std::to_string(ids.size()) + " ids");
      if (pts.size() < 6)
        throw std::invalid_argument(std::string(where) + ": " + viewLabel(views, i) + " has " +
                                    std::to_string(pts.size()) +
                                    " points of the board; at least 6 are needed");
      std::vector<int> sorted = ids;
      std::sort(sorted.begin(), sorted.end());
      if (sorted.front() < 0 || sorted.back() >= static_cast<int>(n))
        throw std::invalid_argument(std::string(where) + ": " + viewLabel(views, i) +
                                    " has a point id outside board " + board.toString());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        throw std::invalid_argument(std::string(where) + ": " + viewLabel(views, i) +
                                    " has a point id twice");
    }
    for (const auto& p : pts)
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw std::invalid_argument(std::string(where) + ": " + viewLabel(views, i) +
                                    " has a non-finite image point");
  }
}

// The board points of a (checked) view, in the order of its image points.
std::vector<cv::Point3f> viewObjectPoints(const ViewObservation& view,
                                          const std::vector<cv::Point3f>& all) {
  if (view.ids.empty()) return all;
  std::vector<cv::Point3f> out;
  out.reserve(view.ids.size());
  for (int id : view.ids) out.push_back(all[static_cast<size_t>(id)]);
  return out;
}

// The image positions of the board's four outer points (first point, end of the first row,
// last point, start of the last row): the points themselves for a full view, else mapped by the
// homography of the points the view has.
std::array<cv::Point2d, 4> outerQuad(const ViewObservation& view, const BoardSpec& board,
                                     const std::vector<cv::Point3f>& all) {
  const size_t cols = static_cast<size_t>(board.pointCols());
  const size_t rows = static_cast<size_t>(board.pointRows());
  const size_t corner_ids[4] = {0, cols - 1, rows * cols - 1, (rows - 1) * cols};
  std::array<cv::Point2d, 4> q;
  if (view.ids.empty()) {
    for (int k = 0; k < 4; ++k) q[static_cast<size_t>(k)] = view.image_points[corner_ids[k]];
    return q;
  }
  std::vector<cv::Point2f> board_xy;
  for (int id : view.ids)
    board_xy.emplace_back(all[static_cast<size_t>(id)].x, all[static_cast<size_t>(id)].y);
  const cv::Mat H = cv::findHomography(board_xy, view.image_points, 0);
  std::vector<cv::Point2f> corners, mapped;
  for (size_t id : corner_ids) corners.emplace_back(all[id].x, all[id].y);
  if (H.empty()) {
    // Degenerate (points on a line): no area, the quad collapses to the points' mean.
    cv::Point2d m(0, 0);
    for (const auto& p : view.image_points) m += cv::Point2d(p) / double(view.image_points.size());
    q.fill(m);
    return q;
  }
  cv::perspectiveTransform(corners, mapped, H);
  for (size_t k = 0; k < 4; ++k) q[k] = mapped[k];
  return q;
}

Pose poseFromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  Eigen::Vector3d te;
  cv::Mat R64, t64;
  R.convertTo(R64, CV_64F);
  tvec.reshape(1, 3).convertTo(t64, CV_64F);
  cv::cv2eigen(R64, Re);
  cv::cv2eigen(t64, te);
  Pose T = Pose::Identity();
  T.linear() = Re;
  T.translation() = te;
  return T;
}

// Residuals (observed - projected) and their RMS.
double residuals(const std::vector<cv::Point3f>& object, const std::vector<cv::Point2f>& observed,
                 const cv::Mat& rvec, const cv::Mat& tvec, const cv::Mat& K, const cv::Mat& D,
                 std::vector<cv::Point2f>* out) {
  std::vector<cv::Point2d> projected;
  std::vector<cv::Point3d> object_d(object.begin(), object.end());
  cv::projectPoints(object_d, rvec, tvec, K, D, projected);
  double sum = 0;
  if (out) out->resize(observed.size());
  for (size_t k = 0; k < observed.size(); ++k) {
    const double du = observed[k].x - projected[k].x;
    const double dv = observed[k].y - projected[k].y;
    sum += du * du + dv * dv;
    if (out) (*out)[k] = cv::Point2f(static_cast<float>(du), static_cast<float>(dv));
  }
  return observed.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(observed.size()));
}

double quadArea(const cv::Point2d q[4]) {
  // Shoelace via the diagonals, as ROS's _calculate_area.
  const cv::Point2d p = q[3] - q[1];  // down_left - up_right
  const cv::Point2d r = q[2] - q[0];  // down_right - up_left
  return std::abs(p.x * r.y - p.y * r.x) / 2.0;
}

double angleAt(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c) {
  const cv::Point2d ab = a - b, cb = c - b;
  const double den = cv::norm(ab) * cv::norm(cb);
  if (!(den > 0)) return CV_PI / 2;
  return std::acos(std::max(-1.0, std::min(1.0, ab.dot(cb) / den)));
}

void updateRange(CoverageRange* r, double v, bool first) {
  if (first) {
    r->min = r->max = v;
  } else {
    r->min = std::min(r->min, v);
    r->max = std::max(r->max, v);
  }
}

int calibFlags(const CalibrationFlags& f) {
  int flags = 0;
  if (f.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (f.zero_tangent) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (!f.use_k3) flags |= cv::CALIB_FIX_K3;
  if (f.fix_principal_point) flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
  return flags;
}

}  // namespace

Coverage computeCoverage(const std::vector<ViewObservation>& views, const BoardSpec& board,
                         cv::Size image_size) {
  checkImageSize(image_size, "computeCoverage");
  checkViews(views, board, "computeCoverage");
  const double w = image_size.width, h = image_size.height;
  Coverage c;
  c.cell_counts.assign(kCoverageCols * kCoverageRows, 0);
  const std::vector<cv::Point3f> all = board.objectPoints();
  for (size_t i = 0; i < views.size(); ++i) {
    const auto& pts = views[i].image_points;
    double su = 0, sv = 0;
    for (const auto& p : pts) {
      su += p.x;
      sv += p.y;
      // Pixel centres at integers: the image spans [-0.5, w - 0.5).
      const int cu = std::clamp(static_cast<int>(std::floor((p.x + 0.5) / w * kCoverageCols)), 0,
                                kCoverageCols - 1);
      const int cv_ = std::clamp(static_cast<int>(std::floor((p.y + 0.5) / h * kCoverageRows)), 0,
                                 kCoverageRows - 1);
      ++c.cell_counts[static_cast<size_t>(cv_ * kCoverageCols + cu)];
    }
    const std::array<cv::Point2d, 4> quad = outerQuad(views[i], board, all);
    const cv::Point2d* q = quad.data();
    const double area = quadArea(q);
    const double border = std::sqrt(area);
    const double n = static_cast<double>(pts.size());
    const double px = std::clamp((su / n - border / 2) / std::max(1e-9, w - border), 0.0, 1.0);
    const double py = std::clamp((sv / n - border / 2) / std::max(1e-9, h - border), 0.0, 1.0);
    const double psize = std::sqrt(area / (w * h));
    const double pskew = std::min(1.0, 2.0 * std::abs(CV_PI / 2 - angleAt(q[0], q[1], q[2])));
    updateRange(&c.x, px, i == 0);
    updateRange(&c.y, py, i == 0);
    updateRange(&c.size, psize, i == 0);
    updateRange(&c.skew, pskew, i == 0);
  }
  const auto filled =
      std::count_if(c.cell_counts.begin(), c.cell_counts.end(), [](int k) { return k > 0; });
  c.cell_fraction = static_cast<double>(filled) / static_cast<double>(c.cell_counts.size());
  return c;
}

CameraCalibrationResult calibrateCamera(const std::vector<ViewObservation>& views,
                                        const BoardSpec& board, cv::Size image_size,
                                        const CalibrationFlags& flags) {
  checkImageSize(image_size, "calibrateCamera");
  checkViews(views, board, "calibrateCamera");
  if (views.size() < 3)
    throw std::invalid_argument("calibrateCamera: need at least 3 views with the board, got " +
                                std::to_string(views.size()));
  const std::vector<cv::Point3f> all = board.objectPoints();
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  object_points.reserve(views.size());
  image_points.reserve(views.size());
  for (const auto& v : views) {
    object_points.push_back(viewObjectPoints(v, all));
    image_points.push_back(v.image_points);
  }

  // Identity start: with CALIB_FIX_ASPECT_RATIO OpenCV keeps the ratio fx/fy of this matrix (1).
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat D = cv::Mat::zeros(5, 1, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat std_intrinsics, std_extrinsics, per_view;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100,
                                  DBL_EPSILON);
  try {
    cv::calibrateCamera(object_points, image_points, image_size, K, D, rvecs, tvecs, std_intrinsics,
                        std_extrinsics, per_view, calibFlags(flags), criteria);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(std::string("calibrateCamera: OpenCV failed: ") + e.what());
  }

  CameraCalibrationResult r;
  r.flags = flags;
  r.model = CameraModel::fromOpenCV(K, D, image_size);
  try {
    r.model.check();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("calibrateCamera: calibration diverged: ") + e.what());
  }
  const cv::Mat K64 = r.model.cameraMatrix(), D64 = r.model.distCoeffs();
  double sum_sq = 0;
  size_t count = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    ViewResult v;
    v.name = views[i].name;
    v.T_cam_board = poseFromRvecTvec(rvecs[i], tvecs[i]);
    v.rms_px = residuals(object_points[i], views[i].image_points, rvecs[i], tvecs[i], K64, D64,
                         &v.residuals_px);
    sum_sq += v.rms_px * v.rms_px * static_cast<double>(v.residuals_px.size());
    count += v.residuals_px.size();
    r.views.push_back(std::move(v));
  }
  r.rms_px = std::sqrt(sum_sq / static_cast<double>(count));
  if (!std::isfinite(r.rms_px))
    throw std::runtime_error("calibrateCamera: reprojection error is not finite");

  cv::Mat s;
  std_intrinsics.reshape(1, static_cast<int>(std_intrinsics.total())).convertTo(s, CV_64F);
  auto sd = [&](int i) { return i < static_cast<int>(s.total()) ? s.at<double>(i) : 0.0; };
  r.std_fx = sd(0);
  r.std_fy = sd(1);
  r.std_cx = sd(2);
  r.std_cy = sd(3);
  for (int i = 0; i < 5; ++i) r.std_dist[static_cast<size_t>(i)] = sd(4 + i);
  // Fixed parameters have no uncertainty (OpenCV already reports 0 for them; be explicit).
  if (flags.zero_tangent) r.std_dist[2] = r.std_dist[3] = 0;
  if (!flags.use_k3) r.std_dist[4] = 0;
  if (flags.fix_principal_point) r.std_cx = r.std_cy = 0;
  // With a fixed aspect ratio OpenCV estimates fy and derives fx = aspect * fy (reporting 0 for
  // fx); its uncertainty is then aspect * std(fy).
  if (flags.fix_aspect_ratio) r.std_fx = r.std_fy * r.model.fx / r.model.fy;

  r.coverage = computeCoverage(views, board, image_size);
  return r;
}

std::vector<size_t> findOutlierViews(const CameraCalibrationResult& result, double factor) {
  if (!(factor > 0)) throw std::invalid_argument("findOutlierViews: factor must be positive");
  std::vector<size_t> out;
  if (result.views.empty()) return out;
  std::vector<double> rms;
  for (const auto& v : result.views) rms.push_back(v.rms_px);
  std::vector<double> sorted = rms;
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  for (size_t i = 0; i < n; ++i)
    if (rms[i] > factor * median) out.push_back(i);
  return out;
}

CrossValidation leaveOneOut(const std::vector<ViewObservation>& views, const BoardSpec& board,
                            cv::Size image_size, const CalibrationFlags& flags) {
  checkImageSize(image_size, "leaveOneOut");
  checkViews(views, board, "leaveOneOut");
  if (views.size() < 4)
    throw std::invalid_argument(
        "leaveOneOut: need at least 4 views (3 to calibrate, 1 held out)"
        ", got " +
        std::to_string(views.size()));
  const std::vector<cv::Point3f> all = board.objectPoints();
  CrossValidation cvr;
  for (size_t i = 0; i < views.size(); ++i) {
    std::vector<ViewObservation> train;
    for (size_t k = 0; k < views.size(); ++k)
      if (k != i) train.push_back(views[k]);
    const CameraCalibrationResult calib = calibrateCamera(train, board, image_size, flags);
    const cv::Mat K = calib.model.cameraMatrix(), D = calib.model.distCoeffs();
    const std::vector<cv::Point3f> object = viewObjectPoints(views[i], all);
    cv::Mat rvec, tvec;
    if (!cv::solvePnP(object, views[i].image_points, K, D, rvec, tvec, false,
                      cv::SOLVEPNP_ITERATIVE))
      throw std::runtime_error("leaveOneOut: solvePnP failed for held-out " + viewLabel(views, i));
    cv::solvePnPRefineLM(
        object, views[i].image_points, K, D, rvec, tvec,
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, DBL_EPSILON));
    cvr.per_view_rms_px.push_back(
        residuals(object, views[i].image_points, rvec, tvec, K, D, nullptr));
  }
  double sum = 0;
  for (double v : cvr.per_view_rms_px) sum += v;
  cvr.mean_rms_px = sum / static_cast<double>(cvr.per_view_rms_px.size());
  return cvr;
}

}  // namespace stria
