#include "core/stripe/stripe_exposure.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stria {

void StripeExposureOptions::check() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("stripe exposure: ") + what);
  };
  require(target_fraction > 0 && target_fraction <= 1, "target_fraction must be in (0, 1]");
  require(percentile > 0 && percentile <= 1, "percentile must be in (0, 1]");
  require(tolerance > 0 && tolerance < 1, "tolerance must be in (0, 1)");
  require(max_rounds >= 1, "max_rounds must be >= 1");
  require(min_factor > 0 && max_factor >= min_factor, "need 0 < min_factor <= max_factor");
  require(full_scale_dn >= 0, "full_scale_dn must be >= 0");
  require(min_peak > 0, "min_peak must be > 0");
}

namespace {
// The options' full scale, or the one of the frames' depth.
double fullScale(const StripeExposureOptions& o, const std::vector<cv::Mat>& frames) {
  if (o.full_scale_dn > 0 || frames.empty()) return o.full_scale_dn;
  return frames.front().depth() == CV_8U ? 255.0 : 65535.0;
}
}  // namespace

std::string describe(const StripeExposureResult& r) {
  return "scan exposure factor " + std::to_string(r.factor) +
         (r.converged ? std::string() : " (auto exposure: " + r.note + ")");
}

StripePeakLevel measureStripePeak(const std::vector<cv::Mat>& frames,
                                  const StripeExposureOptions& o) {
  o.check();
  StripeOptions so;
  so.min_peak = o.min_peak;
  std::vector<double> peaks;
  for (const cv::Mat& f : frames)
    for (const StripePoint& p : extractStripe(f, so).points) peaks.push_back(p.peak);
  StripePeakLevel level;
  level.points = peaks.size();
  if (peaks.empty()) return level;
  const size_t k = std::min(peaks.size() - 1,
                            static_cast<size_t>(std::floor(o.percentile * (peaks.size() - 1))));
  std::nth_element(peaks.begin(), peaks.begin() + static_cast<long>(k), peaks.end());
  level.peak_dn = peaks[k];
  level.saturated = level.peak_dn >= fullScale(o, frames) - 0.5;
  return level;
}

std::vector<double> exposureTestVoltages(double from, double to) {
  constexpr int kTestFrames = 5;
  std::vector<double> u;
  for (int k = 0; k < kTestFrames; ++k) u.push_back(from + (to - from) * (k + 0.5) / kTestFrames);
  return u;
}

StripeExposureResult chooseStripeExposure(double start_factor,
                                          const std::function<std::vector<cv::Mat>(double)>& grab,
                                          const StripeExposureOptions& o) {
  o.check();
  if (!(start_factor > 0)) throw std::invalid_argument("stripe exposure: start factor must be > 0");
  StripeExposureResult r;
  const double start = std::clamp(start_factor, o.min_factor, o.max_factor);
  r.factor = start;
  double factor = start;
  bool measured = false;      // a factor with an unclipped stripe has been seen
  bool last_clipped = false;  // the last round's stripe clipped
  double below_clip = start;  // when everything clipped: the last halved factor
  for (int round = 0; round < o.max_rounds; ++round) {
    const std::vector<cv::Mat> frames = grab(factor);
    r.rounds = round + 1;
    const StripePeakLevel level = measureStripePeak(frames, o);
    last_clipped = level.points > 0 && level.saturated;
    double next = factor;
    if (level.points == 0) {
      r.note = "no stripe found in the test frames";
      next = factor * 2;
    } else if (level.saturated) {
      r.note = "the stripe clips";
      next = factor * 0.5;
      below_clip = std::clamp(next, o.min_factor, o.max_factor);
    } else {
      measured = true;
      r.factor = factor;
      r.peak_dn = level.peak_dn;
      const double target = o.target_fraction * fullScale(o, frames);
      if (std::abs(level.peak_dn - target) <= o.tolerance * target) {
        r.converged = true;
        r.note.clear();
        return r;
      }
      r.note = "the stripe peak did not reach the target";
      next = factor * std::clamp(target / level.peak_dn, 0.25, 4.0);
    }
    next = std::clamp(next, o.min_factor, o.max_factor);
    if (next == factor) {
      r.note += " (exposure factor at its limit)";
      break;
    }
    factor = next;
  }
  if (!measured) r.factor = last_clipped ? below_clip : start;
  return r;
}

}  // namespace stria
