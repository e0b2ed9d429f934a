#pragma once
// The board's pose from one image with known intrinsics (PnP + Levenberg-Marquardt refinement),
// and the image region the printed pattern covers.
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/board.h"
#include "core/camera/camera_model.h"
#include "core/camera/detect.h"
#include "core/geometry/transform.h"

namespace stria {

struct BoardPose {
  Pose T_cam_board = Pose::Identity();
  double rms_px = 0;  // reprojection RMS of the detected points
};

// Throws std::invalid_argument when the point count does not match the board.
BoardPose estimateBoardPose(const CameraModel& camera, const BoardSpec& board,
                            const std::vector<cv::Point2f>& image_points);
// Any detection, also one that sees the board in part (its ids); needs >= 4 points.
BoardPose estimateBoardPose(const CameraModel& camera, const BoardSpec& board,
                            const Detection& detection);

// 8-bit mask (255 inside) of the pattern area: the outer squares of a chessboard (or one
// spacing beyond the outer circles), shrunk by `inset_px` so edge pixels are excluded.
cv::Mat boardPatternMask(const CameraModel& camera, const BoardSpec& board, const Pose& T_cam_board,
                         double inset_px = 3.0);

}  // namespace stria

namespace stria {

// The board's bright print inside `region` (e.g. boardPatternMask), found by an Otsu threshold
// of `image` and eroded by `inset_px`, so a laser stripe there lies on one reflectance only:
// where a stripe crosses from white to black print its profile is lopsided and its centre biased.
cv::Mat brightPrintMask(const cv::Mat& image, const cv::Mat& region, double inset_px);

}  // namespace stria
