#pragma once
// Internal: the cheap first pass of the stripe extractor. Per scan line, runs of bright pixels
// (candidate stripe crossings) and a profile measurement of each run on the raw line.
#include <cstdint>
#include <vector>

namespace stria::stripe_internal {

// A run of pixels >= threshold on a line: [begin, end), with its brightest pixel.
struct Run {
  int begin = 0, end = 0;
  int peak_pos = 0;
};

// Maximum and sum of line[0, n) (SIMD for uint8).
template <typename T>
void lineMaxSum(const T* line, int n, unsigned& max, std::uint64_t& sum);

// Runs on `line[0, n)` whose pixels are >= ceil(mean + min_peak), mean = sum(line) / mean_count
// (the allowed pixels when the line is masked); gaps of <= 2 px are merged. Runs longer than
// max_run are dropped; at most max_runs are returned; `runs` is cleared first. One pass (SIMD
// for uint8) compares against `threshold_hint` (the previous line's threshold) while summing, and
// is redone only when the line's own threshold differs, so the result never depends on the hint;
// the hint is updated to this line's threshold.
template <typename T>
void findRuns(const T* line, int n, int mean_count, double min_peak, int max_run, int max_runs,
              unsigned& threshold_hint, std::vector<Run>& runs);

// The run measured on the raw line (full image line, `line[0, n)`), see stripe.h step 2.
struct Profile {
  int peak_pos = 0;
  double background = 0, noise = 0, peak = 0, contrast = 0;
  double left = 0, right = 0;  // half-maximum crossings (line coordinates)
  double vertex = 0;           // of the parabola through the peak and its neighbours
  double width() const { return right - left; }
  double quality() const;
};
template <typename T>
Profile measureProfile(const T* line, int n, const Run& run);

// Masked copy: out[i] = mask[i] ? line[i] : 0; returns the number of allowed pixels.
template <typename T>
int applyMask(const T* line, const std::uint8_t* mask, int n, T* out);

}  // namespace stria::stripe_internal
