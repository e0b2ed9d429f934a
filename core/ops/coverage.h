#pragma once
// Coverage of the captured camera views, for the capture page's meter and its automatic
// capture: where board corners have been seen in the image, and how much a new view differs
// from the captured ones. The image and pose numbers are core's (computeCoverage, the
// parameters of ROS camera_calibration); this adds the per-view parameters and the "is this
// view new" test.
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/board.h"
#include "core/camera/calibrate.h"

namespace stria::ops {

// One view's position, size and skew, each in [0, 1] (see stria::Coverage).
struct ViewParameters {
  double x = 0, y = 0, size = 0, skew = 0;
};

// The parameters of one detection: board.pointCount() corners in objectPoints() order, or with
// `ids` the corners a partial view found (ChArUco; Detection::ids). Throws
// std::invalid_argument for a wrong point count or image size.
ViewParameters viewParameters(const std::vector<cv::Point2f>& corners, const BoardSpec& board,
                              cv::Size image_size, const std::vector<int>& ids = {});

// Sum of the absolute differences of the four parameters (ROS's sample distance).
double parameterDistance(const ViewParameters& a, const ViewParameters& b);

// True when `candidate` is at least `min_distance` away from every captured view (ROS: 0.2).
bool isNewView(const ViewParameters& candidate, const std::vector<ViewParameters>& captured,
               double min_distance = 0.2);

// Mean displacement of the corners between two detections of the same board, px; infinity
// when either is empty or their point counts differ. "Still" is a small value (< 0.5 px): the
// mean follows any motion of the board (shift, turn, scale) while detection noise, which
// the largest single displacement would pick up (~0.5 px at half size), averages out.
double cornerMotion(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b);

struct CaptureCoverage {
  int views = 0;      // views that entered the numbers
  Coverage coverage;  // ranges of the parameters and kCoverageCols x kCoverageRows cell counts
};

// The coverage of all captured views' corners. Views whose point count does not match the
// board (not detected) are skipped; no views gives zero ranges and empty cells.
CaptureCoverage captureCoverage(const std::vector<std::vector<cv::Point2f>>& views,
                                const BoardSpec& board, cv::Size image_size);
// The same for views that may show part of the board (each with its ids, or all points in
// order): partial ChArUco views fill the meter too. Views with no points are skipped.
CaptureCoverage coverageOfViews(const std::vector<ViewObservation>& views, const BoardSpec& board,
                                cv::Size image_size);

}  // namespace stria::ops
