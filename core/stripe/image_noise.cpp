#include "core/stripe/image_noise.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace stria {
namespace {

constexpr int kRowStep = 8;  // every 8th row: ~1/16 of the pixels, ample for a median

template <typename T>
void collect(const cv::Mat& image, const cv::Mat& mask, const cv::Rect& roi,
             std::vector<std::uint32_t>& hist, std::uint64_t& pairs) {
  for (int v = roi.y + kRowStep / 2; v < roi.y + roi.height; v += kRowStep) {
    const T* row = image.ptr<T>(v);
    const std::uint8_t* m = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(v);
    for (int u = roi.x; u + 1 < roi.x + roi.width; u += 2) {
      if (m && (!m[u] || !m[u + 1])) continue;
      ++hist[static_cast<unsigned>(std::abs(static_cast<int>(row[u + 1]) - row[u]))];
      ++pairs;
    }
  }
}

}  // namespace

double estimateImageNoise(const cv::Mat& image, const cv::Mat& mask, const cv::Rect& roi) {
  std::vector<std::uint32_t> hist(image.depth() == CV_8U ? 256 : 65536, 0);
  std::uint64_t pairs = 0;
  if (image.depth() == CV_8U)
    collect<std::uint8_t>(image, mask, roi, hist, pairs);
  else
    collect<std::uint16_t>(image, mask, roi, hist, pairs);
  if (pairs < 64) return 0;
  // The median absolute difference, interpolated within its bin so small integer spreads
  // (8-bit noise of 1-3 DN) are not rounded to whole DN.
  const double half = 0.5 * static_cast<double>(pairs);
  double below = 0;
  double median = 0;
  for (size_t d = 0; d < hist.size(); ++d) {
    if (below + hist[d] >= half) {
      median = static_cast<double>(d) - 0.5 + (half - below) / std::max<std::uint32_t>(hist[d], 1);
      break;
    }
    below += hist[d];
  }
  return std::max(0.0, median) / (0.6745 * std::sqrt(2.0));
}

}  // namespace stria
