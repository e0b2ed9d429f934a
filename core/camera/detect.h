#pragma once
// Target detection in one image: chessboard corners and circle-grid centres, sub-pixel.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera/board.h"

namespace stria {

enum class ChessboardDetector {
  Auto,         // cv::findChessboardCornersSB + cornerSubPix; Classic when SB finds nothing.
                // Dense boards (>= 150 corners) and >= 4 Mpx images: Classic first (searched on
                // a reduced image where the squares allow), refined at full resolution; SB last
                // (chessboard_search.h)
  SectorBased,  // only cv::findChessboardCornersSB (NORMALIZE_IMAGE | EXHAUSTIVE | ACCURACY)
  Classic,      // only cv::findChessboardCorners (ADAPTIVE_THRESH | NORMALIZE_IMAGE) + cornerSubPix
};

struct Detection {
  bool found = false;
  // board.pointCount() points when found, in BoardSpec::objectPoints() order; empty otherwise.
  // A board that may be seen in part (ChArUco) gives the points it found, with `ids`.
  std::vector<cv::Point2f> points;
  // Index into BoardSpec::objectPoints() of each point; empty means every point, in order.
  std::vector<int> ids;
  // "sb+subpix", "sb", "classic", "circles" or "charuco"; empty when not found
  std::string method;
  // True when the board's own pattern fixes which end is point 0, so T_cam_board is the same
  // physical frame in every image (needed by hand-eye calibration): chessboards with cols + rows
  // odd, asymmetric circle grids and ChArUco boards.
  bool orientation_unique = false;
};

// Converts an 8- or 16-bit, 1-, 3- or 4-channel image to 8-bit gray (16-bit is scaled so that
// the image maximum maps to 255). Throws std::invalid_argument for other types or an empty image.
cv::Mat toGray8(const cv::Mat& image);

// Finds `board` in `image` (8/16-bit, 1/3/4 channels). Never throws for "board not visible"
// (returns found = false); throws std::invalid_argument for an unusable image or board spec.
//
// Point order: row by row as OpenCV's detectors return them, so point k matches
// board.objectPoints()[k]. For chessboards and symmetric circle grids the order is additionally
// made right-handed in the image (each row is reversed if needed so that, seen in the image,
// board x -> board y turns clockwise like u -> v), which means the board frame's z axis always
// points away from the camera, T_cam_board is a "front" view, and SB and Classic agree up to
// the board's 180-degree symmetry. For a chessboard with cols + rows odd, that half turn changes
// the colours, so it is resolved: the square between points 0, 1, cols and cols + 1 (board x and
// y in [0, square]) is dark. For other chessboards and symmetric circle grids the 180-degree
// ambiguity remains (which end is point 0 is OpenCV's choice; orientation_unique is false).
// Asymmetric grids keep OpenCV's order (their layout fixes the orientation).
// ChArUco boards (core/camera/charuco.h; `detector` is not used) give the corners they find, with
// ids, when at least kCharucoMinCorners of them not on one line are found: the board may leave
// the image or be partly covered. Their frame is fixed by the markers, z away from the camera.
Detection detectBoard(const cv::Mat& image, const BoardSpec& board,
                      ChessboardDetector detector = ChessboardDetector::Auto);

// The board-frame points of a detection's points, in the same order (uses `ids` when set).
// Throws std::invalid_argument when an id is out of range or the counts differ.
std::vector<cv::Point3f> detectedObjectPoints(const BoardSpec& board, const Detection& detection);

}  // namespace stria
