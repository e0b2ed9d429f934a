// The extractor's driver: per scan line, candidates -> profile checks -> selection -> centre.
#include "core/stripe/stripe.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>

#include "core/stripe/candidates.h"
#include "core/stripe/gravity.h"
#include "core/stripe/image_noise.h"
#include "core/stripe/input_check.h"
#include "core/stripe/steger.h"

namespace stria {
namespace {

using namespace stripe_internal;

constexpr int kMaxRunsPerLine = 32;
// Gravity: centroid window and level (see stripe.h).
constexpr double kGravityWindowFwhm = 1.5;
constexpr double kGravityThreshold = 0.05;

// How close (px) a centre may come to the image border, across the stripe, before its
// measurement window runs off the image and the replicated border pixels bias it (measured on
// rendered scans: 0.03-0.6 px within 6 px of the border, 0.003 px beyond): the Steger smoothing
// radius, or the gravity window. Along the stripe the replicated rows continue it; that biases
// only a tilted stripe, and only in its first two rows (0.04 px), so it is let be.
double borderMargin(const StripeOptions& o, const Profile& p) {
  if (o.method == StripeMethod::Steger) return std::ceil(3.0 * o.sigma_px);
  return std::ceil(kGravityWindowFwhm * p.width()) + 1;
}

struct Candidate {
  Profile profile;
  double score = 0;
};

// Rows of `img` inside `roi`; Cols are run on the transposed image.
template <typename T>
void scanRows(const cv::Mat& img, const cv::Mat& mask, const cv::Rect& roi, const StripeOptions& o,
              StripeResult& res) {
  const StegerKernels* kernels =
      o.method == StripeMethod::Steger ? &stegerKernels(o.sigma_px) : nullptr;
  // A run is cut near min_peak above background, so it can be a few times the FWHM long.
  const int max_run = static_cast<int>(std::ceil(4 * o.max_width_px)) + 4;
  std::vector<Run> runs;
  std::vector<Candidate> cands;
  std::vector<int> order;
  std::vector<T> masked(mask.empty() ? 0 : roi.width);
  unsigned threshold_hint = 0;  // the previous line's run threshold (see findRuns)
  bool have_prev = false;
  double prev = 0;
  for (int v = roi.y; v < roi.y + roi.height; ++v) {
    const T* row = img.ptr<T>(v);
    const T* line = row + roi.x;
    int count = roi.width;
    if (!mask.empty()) {
      count = applyMask(line, mask.ptr<std::uint8_t>(v) + roi.x, roi.width, masked.data());
      line = masked.data();
    }
    findRuns(line, roi.width, count, o.min_peak, max_run, kMaxRunsPerLine, threshold_hint, runs);
    if (runs.empty()) continue;
    cands.clear();
    for (Run r : runs) {
      r.begin += roi.x;
      r.end += roi.x;
      r.peak_pos += roi.x;
      const Profile p = measureProfile(row, img.cols, r);
      if (p.contrast < o.min_peak || p.width() < o.min_width_px || p.width() > o.max_width_px)
        continue;
      cands.push_back({p, p.contrast * p.quality()});
    }
    if (cands.empty()) continue;
    // Preference order: best score first; with tracking, the nearest to the previous centre
    // (if within max_jump_px) goes in front.
    order.resize(cands.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return cands[a].score > cands[b].score; });
    if (o.track_continuity && have_prev) {
      auto dist = [&](int i) { return std::abs(cands[i].profile.peak_pos - prev); };
      const auto nearest = std::min_element(order.begin(), order.end(),
                                            [&](int a, int b) { return dist(a) < dist(b); });
      if (dist(*nearest) <= o.max_jump_px) std::rotate(order.begin(), nearest, nearest + 1);
    }
    bool found = false;
    for (int idx : order) {
      const Profile& p = cands[idx].profile;
      StripePoint pt;
      if (kernels) {
        StegerCentre c;
        if (!stegerCentre<T>(img, p.vertex, v, *kernels, c)) continue;
        pt.u = c.u;
        pt.v = c.v;
      } else {
        double u = 0;
        if (!gravityCentre(row, img.cols, p, kGravityWindowFwhm, kGravityThreshold, u)) continue;
        pt.u = u;
        pt.v = v;
      }
      const double margin = borderMargin(o, p);
      if (pt.u < margin || pt.u > img.cols - 1 - margin) {
        ++res.border_rejected;  // biased: the line gets no centre (a rival would be a reflection)
        found = true;
        break;
      }
      pt.width = p.width();
      pt.peak = p.peak;
      pt.quality = p.quality();
      res.points.push_back(pt);
      have_prev = true;
      prev = pt.u;
      found = true;
      break;
    }
    res.rejected_candidates += static_cast<int>(cands.size()) - (found ? 1 : 0);
  }
}

void scanRowsAnyDepth(const cv::Mat& img, const cv::Mat& mask, const cv::Rect& roi,
                      const StripeOptions& o, StripeResult& res) {
  if (img.depth() == CV_8U)
    scanRows<std::uint8_t>(img, mask, roi, o, res);
  else
    scanRows<std::uint16_t>(img, mask, roi, o, res);
}

}  // namespace

StripeResult extractStripe(const cv::Mat& image, const StripeOptions& requested) {
  const cv::Rect roi = stripe_internal::checkStripeInput(image, requested, "extractStripe");
  StripeResult res;
  // The threshold rises above the image's noise: 30 DN is 10+ sigma in a clean 8-bit image but
  // about 1 sigma in a 12-bit one, where noise peaks would win every line without a stripe.
  StripeOptions options = requested;
  if (options.min_peak_sigmas > 0) {
    res.noise_dn = estimateImageNoise(image, options.mask, roi);
    options.min_peak = std::max(options.min_peak, options.min_peak_sigmas * res.noise_dn);
  }
  res.min_peak_used = options.min_peak;
  res.direction_used = options.direction == ScanDirection::Auto
                           ? estimateStripeDirection(image, options)
                           : options.direction;
  if (res.direction_used == ScanDirection::Rows) {
    scanRowsAnyDepth(image, options.mask, roi, options, res);
    return res;
  }
  // Columns: scan the rows of the transposed image (one code path), then swap back.
  cv::Mat t, tmask;
  cv::transpose(image, t);
  if (!options.mask.empty()) cv::transpose(options.mask, tmask);
  scanRowsAnyDepth(t, tmask, cv::Rect(roi.y, roi.x, roi.height, roi.width), options, res);
  for (auto& p : res.points) std::swap(p.u, p.v);
  return res;
}

}  // namespace stria
