#pragma once
// Synthetic laser-stripe images with known centres, for tests and speed measurements. Each pixel
// integrates the Gaussian profile exactly over its area (analytic, see synthetic_stripe.cpp), then
// noise is added and the result quantised. Not the virtual rig's renderer (core/sim): this only
// draws stripes.
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace stria {

struct SyntheticStripe {
  enum class Shape { Line, Circle };
  Shape shape = Shape::Line;
  // Line through (u0, v0); angle_rad from the v axis (0 = vertical stripe, positive leans the
  // bottom towards +u).
  double u0 = 0, v0 = 0, angle_rad = 0;
  // Circle (arc) of `radius` around (cu, cv).
  double cu = 0, cv = 0, radius = 0;
  double sigma_px = 2.0;  // Gaussian profile across the stripe
  double peak = 200.0;    // amplitude of the continuous profile, DN above background
};

struct SyntheticImageOptions {
  cv::Size size{640, 480};
  int type = CV_8UC1;  // or CV_16UC1
  double background = 10.0;
  double noise_sigma = 2.0;  // additive Gaussian noise, DN
  std::uint64_t seed = 1;
};

cv::Mat renderSyntheticStripes(const std::vector<SyntheticStripe>& stripes,
                               const SyntheticImageOptions& options);

// Signed distance of (u, v) from the stripe's true centre curve, px (along the curve's normal).
double stripeSignedDistance(const SyntheticStripe& stripe, double u, double v);

}  // namespace stria
