#pragma once
// Sub-pixel centre line of a laser stripe in a mono image (CV_8UC1 or CV_16UC1).
//
// One centre (at most) per scan line: with ScanDirection::Rows every image row is searched for the
// stripe (so the stripe should run roughly vertically), with Cols every column (done as rows of
// a transposed copy, which costs one cv::transpose). Per line:
//  1. candidates: runs of pixels >= ceil(line mean + min_peak) inside the ROI and mask (one SIMD
//     pass; the mean is over the line's allowed pixels; gaps <= 2 px merged; runs longer than
//     4 * max_width_px + 4 dropped; at most 32 per line);
//  2. each run is measured on the raw line: local background and noise (mean / std of two 4-px
//     flanks beyond the run), peak (raw maximum, DN), contrast = peak - background, and width =
//     FWHM of the background-subtracted profile along the scan line (px, linear interpolation of
//     the half-maximum crossings). Runs with contrast < min_peak or width outside
//     [min_width_px, max_width_px] are dropped;
//  3. selection: the candidate with the highest contrast * quality wins, where
//     quality = contrast / max(noise, 1 DN) (a peak-to-noise ratio). With track_continuity, the
//     candidate nearest (along the line) to the previous accepted centre wins if it is within
//     max_jump_px, else the rule above. The losers (and any winner whose centre fails, when the
//     next one is tried) are counted in rejected_candidates;
//  4. the winner's sub-pixel centre:
//     - Steger: derivatives of the Gaussian-smoothed image (sigma = sigma_px) computed only in a
//       (2*ceil(3 sigma)+1)^2 window around the candidate; normal n = eigenvector of the Hessian's
//       most negative eigenvalue; centre = p + t n with t = -(n.g)/(n^T H n) (2nd-order Taylor),
//       starting at the vertex of the parabola through the raw peak and its neighbours and
//       re-evaluated (Newton, the next point on the scan line) until |t| < 0.15 px, which leaves
//       < 5e-4 px of Taylor error. The centre lies on the ridge, so for a tilted stripe it moves
//       off the scan line along the normal (v is not an integer).
//     - Gravity: intensity centroid along the scan line of (I - L), L = background + 5% of the
//       contrast, over the pixels within 1.5 FWHM of the peak that exceed L (v stays on the row).
//       The 5% level cuts the noisy tails (RMS 0.03 -> 0.02 px on the tests' stripes).
//  5. border rule: a centre closer to the image border along the scan line than its measurement
//     window (Steger: ceil(3 sigma) px; gravity: ceil(1.5 FWHM) + 1 px) would be biased by the
//     replicated border pixels, so it is dropped and counted in border_rejected; its line gets
//     no centre (a rival candidate would be a reflection).
// Measurements may read pixels outside the ROI / mask (inside the image); the ROI and mask only
// restrict where a peak may be found. Pixels are (u, v), origin at the centre of the top-left
// pixel. Accuracy and speed: see tests/stripe/stripe_accuracy_test.cpp and
// tests/bench/stripe_bench.cpp.
#include <opencv2/core.hpp>

#include <vector>

namespace stria {

enum class StripeMethod { Steger, Gravity };

// Rows: one centre per image row (stripe roughly vertical). Cols: one per column (roughly
// horizontal). Auto: estimateStripeDirection() picks the one that crosses the stripe more steeply.
enum class ScanDirection { Rows, Cols, Auto };

struct StripeOptions {
  StripeMethod method = StripeMethod::Steger;
  ScanDirection direction = ScanDirection::Auto;
  double sigma_px = 2.0;  // expected stripe profile sigma; the Steger smoothing sigma
  double min_peak = 30;   // DN above local background, in the image's own DN
  // ... and at least this many noise sigmas of the image (estimateImageNoise over the ROI and
  // mask), so a 12-bit or high-gain image's noise peaks never pass for a stripe; 0: min_peak only.
  double min_peak_sigmas = 6;
  double min_width_px = 1.0;  // FWHM limits along the scan line
  double max_width_px = 20.0;
  cv::Rect roi;                   // empty = whole image
  cv::Mat mask;                   // empty, or CV_8UC1 of the image size; nonzero = allowed
  bool track_continuity = false;  // prefer the candidate nearest the previous line's centre
  double max_jump_px = 5.0;       // ... if it is within this distance along the line

  // Throws std::invalid_argument naming the offending parameter.
  void check() const;
};

struct StripePoint {
  double u = 0, v = 0;  // sub-pixel centre, px
  double width = 0;     // FWHM along the scan line, px
  double peak = 0;      // raw maximum of the profile, DN
  double quality = 0;   // (peak - background) / max(noise, 1 DN)
};

struct StripeResult {
  std::vector<StripePoint> points;  // at most one per scan line, in line order
  int rejected_candidates = 0;      // valid candidates that lost the per-line selection
  int border_rejected = 0;          // winners dropped because they lie at the image border
  ScanDirection direction_used = ScanDirection::Rows;
  double noise_dn = 0;       // the image's noise estimate (0 when min_peak_sigmas is 0)
  double min_peak_used = 0;  // max(min_peak, min_peak_sigmas * noise_dn)
};

// Throws std::invalid_argument on a bad image (empty, not CV_8UC1/CV_16UC1) or options.
StripeResult extractStripe(const cv::Mat& image, const StripeOptions& options);

// The scan direction for `image`: the Hessian normal is sampled at the brightest pixel of (up to
// 64 of) every 4th row of the ROI whose maximum is >= min_peak above the median row mean,
// weighted by the ridge strength; Rows when the normals are mostly horizontal (stripe mostly
// vertical), Cols otherwise; Rows when nothing is found. Ignores options.direction.
ScanDirection estimateStripeDirection(const cv::Mat& image, const StripeOptions& options);

}  // namespace stria
