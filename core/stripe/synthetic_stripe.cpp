#include "core/stripe/synthetic_stripe.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stria {
namespace {

double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
double phi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); }
// Antiderivative of Phi.
double Psi(double z) { return z * Phi(z) + phi(z); }

// Mean of exp(-(d + nu x + nv y)^2 / (2 s^2)) over the unit pixel (x, y in [-1/2, 1/2]): the
// offset nu x + nv y is the sum of two uniform variables of widths |nu| and |nv|, so the mean is
// the profile convolved with two boxes, in closed form with Phi and its antiderivative Psi.
double pixelMean(double d, double nu, double nv, double s) {
  double w = std::abs(nu), h = std::abs(nv);
  if (w < h) std::swap(w, h);
  const double k = s * std::sqrt(2.0 * M_PI);
  if (h < 1e-4)  // one box only (axis-aligned); the second box changes < 1e-8 relative
    return k / w * (Phi((d + w / 2) / s) - Phi((d - w / 2) / s));
  const double a = (w + h) / 2, b = (w - h) / 2;
  return k * s / (w * h) *
         (Psi((d + a) / s) - Psi((d + b) / s) - Psi((d - b) / s) + Psi((d - a) / s));
}

// Signed distance and unit normal at (u, v).
void distanceAndNormal(const SyntheticStripe& st, double u, double v, double& d, double& nu,
                       double& nv) {
  if (st.shape == SyntheticStripe::Shape::Line) {
    nu = std::cos(st.angle_rad);
    nv = -std::sin(st.angle_rad);
    d = nu * (u - st.u0) + nv * (v - st.v0);
  } else {
    const double du = u - st.cu, dv = v - st.cv, r = std::hypot(du, dv);
    nu = r > 0 ? du / r : 1.0;
    nv = r > 0 ? dv / r : 0.0;
    d = r - st.radius;
  }
}

}  // namespace

double stripeSignedDistance(const SyntheticStripe& stripe, double u, double v) {
  double d, nu, nv;
  distanceAndNormal(stripe, u, v, d, nu, nv);
  return d;
}

cv::Mat renderSyntheticStripes(const std::vector<SyntheticStripe>& stripes,
                               const SyntheticImageOptions& options) {
  if (options.size.width <= 0 || options.size.height <= 0)
    throw std::invalid_argument("renderSyntheticStripes: size must be positive");
  if (options.type != CV_8UC1 && options.type != CV_16UC1)
    throw std::invalid_argument("renderSyntheticStripes: type must be CV_8UC1 or CV_16UC1");
  cv::Mat acc(options.size, CV_64F, cv::Scalar(options.background));
  for (const auto& st : stripes) {
    if (!(st.sigma_px > 0)) throw std::invalid_argument("renderSyntheticStripes: sigma_px <= 0");
    const double reach = 8 * st.sigma_px + 2;
    for (int v = 0; v < acc.rows; ++v) {
      double* row = acc.ptr<double>(v);
      for (int u = 0; u < acc.cols; ++u) {
        double d, nu, nv;
        distanceAndNormal(st, u, v, d, nu, nv);
        // The circle is locally linear over a pixel (error O(1 / radius)).
        if (std::abs(d) < reach) row[u] += st.peak * pixelMean(d, nu, nv, st.sigma_px);
      }
    }
  }
  if (options.noise_sigma > 0) {
    cv::Mat noise(options.size, CV_64F);
    cv::RNG rng(options.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, options.noise_sigma);
    acc += noise;
  }
  cv::Mat out;
  acc.convertTo(out, options.type);  // rounds to nearest and saturates
  return out;
}

}  // namespace stria
