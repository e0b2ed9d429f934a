#pragma once
// Scan auto exposure: expose laser frames for the surface being scanned. A dark surface returns
// a stripe barely above its background at a fixed exposure, and the stripe-centre noise (and so
// the depth noise) grows as the stripe dims; a bright one may clip. The loop takes test frames,
// measures the stripe's raw peaks and scales the exposure so their upper end sits at a target
// fraction of full scale.
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/stripe/stripe.h"

namespace stria {

struct StripeExposureOptions {
  double target_fraction = 0.8;  // of full scale, for the `percentile` stripe peak
  double percentile = 0.95;      // of the per-line raw stripe peaks over all test frames
  double tolerance = 0.05;       // relative: stop when the peak is this close to the target
  int max_rounds = 5;            // test-frame rounds (the last measurement is kept)
  double min_factor = 0.02, max_factor = 4.0;  // bounds on the exposure factor
  double full_scale_dn = 0;                    // 0: from the image depth (255 or 65535)
  double min_peak = 10;  // DN above the line mean to count as a stripe when probing
  void check() const;    // throws std::invalid_argument naming the parameter
};

struct StripeExposureResult {
  double factor = 1;       // the exposure factor to scan with
  double peak_dn = 0;      // the percentile peak measured at `factor` (0 when none found)
  int rounds = 0;          // test-frame rounds taken
  bool converged = false;  // the peak reached the target within the tolerance
  std::string note;        // why it did not converge (empty when it did)
};

// "scan exposure factor F", plus the note when the loop did not converge (progress messages).
std::string describe(const StripeExposureResult& result);

// The percentile raw stripe peak (DN) over `frames`, and how many stripe points it rests on
// (0: no stripe found). `saturated` is set when that peak is at full scale.
struct StripePeakLevel {
  double peak_dn = 0;
  size_t points = 0;
  bool saturated = false;
};
StripePeakLevel measureStripePeak(const std::vector<cv::Mat>& frames,
                                  const StripeExposureOptions& options);

// Where a sweep from `from` to `to` takes its test frames: 5 voltages at the centres of 5 equal
// parts, so a stripe crossing only part of the field is still seen.
std::vector<double> exposureTestVoltages(double from, double to);

// `grab(factor)` returns laser-on test frames taken at exposure factor `factor`. Starts at
// `start_factor`; halves it while the stripe clips, doubles it while no stripe is found, and
// otherwise scales it by target / measured peak.
StripeExposureResult chooseStripeExposure(double start_factor,
                                          const std::function<std::vector<cv::Mat>(double)>& grab,
                                          const StripeExposureOptions& options = {});

}  // namespace stria
