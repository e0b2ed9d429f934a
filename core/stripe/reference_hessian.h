#pragma once
// The straightforward full-frame Steger, kept as the speed (and sanity) reference the fast
// extractor must beat: cv::GaussianBlur (sigma_px) and cv::Sobel first and second derivatives
// (3x3) over the whole frame in float, then per scan line the pixel of strongest ridge response
// (most negative Hessian eigenvalue) and Steger's Taylor step from it. Not used by
// extractStripe(). Honours roi, mask, min_peak (line max - line mean) and direction; no width
// limits or candidate selection. Points carry width 0, peak = raw DN at the ridge pixel and
// quality = -eigenvalue. Runs single-threaded only if the caller sets cv::setNumThreads(1).
#include <opencv2/core.hpp>

#include "core/stripe/stripe.h"

namespace stria {

StripeResult extractStripeReferenceHessian(const cv::Mat& image, const StripeOptions& options);

}  // namespace stria
