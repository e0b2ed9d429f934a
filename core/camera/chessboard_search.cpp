#include "core/camera/chessboard_search.h"

#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace stria {

ChessboardSearchPlan planChessboardSearch(const BoardSpec& board, cv::Size image) {
  ChessboardSearchPlan plan;
  plan.classic_first = board.pointCount() >= 150 || image.area() >= 4000000;
  // The largest square a board that fits in the image can show.
  const double square_max = std::min(static_cast<double>(image.width) / (board.cols + 1),
                                     static_cast<double>(image.height) / (board.rows + 1));
  for (int s : {4, 2})
    if (0.4 * square_max / s >= 16) {
      plan.scale = s;
      break;
    }
  return plan;
}

bool findChessboardReduced(const cv::Mat& gray, const BoardSpec& board, int scale,
                           std::vector<cv::Point2f>* pts) {
  // checkChessboard is what CALIB_CB_FAST_CHECK runs first; called on its own (on a half-size
  // image, where it is 4x cheaper and still sees the squares) it skips the flag's extra
  // binarised test, which costs more than the search itself on a clean image.
  cv::Mat half = gray;
  const bool halved = gray.cols >= 640 && gray.rows >= 480;
  if (halved) cv::resize(gray, half, cv::Size(gray.cols / 2, gray.rows / 2), 0, 0, cv::INTER_AREA);
  if (!cv::checkChessboard(half, board.patternSize())) return false;
  cv::Mat small = gray;
  if (scale == 2 && halved)
    small = half;
  else if (scale > 1)
    cv::resize(gray, small, cv::Size(gray.cols / scale, gray.rows / scale), 0, 0, cv::INTER_AREA);
  if (!cv::findChessboardCorners(small, board.patternSize(), *pts,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return false;
  // Reduced pixel i covers full pixels [scale * i, scale * i + scale - 1].
  const float s = static_cast<float>(scale), off = 0.5f * (s - 1);
  for (auto& p : *pts) p = p * s + cv::Point2f(off, off);
  return true;
}

}  // namespace stria
