#pragma once
// Circle-grid detection: candidate blobs, OpenCV's grid search, perspective-correct centres.
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/board.h"

namespace stria {

// The blob filter for a grid in an image of `image` size: the largest circle a grid that fits
// in the image can show (its diagonal no longer than the image's, 25 % for perspective; circles
// no wider than the nearest-neighbour spacing), and other limits loose enough for strongly
// foreshortened, blurred or laser-crossed circles.
struct CircleBlobLimits {
  float min_area = 0, max_area = 0;  // px^2
};
CircleBlobLimits circleBlobLimits(const BoardSpec& board, cv::Size image);

// True when every centre lies where the homography of its grid neighbours (within two
// nearest-neighbour spacings, itself left out) puts it, within a fifth of the local spacing:
// a grid search that numbered the blobs wrongly, or took a clutter blob for a circle, fails
// this; lens distortion does not (the neighbourhoods are local).
bool circleGridConsistent(const BoardSpec& board, const std::vector<cv::Point2f>& centres);

// Finds the circles of `board` (Circles or AsymmetricCircles) in `gray` (CV_8UC1), in
// objectPoints() order (as cv::findCirclesGrid orders them), centres refined by
// refineCircleCentres(). Two candidate sets are tried in turn: blobs filtered by
// circleBlobLimits(), grouped by size; then the blobs of OpenCV's default SimpleBlobDetector
// (what cv::findCirclesGrid uses), so every grid OpenCV's plain pipeline finds is found.
// A grid whose circles mostly fail the edge fit, or that is not circleGridConsistent(), is
// rejected as a false match (not OpenCV's own: what it finds is kept).
bool findCircleGrid(const cv::Mat& gray, const BoardSpec& board, std::vector<cv::Point2f>* centres);

}  // namespace stria
