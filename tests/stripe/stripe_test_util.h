#pragma once
// Shared helpers for the stripe tests: render a synthetic stripe and score extracted centres
// against its known curve.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/stripe/stripe.h"
#include "core/stripe/synthetic_stripe.h"

namespace stria::test {

struct CentreStats {
  int n = 0;
  double rms = 0, bias = 0, max_abs = 0;
};

// Error = signed distance of each centre from the true curve, measured along the curve's normal
// (perpendicular to the true line). Centres within `margin` px of the image border are left out
// (there the smoothing window is border-replicated, which a tilted stripe does not continue).
inline CentreStats scoreCentres(const StripeResult& r, const SyntheticStripe& truth, cv::Size size,
                                double margin) {
  CentreStats s;
  double sum = 0, sum2 = 0;
  for (const auto& p : r.points) {
    if (p.u < margin || p.v < margin || p.u > size.width - 1 - margin ||
        p.v > size.height - 1 - margin)
      continue;
    const double e = stripeSignedDistance(truth, p.u, p.v);
    sum += e;
    sum2 += e * e;
    s.max_abs = std::max(s.max_abs, std::abs(e));
    ++s.n;
  }
  if (s.n > 0) {
    s.bias = sum / s.n;
    s.rms = std::sqrt(sum2 / s.n);
  }
  return s;
}

inline SyntheticStripe lineStripe(double u0, double v0, double angle_deg, double sigma,
                                  double peak = 200) {
  SyntheticStripe s;
  s.u0 = u0;
  s.v0 = v0;
  s.angle_rad = angle_deg * M_PI / 180.0;
  s.sigma_px = sigma;
  s.peak = peak;
  return s;
}

inline SyntheticStripe circleStripe(double cu, double cv, double radius, double sigma,
                                    double peak = 200) {
  SyntheticStripe s;
  s.shape = SyntheticStripe::Shape::Circle;
  s.cu = cu;
  s.cv = cv;
  s.radius = radius;
  s.sigma_px = sigma;
  s.peak = peak;
  return s;
}

}  // namespace stria::test
