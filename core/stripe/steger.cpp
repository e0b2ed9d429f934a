#include "core/stripe/steger.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace stria::stripe_internal {
namespace {

constexpr int kMaxTaps = 61;  // sigma <= 10 (StripeOptions::check): 2 * 30 + 1
constexpr int kMaxCols = 72;  // taps + 2 spare columns, padded to 8, + an 8-column zero tail

// The window filtered down its columns with the v kernels of one phase: column x holds
// sum_r I(v0 + r, u0 + x) * g_k(r) for k = 0, 1, 2, where u0 = i0 - R - 1. The spare column on
// each side lets evaluations at i0 - 1 .. i0 + 1 (any u phase) reuse it.
struct ColumnSums {
  int i0 = 0, j = 0, kv = -1;
  int width = 0;
  alignas(32) float c[3][kMaxCols];
};

// Element-wise loop over the columns (vectorises; no float reductions).
template <typename P>
void accumulateColumns(const P* const* rows, int nrows, const StegerKernels& k, ColumnSums& cs) {
  const float* wv0 = k.kernel(0, cs.kv);
  const float* wv1 = k.kernel(1, cs.kv);
  const float* wv2 = k.kernel(2, cs.kv);
  float* c0 = cs.c[0];
  float* c1 = cs.c[1];
  float* c2 = cs.c[2];
  const int w = cs.width;
  for (int x = 0; x < w + 8; ++x) c0[x] = c1[x] = c2[x] = 0;  // + the zero tail fromColumns reads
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
}

template <typename T>
void buildColumns(const cv::Mat& image, int i0, int j, int kv, const StegerKernels& k,
                  ColumnSums& cs) {
  const int r = k.radius(), nrows = 2 * r + 1;
  cs.i0 = i0;
  cs.j = j;
  cs.kv = kv;
  cs.width = (nrows + 2 + 7) / 8 * 8;
  const int u0 = i0 - r - 1, v0 = j - r;
  if (u0 >= 0 && v0 >= 0 && u0 + cs.width <= image.cols && v0 + nrows <= image.rows) {
    const T* rows[kMaxTaps];
    for (int y = 0; y < nrows; ++y) rows[y] = image.ptr<T>(v0 + y) + u0;
    accumulateColumns(rows, nrows, k, cs);
    return;
  }
  // Near the border: a replicated copy.
  alignas(32) float buf[kMaxTaps * kMaxCols];
  const float* rows[kMaxTaps];
  for (int y = 0; y < nrows; ++y) {
    const T* src = image.ptr<T>(std::clamp(v0 + y, 0, image.rows - 1));
    float* dst = buf + y * cs.width;
    for (int x = 0; x < cs.width; ++x) dst[x] = src[std::clamp(u0 + x, 0, image.cols - 1)];
    rows[y] = dst;
  }
  accumulateColumns(rows, nrows, k, cs);
}

// The 6 values at column i (|i - i0| <= 1), u phase ku: short dot products across, over the
// zero-padded kernel width (the column sums are zero past cs.width).
Derivatives fromColumns(const ColumnSums& cs, int i, int ku, const StegerKernels& k) {
  const int w = k.width(), off = i - cs.i0 + 1;
  const float* wu0 = k.kernel(0, ku);
  const float* wu1 = k.kernel(1, ku);
  const float* wu2 = k.kernel(2, ku);
  const float* c0 = cs.c[0] + off;
  const float* c1 = cs.c[1] + off;
  const float* c2 = cs.c[2] + off;
#if defined(__SSE2__)
  __m128 f = _mm_setzero_ps(), fu = f, fuu = f, fv = f, fuv = f, fvv = f;
  for (int x = 0; x < w; x += 4) {
    const __m128 a0 = _mm_loadu_ps(c0 + x), a1 = _mm_loadu_ps(c1 + x), a2 = _mm_loadu_ps(c2 + x);
    const __m128 k0 = _mm_load_ps(wu0 + x), k1 = _mm_load_ps(wu1 + x), k2 = _mm_load_ps(wu2 + x);
    f = _mm_add_ps(f, _mm_mul_ps(a0, k0));
    fu = _mm_add_ps(fu, _mm_mul_ps(a0, k1));
    fuu = _mm_add_ps(fuu, _mm_mul_ps(a0, k2));
    fv = _mm_add_ps(fv, _mm_mul_ps(a1, k0));
    fuv = _mm_add_ps(fuv, _mm_mul_ps(a1, k1));
    fvv = _mm_add_ps(fvv, _mm_mul_ps(a2, k0));
  }
  auto hsum = [](__m128 v) {
    alignas(16) float t[4];
    _mm_store_ps(t, v);
    return (t[0] + t[1]) + (t[2] + t[3]);
  };
  return {hsum(f), hsum(fu), hsum(fv), hsum(fuu), hsum(fuv), hsum(fvv)};
#else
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
#endif
}

int roundToInt(double x) { return static_cast<int>(std::floor(x + 0.5)); }

int phaseOf(double frac) {
  constexpr int kP = StegerKernels::kPhases;
  return std::clamp(roundToInt((frac + 0.5) * kP), 0, kP);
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
    // Moments on the truncated, sampled kernels: sum g0 = 1; g1 differentiates ramps exactly;
    // g2 kills constants and ramps and gives 2 on x^2. g1's sum is left as sampled (~1e-4):
    // forcing it to 0 by subtracting a multiple of g0 would respond to the stripe itself and
    // shift the zero crossing by ~0.01 px, while the sampled sum costs < 1e-3 px per 10 DN of
    // background. (g2 only scales the Newton step, never its fixed point.)
    auto sum = [&](const std::vector<double>& v, int power) {
      double s = 0;
      for (int j = 0; j < n; ++j) s += v[j] * std::pow(x[j], power);
      return s;
    };
    const double s0 = sum(g0, 0);
    for (int j = 0; j < n; ++j) g0[j] /= s0;
    const double b2 = sum(g2, 0);
    for (int j = 0; j < n; ++j) g2[j] -= b2 * g0[j];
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
  ColumnSums cs;
  buildColumns<T>(image, i, j, kv, k, cs);
  return fromColumns(cs, i, ku, k);
}

Ridge ridgeOf(const Derivatives& d) {
  const double a = d.fuu, b = d.fuv, c = d.fvv;
  Ridge out;
  out.lambda = 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + b * b);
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
  constexpr double kP = StegerKernels::kPhases;
  constexpr double kConverged = 0.15;
  ColumnSums cs;
  double eu = u0, ev = v0;  // evaluation point
  for (int it = 0; it < 4; ++it) {
    // Evaluate at the point rounded to 1/kPhases px; the Taylor step from there is exact to
    // O(step^3 / sigma^2): a step of < 0.15 px leaves < 5e-4 px.
    const int i = roundToInt(eu), j = roundToInt(ev);
    const int ku = phaseOf(eu - i), kv = phaseOf(ev - j);
    if (cs.j != j || cs.kv != kv || std::abs(i - cs.i0) > 1)
      buildColumns<T>(image, i, j, kv, k, cs);
    const Derivatives d = fromColumns(cs, i, ku, k);
    const Ridge r = ridgeOf(d);
    if (!(r.lambda < 0)) return false;
    const double t = -(d.fu * r.nu + d.fv * r.nv) / r.lambda;
    const double qu = i + ku / kP - 0.5, qv = j + kv / kP - 0.5;
    out.u = qu + t * r.nu;
    out.v = qv + t * r.nv;
    out.ridge = r;
    const double du = out.u - u0, dv = out.v - v0;
    if (du * du + dv * dv > 2.5 * 2.5) return false;
    if (std::abs(t) < kConverged) break;
    // Next evaluation: where the ridge's tangent meets the starting row, so the column sums
    // (which depend on the row and its phase only) are reused; the final Taylor step along the
    // normal is as short either way. Stripes within ~70 deg of the scan line only.
    if (std::abs(r.nu) >= 0.3) {
      eu = out.u - (v0 - out.v) * r.nv / r.nu;
      ev = v0;
    } else {
      eu = out.u;
      ev = out.v;
    }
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
