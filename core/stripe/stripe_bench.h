#pragma once
// The stripe extractor's speed measurement, shared by `stria bench stripe` and
// tests/bench/stripe_bench.cpp so both time the same frame, options and reference.
#include <opencv2/core.hpp>

#include <cstdint>

#include "core/stripe/stripe.h"
#include "core/stripe/synthetic_stripe.h"

namespace stria {

struct StripeBenchResult {
  double fps = 0;            // extractStripe, Steger, default options, frames/s
  double reference_fps = 0;  // extractStripeReferenceHessian (full-frame OpenCV filters)
  double ratio = 0;          // fps / reference_fps
  double limit_fps = 0;      // rowMaxLimitPass: one plain max over every pixel (memory bound)
  int width = 0, height = 0;
};

// The measured frame: Mono8, one near-vertical stripe (through the centre, tilted 3 degrees,
// sigma 2 px, peak 200 DN over 10 DN background, noise sigma 2 DN), fixed seed.
cv::Mat makeStripeBenchFrame(int width, int height);
// Its stripe (the ground truth of that frame).
SyntheticStripe stripeBenchStripe(int width, int height);

// The measured options: the defaults (Auto direction, sigma_px 2) with the given method.
StripeOptions stripeBenchOptions(StripeMethod method = StripeMethod::Steger);

// The memory-bound limit: a plain per-row maximum over every pixel of a CV_8UC1 image; returns
// the sum of the row maxima (so the work cannot be optimised away).
std::uint64_t rowMaxLimitPass(const cv::Mat& image);

// Times each of extractStripe (Steger), the full-frame reference and the row-max limit with
// std::chrono over repeated runs for about `seconds_each` each, single-threaded
// (cv::setNumThreads(1) while measuring, restored after). Throws std::invalid_argument when
// width or height < 64 or seconds_each <= 0.
StripeBenchResult measureStripeSpeed(int width = 2048, int height = 1536,
                                     double seconds_each = 1.0);

}  // namespace stria
