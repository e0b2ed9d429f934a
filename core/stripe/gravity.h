#pragma once
// Internal: grey-gravity centre (background-subtracted intensity centroid) along a scan line.
#include "core/stripe/candidates.h"

namespace stria::stripe_internal {

// Centroid of max(0, I - L) over line pixels within window_fwhm * FWHM of the peak, where
// L = background + threshold_fraction * contrast. False when the weights sum to zero.
template <typename T>
bool gravityCentre(const T* line, int n, const Profile& p, double window_fwhm,
                   double threshold_fraction, double& centre);

}  // namespace stria::stripe_internal
