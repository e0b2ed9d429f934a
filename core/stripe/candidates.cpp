#include "core/stripe/candidates.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace stria::stripe_internal {
namespace {

constexpr int kMaxGap = 2;  // noise may split a stripe's run near the threshold

// Max and sum of a line. The generic loop vectorises for uint16; uint8 uses SSE2 explicitly
// (pmaxub + psadbw), which is the memory-bound part of the whole extractor.
template <typename T>
void lineMaxSumImpl(const T* p, int n, unsigned& mx, std::uint64_t& sum) {
  unsigned m = 0;
  std::uint64_t s = 0;
  for (int i = 0; i < n; ++i) {
    m = std::max<unsigned>(m, p[i]);
    s += p[i];
  }
  mx = m;
  sum = s;
}

#if defined(__SSE2__)
template <>
void lineMaxSumImpl<std::uint8_t>(const std::uint8_t* p, int n, unsigned& mx, std::uint64_t& sum) {
  const __m128i zero = _mm_setzero_si128();
  __m128i vmax = zero, vsum = zero;
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i));
    vmax = _mm_max_epu8(vmax, x);
    vsum = _mm_add_epi64(vsum, _mm_sad_epu8(x, zero));
  }
  alignas(16) std::uint8_t m[16];
  alignas(16) std::uint64_t s[2];
  _mm_store_si128(reinterpret_cast<__m128i*>(m), vmax);
  _mm_store_si128(reinterpret_cast<__m128i*>(s), vsum);
  unsigned mm = *std::max_element(m, m + 16);
  std::uint64_t ss = s[0] + s[1];
  for (; i < n; ++i) {
    mm = std::max<unsigned>(mm, p[i]);
    ss += p[i];
  }
  mx = mm;
  sum = ss;
}
#endif

// Collects above-threshold positions (in increasing order) into runs.
template <typename T>
class RunBuilder {
 public:
  RunBuilder(const T* line, int max_run, int max_runs, std::vector<Run>& runs)
      : line_(line), max_run_(max_run), max_runs_(max_runs), runs_(runs) {}
  void add(int pos) {
    if (open_ && pos - last_ <= kMaxGap + 1) {
      last_ = pos;
      return;
    }
    close();
    open_ = true;
    begin_ = last_ = pos;
  }
  void close() {
    if (!open_) return;
    open_ = false;
    const int end = last_ + 1;
    if (end - begin_ > max_run_ || static_cast<int>(runs_.size()) >= max_runs_) return;
    Run r;
    r.begin = begin_;
    r.end = end;
    r.peak_pos = static_cast<int>(std::max_element(line_ + begin_, line_ + end) - line_);
    runs_.push_back(r);
  }

 private:
  const T* line_;
  int max_run_, max_runs_;
  std::vector<Run>& runs_;
  bool open_ = false;
  int begin_ = 0, last_ = 0;
};

// Adds the positions of pixels >= thr to rb; with `sum`, also sums the line (one pass).
template <typename T>
void collectRuns(const T* line, int n, unsigned thr, RunBuilder<T>& rb, std::uint64_t* sum) {
  std::uint64_t s = 0;
  for (int i = 0; i < n; ++i) {
    s += line[i];
    if (line[i] >= thr) rb.add(i);
  }
  if (sum) *sum = s;
}

#if defined(__SSE2__)
template <>
void collectRuns<std::uint8_t>(const std::uint8_t* line, int n, unsigned thr,
                               RunBuilder<std::uint8_t>& rb, std::uint64_t* sum) {
  const __m128i vt = _mm_set1_epi8(static_cast<char>(thr)), zero = _mm_setzero_si128();
  __m128i vsum = zero;
  // x >= thr  <=>  max(x, thr) == x (unsigned)
  auto ge = [&](__m128i x) { return _mm_cmpeq_epi8(_mm_max_epu8(x, vt), x); };
  auto load = [&](int i) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(line + i)); };
  int i = 0;
  for (; i + 64 <= n; i += 64) {  // 64 px per step: one branch for the common "nothing here"
    const __m128i x0 = load(i), x1 = load(i + 16), x2 = load(i + 32), x3 = load(i + 48);
    if (sum)
      vsum = _mm_add_epi64(
          vsum, _mm_add_epi64(_mm_add_epi64(_mm_sad_epu8(x0, zero), _mm_sad_epu8(x1, zero)),
                              _mm_add_epi64(_mm_sad_epu8(x2, zero), _mm_sad_epu8(x3, zero))));
    const __m128i g0 = ge(x0), g1 = ge(x1), g2 = ge(x2), g3 = ge(x3);
    if (!_mm_movemask_epi8(_mm_or_si128(_mm_or_si128(g0, g1), _mm_or_si128(g2, g3)))) continue;
    std::uint64_t m =
        static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(g0))) |
        static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(g1))) << 16 |
        static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(g2))) << 32 |
        static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(g3))) << 48;
    while (m) {
      rb.add(i + __builtin_ctzll(m));
      m &= m - 1;
    }
  }
  alignas(16) std::uint64_t lanes[2];
  _mm_store_si128(reinterpret_cast<__m128i*>(lanes), vsum);
  std::uint64_t s = lanes[0] + lanes[1];
  for (; i < n; ++i) {
    s += line[i];
    if (line[i] >= thr) rb.add(i);
  }
  if (sum) *sum = s;
}
#endif

}  // namespace

template <typename T>
void lineMaxSum(const T* line, int n, unsigned& max, std::uint64_t& sum) {
  lineMaxSumImpl(line, n, max, sum);
}

template <typename T>
void findRuns(const T* line, int n, int mean_count, double min_peak, int max_run, int max_runs,
              unsigned& threshold_hint, std::vector<Run>& runs) {
  runs.clear();
  if (n <= 0 || mean_count <= 0) return;
  constexpr unsigned kTop = std::numeric_limits<T>::max();
  // One pass: compare against the hint while summing; the real threshold needs the sum.
  const unsigned tried = std::clamp(threshold_hint, 1u, kTop);
  std::uint64_t sum = 0;
  {
    RunBuilder<T> rb(line, max_run, max_runs, runs);
    collectRuns(line, n, tried, rb, &sum);
    rb.close();
  }
  const double thr = std::max(1.0, std::ceil(static_cast<double>(sum) / mean_count + min_peak));
  threshold_hint = thr > kTop ? kTop : static_cast<unsigned>(thr);
  if (thr > kTop) {
    runs.clear();
  } else if (threshold_hint != tried) {  // the hint was wrong: redo (the line is in L1 now)
    runs.clear();
    RunBuilder<T> rb(line, max_run, max_runs, runs);
    collectRuns(line, n, threshold_hint, rb, nullptr);
    rb.close();
  }
}

double Profile::quality() const { return contrast / std::max(noise, 1.0); }

template <typename T>
Profile measureProfile(const T* line, int n, const Run& run) {
  Profile p;
  const int c = run.peak_pos;
  p.peak_pos = c;
  // Background flanks well beyond the run: the run is cut at ~min_peak above background, so twice
  // its half-length is past the stripe's tails for any contrast of interest.
  const int half_run = std::max(c - run.begin, run.end - 1 - c) + 1;
  const int d = 2 * half_run + 2;
  constexpr int kFlank = 4;
  double s = 0, s2 = 0;
  int cnt = 0;
  auto take = [&](int i) {
    if (i < 0 || i >= n) return;
    const double x = line[i];
    s += x;
    s2 += x * x;
    ++cnt;
  };
  for (int i = c - d - kFlank + 1; i <= c - d; ++i) take(i);
  for (int i = c + d; i < c + d + kFlank; ++i) take(i);
  if (cnt >= 2) {
    p.background = s / cnt;
    p.noise = std::sqrt(std::max(0.0, (s2 - s * p.background) / (cnt - 1)));
  } else {  // the stripe fills the line: fall back to the darkest pixel around it
    const int a = std::max(0, c - d), b = std::min(n, c + d + 1);
    p.background = *std::min_element(line + a, line + b);
    p.noise = 0;
  }
  p.peak = line[c];
  p.contrast = p.peak - p.background;
  p.vertex = c;
  if (c > 0 && c + 1 < n) {
    const double l = line[c - 1], r = line[c + 1], curv = l - 2 * p.peak + r;
    if (curv < 0) p.vertex += std::clamp(0.5 * (l - r) / curv, -0.5, 0.5);
  }
  const double half = p.background + 0.5 * p.contrast;
  int i = c;
  while (i > 0 && line[i - 1] > half) --i;
  p.left = i > 0 ? (i - 1) + (half - line[i - 1]) / (double(line[i]) - line[i - 1]) : -0.5;
  i = c;
  while (i + 1 < n && line[i + 1] > half) ++i;
  p.right = i + 1 < n ? i + (line[i] - half) / (double(line[i]) - line[i + 1]) : n - 0.5;
  return p;
}

template <typename T>
int applyMask(const T* line, const std::uint8_t* mask, int n, T* out) {
  int count = 0;
  for (int i = 0; i < n; ++i) {
    out[i] = mask[i] ? line[i] : T(0);
    count += mask[i] != 0;
  }
  return count;
}

#define STRIA_STRIPE_INSTANTIATE(T)                                                              \
  template void lineMaxSum<T>(const T*, int, unsigned&, std::uint64_t&);                         \
  template void findRuns<T>(const T*, int, int, double, int, int, unsigned&, std::vector<Run>&); \
  template Profile measureProfile<T>(const T*, int, const Run&);                                 \
  template int applyMask<T>(const T*, const std::uint8_t*, int, T*);
STRIA_STRIPE_INSTANTIATE(std::uint8_t)
STRIA_STRIPE_INSTANTIATE(std::uint16_t)
#undef STRIA_STRIPE_INSTANTIATE

}  // namespace stria::stripe_internal
