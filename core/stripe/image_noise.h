#pragma once
// Robust noise of a mono image: the spread of differences between horizontally adjacent pixels
// (median absolute difference / (0.6745 sqrt 2) for Gaussian noise), over sampled rows. Edges and
// a stripe are a small share of the pairs, so they barely move the median. Used to keep the
// stripe threshold above the noise whatever the bit depth or gain (stripe.h, min_peak_sigmas).
#include <opencv2/core.hpp>

namespace stria {

// 1 sigma, in DN, of CV_8UC1 / CV_16UC1 `image` inside `roi` (and `mask` where nonzero, if not
// empty); 0 when fewer than 64 pixel pairs are available.
double estimateImageNoise(const cv::Mat& image, const cv::Mat& mask, const cv::Rect& roi);

}  // namespace stria
