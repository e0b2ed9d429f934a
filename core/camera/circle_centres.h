#pragma once
// Perspective-correct sub-pixel centres of the circles of a detected circle grid.
//
// The centre of an imaged circle (an ellipse) is not the image of the circle's centre: under
// perspective the two differ by up to a pixel for large, tilted circles, and blob centroids
// carry that bias. This refinement works in the board plane instead: a homography fitted to the
// grid's neighbouring centres maps board coordinates to the image; the circle's edge is found
// along rays drawn in the board plane (sampled through that homography, so in the board's
// fronto-parallel view), a circle is fitted to the edge points there (robustly, so a laser line
// or a reflection across a circle costs only the rays it touches), and its centre is mapped
// back. Centres and homographies are iterated to a fixed point.
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/board.h"

namespace stria {

struct CircleRefinement {
  int refined = 0;     // circles whose edge fit succeeded (the others keep their input centre)
  int iterations = 0;  // homography / edge-fit rounds run
};

// `gray`: CV_8UC1. `centres`: board.pointCount() points in objectPoints() order (a circle
// grid's), replaced by the refined centres. Dark circles on a bright board.
CircleRefinement refineCircleCentres(const cv::Mat& gray, const BoardSpec& board,
                                     std::vector<cv::Point2f>* centres);

}  // namespace stria
