// Auto scan direction from the Hessian normal at the brightest pixels of sampled rows.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/stripe/candidates.h"
#include "core/stripe/input_check.h"
#include "core/stripe/steger.h"
#include "core/stripe/stripe.h"

namespace stria {
namespace {

using namespace stripe_internal;

constexpr int kRowStep = 4;    // fine enough to meet a horizontal stripe of sigma >= 1.5 px
constexpr int kMaxVotes = 64;  // Hessians evaluated; plenty for a direction decision

template <typename T>
const T* findValue(const T* p, int n, unsigned value) {
  if constexpr (sizeof(T) == 1) {
    return static_cast<const T*>(std::memchr(p, static_cast<int>(value), n));
  } else {
    for (int i = 0; i < n; ++i)
      if (p[i] == value) return p + i;
    return nullptr;
  }
}

template <typename T>
ScanDirection vote(const cv::Mat& img, const cv::Rect& roi, const StripeOptions& o) {
  struct Hit {
    int v;
    unsigned max;
  };
  std::vector<Hit> hits;
  std::vector<T> masked(o.mask.empty() ? 0 : roi.width);
  auto lineOf = [&](int v, int& count) {
    const T* line = img.ptr<T>(v) + roi.x;
    count = roi.width;
    if (!o.mask.empty()) {
      count = applyMask(line, o.mask.ptr<std::uint8_t>(v) + roi.x, roi.width, masked.data());
      line = masked.data();
    }
    return line;
  };
  // Contrast against the typical row (the median row mean), not the row's own mean: a row that
  // runs along a horizontal stripe is bright throughout.
  struct Sample {
    int v;
    unsigned max;
    double mean;
  };
  std::vector<Sample> samples;
  for (int v = roi.y + kRowStep / 2; v < roi.y + roi.height; v += kRowStep) {
    int count = 0;
    const T* line = lineOf(v, count);
    if (count == 0) continue;
    unsigned mx = 0;
    std::uint64_t sum = 0;
    lineMaxSum(line, roi.width, mx, sum);
    samples.push_back({v, mx, static_cast<double>(sum) / count});
  }
  if (samples.empty()) return ScanDirection::Rows;
  std::vector<double> means;
  for (const auto& s : samples) means.push_back(s.mean);
  std::nth_element(means.begin(), means.begin() + means.size() / 2, means.end());
  const double typical = means[means.size() / 2];
  for (const auto& s : samples)
    if (s.max - typical >= o.min_peak) hits.push_back({s.v, s.max});
  const StegerKernels& k = stegerKernels(o.sigma_px);
  const size_t step = (hits.size() + kMaxVotes - 1) / kMaxVotes;
  double su = 0, sv = 0;
  for (size_t h = 0; h < hits.size(); h += step) {
    int count = 0;
    const T* line = lineOf(hits[h].v, count);
    const T* at = findValue(line, roi.width, hits[h].max);
    if (!at) continue;
    const int u = roi.x + static_cast<int>(at - line);
    const Ridge r = ridgeOf(derivativesAt<T>(img, u, hits[h].v, StegerKernels::kPhases / 2,
                                             StegerKernels::kPhases / 2, k));
    if (!(r.lambda < 0)) continue;
    su += -r.lambda * r.nu * r.nu;
    sv += -r.lambda * r.nv * r.nv;
  }
  return su >= sv ? ScanDirection::Rows : ScanDirection::Cols;
}

}  // namespace

ScanDirection estimateStripeDirection(const cv::Mat& image, const StripeOptions& options) {
  const cv::Rect roi = checkStripeInput(image, options, "estimateStripeDirection");
  return image.depth() == CV_8U ? vote<std::uint8_t>(image, roi, options)
                                : vote<std::uint16_t>(image, roi, options);
}

}  // namespace stria
