#include "core/stripe/steger.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

namespace stria::stripe_internal {
namespace {

constexpr int kMaxWidth = 64;  // sigma <= 10 (StripeOptions::check): 2 * 30 + 1 <= 64
constexpr int kMaxRows = 61;

// Separable filtering of a (2R+1) x W window: first down the columns with the v kernels (an
// element-wise loop the compiler vectorises; no float reductions there), then 6 short dot
// products across with the u kernels.
template <typename P>
Derivatives accumulate(const P* const* rows, int nrows, int w, const StegerKernels& k, int ku,
                       int kv) {
  alignas(32) float c0[kMaxWidth] = {}, c1[kMaxWidth] = {}, c2[kMaxWidth] = {};
  const float* wv0 = k.kernel(0, kv);
  const float* wv1 = k.kernel(1, kv);
  const float* wv2 = k.kernel(2, kv);
  for (int r = 0; r < nrows; ++r) {
    const float a = wv0[r], b = wv1[r], c = wv2[r];
    const P* p = rows[r];
    for (int x = 0; x < w; ++x) {
      const float val = static_cast<float>(p[x]);
      c0[x] += a * val;
      c1[x] += b * val;
      c2[x] += c * val;
    }
  }
  const float* wu0 = k.kernel(0, ku);
  const float* wu1 = k.kernel(1, ku);
  const float* wu2 = k.kernel(2, ku);
  float f = 0, fu = 0, fuu = 0, fv = 0, fuv = 0, fvv = 0;
  for (int x = 0; x < w; ++x) {
    f += c0[x] * wu0[x];
    fu += c0[x] * wu1[x];
    fuu += c0[x] * wu2[x];
    fv += c1[x] * wu0[x];
    fuv += c1[x] * wu1[x];
    fvv += c2[x] * wu0[x];
  }
  return {f, fu, fv, fuu, fuv, fvv};
}

}  // namespace

StegerKernels::StegerKernels(double sigma) : sigma_(sigma) {
  radius_ = static_cast<int>(std::ceil(3.0 * sigma));
  const int n = 2 * radius_ + 1;
  width_ = (n + 7) / 8 * 8;
  w_.assign(static_cast<size_t>(kPhases + 1) * 3 * width_, 0.0f);
  const double s2 = sigma * sigma;
  std::vector<double> x(n), g0(n), g1(n), g2(n);
  for (int k = 0; k <= kPhases; ++k) {
    const double f = static_cast<double>(k) / kPhases - 0.5;
    for (int j = 0; j < n; ++j) {
      x[j] = (j - radius_) - f;  // sample offset from the evaluation point
      const double g = std::exp(-x[j] * x[j] / (2 * s2));
      g0[j] = g;
      g1[j] = x[j] / s2 * g;
      g2[j] = (x[j] * x[j] / s2 - 1) / s2 * g;
    }
    // Exact moments on the truncated, sampled kernels: sum g0 = 1; g1 kills constants and
    // differentiates ramps exactly; g2 kills constants and ramps and gives 2 on x^2.
    auto sum = [&](const std::vector<double>& v, int power) {
      double s = 0;
      for (int j = 0; j < n; ++j) s += v[j] * std::pow(x[j], power);
      return s;
    };
    const double s0 = sum(g0, 0);
    for (int j = 0; j < n; ++j) g0[j] /= s0;
    const double b1 = sum(g1, 0), b2 = sum(g2, 0);
    for (int j = 0; j < n; ++j) {
      g1[j] -= b1 * g0[j];
      g2[j] -= b2 * g0[j];
    }
    const double m1 = sum(g1, 1);
    for (int j = 0; j < n; ++j) g1[j] /= m1;
    const double c1 = sum(g2, 1);
    for (int j = 0; j < n; ++j) g2[j] -= c1 * g1[j];
    const double m2 = sum(g2, 2);
    for (int j = 0; j < n; ++j) g2[j] *= 2.0 / m2;
    for (int j = 0; j < n; ++j) {
      w_[(static_cast<size_t>(k) * 3 + 0) * width_ + j] = static_cast<float>(g0[j]);
      w_[(static_cast<size_t>(k) * 3 + 1) * width_ + j] = static_cast<float>(g1[j]);
      w_[(static_cast<size_t>(k) * 3 + 2) * width_ + j] = static_cast<float>(g2[j]);
    }
  }
}

const StegerKernels& stegerKernels(double sigma) {
  // A few sigmas per thread; entries are never moved, so references stay valid until evicted.
  thread_local std::vector<std::unique_ptr<StegerKernels>> cache;
  for (const auto& k : cache)
    if (k->sigma() == sigma) return *k;
  if (cache.size() >= 8) cache.erase(cache.begin());
  cache.push_back(std::make_unique<StegerKernels>(sigma));
  return *cache.back();
}

template <typename T>
Derivatives derivativesAt(const cv::Mat& image, int i, int j, int ku, int kv,
                          const StegerKernels& k) {
  const int r = k.radius(), w = k.width(), nrows = 2 * r + 1;
  const int u0 = i - r, v0 = j - r;
  if (u0 >= 0 && v0 >= 0 && u0 + w <= image.cols && v0 + nrows <= image.rows) {
    const T* rows[kMaxRows];
    for (int y = 0; y < nrows; ++y) rows[y] = image.ptr<T>(v0 + y) + u0;
    return accumulate(rows, nrows, w, k, ku, kv);
  }
  // Near the border: gather a replicated copy.
  alignas(32) float buf[kMaxRows * kMaxWidth];
  const float* rows[kMaxRows];
  for (int y = 0; y < nrows; ++y) {
    const T* src = image.ptr<T>(std::clamp(v0 + y, 0, image.rows - 1));
    float* dst = buf + y * w;
    for (int x = 0; x < w; ++x) dst[x] = src[std::clamp(u0 + x, 0, image.cols - 1)];
    rows[y] = dst;
  }
  return accumulate(rows, nrows, w, k, ku, kv);
}

Ridge ridgeOf(const Derivatives& d) {
  const double a = d.fuu, b = d.fuv, c = d.fvv;
  Ridge out;
  out.lambda = 0.5 * (a + c) - std::hypot(0.5 * (a - c), b);
  // Two forms of the eigenvector of lambda; take the better conditioned one.
  const double eu1 = b, ev1 = out.lambda - a, eu2 = out.lambda - c, ev2 = b;
  const double n1 = eu1 * eu1 + ev1 * ev1, n2 = eu2 * eu2 + ev2 * ev2;
  if (n1 >= n2 && n1 > 0) {
    out.nu = eu1 / std::sqrt(n1);
    out.nv = ev1 / std::sqrt(n1);
  } else if (n2 > 0) {
    out.nu = eu2 / std::sqrt(n2);
    out.nv = ev2 / std::sqrt(n2);
  }
  return out;
}

template <typename T>
bool stegerCentre(const cv::Mat& image, double u0, double v0, const StegerKernels& k,
                  StegerCentre& out) {
  constexpr int kP = StegerKernels::kPhases;
  double u = u0, v = v0;
  for (int it = 0; it < 4; ++it) {
    // Evaluate at the point rounded to 1/kPhases px; the Taylor step from there is exact to
    // O(step^3), and a step of < 0.05 px leaves < 1e-4 px.
    const int i = static_cast<int>(std::lround(u)), j = static_cast<int>(std::lround(v));
    const int ku = std::clamp(static_cast<int>(std::lround((u - i + 0.5) * kP)), 0, kP);
    const int kv = std::clamp(static_cast<int>(std::lround((v - j + 0.5) * kP)), 0, kP);
    const Derivatives d = derivativesAt<T>(image, i, j, ku, kv, k);
    const Ridge r = ridgeOf(d);
    if (!(r.lambda < 0)) return false;
    const double t = -(d.fu * r.nu + d.fv * r.nv) / r.lambda;
    u = i + static_cast<double>(ku) / kP - 0.5 + t * r.nu;
    v = j + static_cast<double>(kv) / kP - 0.5 + t * r.nv;
    if (std::hypot(u - u0, v - v0) > 2.5) return false;
    out.u = u;
    out.v = v;
    out.ridge = r;
    if (std::abs(t) < 0.05) break;
  }
  return true;
}

template Derivatives derivativesAt<std::uint8_t>(const cv::Mat&, int, int, int, int,
                                                 const StegerKernels&);
template Derivatives derivativesAt<std::uint16_t>(const cv::Mat&, int, int, int, int,
                                                  const StegerKernels&);
template bool stegerCentre<std::uint8_t>(const cv::Mat&, double, double, const StegerKernels&,
                                         StegerCentre&);
template bool stegerCentre<std::uint16_t>(const cv::Mat&, double, double, const StegerKernels&,
                                          StegerCentre&);

}  // namespace stria::stripe_internal
