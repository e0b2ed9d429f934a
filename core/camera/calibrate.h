#pragma once
// Zhang camera calibration from board detections (OpenCV's calibrateCamera overload that also
// returns standard deviations, a.k.a. calibrateCameraExtended), with recomputed per-view
// residuals, parameter standard deviations, image coverage, outlier views and leave-one-out
// cross-validation.
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera/board.h"
#include "core/camera/camera_model.h"
#include "core/geometry/transform.h"

namespace stria {

struct CalibrationFlags {
  bool fix_aspect_ratio = false;     // fx / fy fixed to 1
  bool zero_tangent = false;         // p1 = p2 = 0
  bool use_k3 = false;               // estimate k3 (else k3 = 0)
  bool fix_principal_point = false;  // (cx, cy) = ((w - 1) / 2, (h - 1) / 2)
};

struct ViewObservation {
  std::string name;  // image file name or other label used in messages
  // board.pointCount() points in objectPoints() order, or, with `ids`, the points a view of part
  // of the board found (ChArUco; Detection::points and ids).
  std::vector<cv::Point2f> image_points;
  std::vector<int> ids = {};  // index into objectPoints() of each point; empty = all, in order
};

struct ViewResult {
  std::string name;
  double rms_px = 0;
  Pose T_cam_board = Pose::Identity();
  std::vector<cv::Point2f> residuals_px;  // observed - projected, per point of the view
};

struct CoverageRange {
  double min = 0, max = 0;
  double range() const { return max - min; }
};

// How well a set of views covers the image and the pose space. Per-view parameters follow ROS
// camera_calibration (calibrator.py _get_parameters), all in [0, 1]; for each view, with the
// board's outer quad Q = (first point, last point of the first row, last point, first point of
// the last row) and A = area(Q) in px^2, b = sqrt(A):
//   x    = clamp((mean u - b / 2) / (width - b), 0, 1)   (border-adjusted as in ROS)
//   y    = clamp((mean v - b / 2) / (height - b), 0, 1)
//   size = sqrt(A / (width * height))
//   skew = min(1, 2 * |pi/2 - angle of Q at its second corner (end of the first row)|), exactly
//          ROS's _calculate_skew (angle between the first-row edge and the last-column edge)
// The ranges are min / max over the views. A view of part of a board (with ids) uses the quad of
// the whole board's outer corners mapped by the homography of its points, and the mean of the
// points it has.
struct Coverage {
  double cell_fraction = 0;      // fraction of a 10x8 grid of image cells with >= 1 point
  std::vector<int> cell_counts;  // 80 entries row-major, 10 columns x 8 rows: points per cell
  CoverageRange x, y, size, skew;
};

inline constexpr int kCoverageCols = 10;
inline constexpr int kCoverageRows = 8;

// Throws std::invalid_argument for a non-positive image size or a view with the wrong number
// of points (or ids that do not match them). Views with points outside the image count in the
// nearest border cell.
Coverage computeCoverage(const std::vector<ViewObservation>& views, const BoardSpec& board,
                         cv::Size image_size);

struct CameraCalibrationResult {
  CameraModel model;
  double rms_px = 0;              // sqrt(mean squared residual) over all points of all views
  std::vector<ViewResult> views;  // same order as the input views
  double std_fx = 0, std_fy = 0, std_cx = 0, std_cy = 0;  // pixels, 1 sigma
  std::array<double, 5> std_dist{};                       // k1 k2 p1 p2 k3; 0 for fixed ones
  Coverage coverage;
  CalibrationFlags flags;
};

// Calibrates from >= 3 views, each with exactly board.pointCount() points, or with ids and at
// least 6 points (else std::invalid_argument naming the view). Throws std::runtime_error when
// OpenCV fails or the result is not finite.
CameraCalibrationResult calibrateCamera(const std::vector<ViewObservation>& views,
                                        const BoardSpec& board, cv::Size image_size,
                                        const CalibrationFlags& flags);

// Indices of the views whose RMS is over factor x the median view RMS.
std::vector<size_t> findOutlierViews(const CameraCalibrationResult& result, double factor = 3.0);

struct CrossValidation {
  double mean_rms_px = 0;               // mean of per_view_rms_px
  std::vector<double> per_view_rms_px;  // held-out reprojection RMS, same order as the views
};

// For each view: calibrate on the others, solve the held-out view's pose with those intrinsics
// (solvePnP ITERATIVE + solvePnPRefineLM) and measure its reprojection RMS. Needs >= 4 views.
CrossValidation leaveOneOut(const std::vector<ViewObservation>& views, const BoardSpec& board,
                            cv::Size image_size, const CalibrationFlags& flags);

}  // namespace stria
