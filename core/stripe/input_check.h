#pragma once
// Internal: validation shared by the stripe entry points.
#include <opencv2/core.hpp>

#include "core/stripe/stripe.h"

namespace stria::stripe_internal {

// Checks options (StripeOptions::check) and their fit to the image; returns the ROI to search
// (the whole image when options.roi is empty). `where` names the caller in messages.
cv::Rect checkStripeInput(const cv::Mat& image, const StripeOptions& options, const char* where);

}  // namespace stria::stripe_internal
