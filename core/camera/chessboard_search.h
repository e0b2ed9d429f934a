#pragma once
// Where the default chessboard detector starts, chosen from the board and the image: dense
// boards (many inner corners) and very large images go to the classic detector first, searched
// on a reduced image; refinement is always at full resolution (detect.cpp).
//
// Why: cv::findChessboardCornersSB with EXHAUSTIVE | ACCURACY costs 2-3 s on a 1928x1208 image
// of a 28x17 board and still fails on some renders (and on every real photo of one), while the
// classic detector finds such boards in milliseconds. The classic search runs on a reduced
// image only where the squares stay large there: it drops quads under 25 px^2, the far squares
// of a 30-degree tilt are half the near ones, and a failed search over hundreds of quads costs
// over a second (one of 30 renders of the 28x17 board failed at half size that way).
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/board.h"

namespace stria {

struct ChessboardSearchPlan {
  bool classic_first = false;  // classic (reduced image) before the sector-based detector
  int scale = 1;               // the classic search runs on the image reduced by this (1, 2, 4)
};

// Dense: >= 150 inner corners; very large image: >= 4 Mpx. The scale is the largest power of
// two at which a board spanning 40 % of the image still shows squares of >= 16 px (so 1 for a
// 28x17 board at 1928x1208, 2 for a 17x11 one).
ChessboardSearchPlan planChessboardSearch(const BoardSpec& board, cv::Size image);

// The classic detector (adaptive threshold, normalised image) on `gray` reduced by `scale`
// (area averaging), behind OpenCV's quick chessboard test (on the half-size image) so that an
// image without the board costs milliseconds. Corners (unrefined) in full-resolution pixels,
// OpenCV's order.
bool findChessboardReduced(const cv::Mat& gray, const BoardSpec& board, int scale,
                           std::vector<cv::Point2f>* pts);

}  // namespace stria
