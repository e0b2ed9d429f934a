#pragma once
// The laser alone: a laser-on image minus the laser-off image of the same scene, so printed
// patterns, object edges and ambient light cancel and only the stripe is left for extraction.
#include <opencv2/core.hpp>

namespace stria {

// `off` is scaled by on_exposure / off_exposure first (when it was taken at another exposure);
// negative differences clip to 0. Same size and type required (8 or 16-bit mono); throws
// std::invalid_argument otherwise.
cv::Mat subtractLaserOff(const cv::Mat& on, const cv::Mat& off, double on_exposure = 1.0,
                         double off_exposure = 1.0);

}  // namespace stria
