#pragma once
// ChArUco boards (BoardType::Charuco) with OpenCV 4.6's contrib aruco module: the board as
// OpenCV builds it, and detection of its inner corners from the markers, also when the board
// is seen in part (it leaves the image, or something covers it).
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/core.hpp>

#include "core/camera/board.h"
#include "core/camera/detect.h"

namespace stria {

// Fewest corners a ChArUco detection needs to count as found (and they must not lie on one
// line): enough for a pose, with some redundancy.
inline constexpr int kCharucoMinCorners = 6;

// OpenCV's board for `board` (type Charuco; std::invalid_argument otherwise). Its frame is
// OpenCV's: BoardSpec::objectPoints()[k] == chessboardCorners[k] - (square, square, 0).
cv::Ptr<cv::aruco::CharucoBoard> openCVCharucoBoard(const BoardSpec& board);
// The dictionary's marker bits: markers(), each cells x cells (no border), 1 = white, row by row
// (first row at the top of the printed marker).
cv::Mat charucoMarkerBits(const BoardSpec& board, int marker_id);

struct CharucoDetectOptions {
  // Look again for the markers the first pass missed where the board layout puts them
  // (cv::aruco::refineDetectedMarkers).
  bool refine_markers = true;
  // Each corner placed by the homography of the two markers beside it and refined like
  // cornerSubPix (every edge pixel's gradient orthogonal to the corner), over the pixels of the
  // corner's two edge lines only, up to ~half a square away, so the markers' edges never take
  // part. False: OpenCV's interpolateCornersCharuco corners as they are. On tilted renders of the
  // virtual rig: 0.046 px RMS from the truth, OpenCV's 0.69 px (its refinement window reaches
  // the markers; tests/camera/charuco_test.cpp).
  bool subpix = true;
};

// Finds the inner corners of a ChArUco `board` in 8-bit gray `gray`. found = at least
// kCharucoMinCorners corners not on one line; points with ids (index into objectPoints(), the
// ChArUco corner id), sorted by id; method "charuco"; orientation_unique = true (the markers
// fix the frame).
Detection detectCharuco(const cv::Mat& gray, const BoardSpec& board,
                        const CharucoDetectOptions& options = {});

}  // namespace stria
