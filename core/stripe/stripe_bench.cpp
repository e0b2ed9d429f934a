#include "core/stripe/stripe_bench.h"

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/stripe/reference_hessian.h"
#include "core/stripe/synthetic_stripe.h"

namespace stria {
namespace {

// Runs fn repeatedly for about `seconds` (after one warm-up run); returns runs per second.
template <typename Fn>
double runsPerSecond(Fn&& fn, double seconds) {
  using Clock = std::chrono::steady_clock;
  fn();
  int runs = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  do {
    fn();
    ++runs;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < seconds);
  return runs / elapsed;
}

class SingleThreadScope {
 public:
  SingleThreadScope() : previous_(cv::getNumThreads()) { cv::setNumThreads(1); }
  ~SingleThreadScope() { cv::setNumThreads(previous_); }
  SingleThreadScope(const SingleThreadScope&) = delete;
  SingleThreadScope& operator=(const SingleThreadScope&) = delete;

 private:
  int previous_;
};

}  // namespace

SyntheticStripe stripeBenchStripe(int width, int height) {
  SyntheticStripe s;
  s.u0 = 0.5 * (width - 1);
  s.v0 = 0.5 * (height - 1);
  s.angle_rad = 3.0 * M_PI / 180.0;
  s.sigma_px = 2.0;
  s.peak = 200;
  return s;
}

cv::Mat makeStripeBenchFrame(int width, int height) {
  const SyntheticStripe s = stripeBenchStripe(width, height);
  SyntheticImageOptions o;
  o.size = cv::Size(width, height);
  o.background = 10;
  o.noise_sigma = 2;
  o.seed = 7;
  return renderSyntheticStripes({s}, o);
}

StripeOptions stripeBenchOptions(StripeMethod method) {
  StripeOptions o;
  o.method = method;
  return o;
}

std::uint64_t rowMaxLimitPass(const cv::Mat& image) {
  CV_Assert(image.type() == CV_8UC1);
  std::uint64_t total = 0;
  for (int v = 0; v < image.rows; ++v) {
    const std::uint8_t* p = image.ptr<std::uint8_t>(v);
    std::uint8_t m = 0;
    for (int u = 0; u < image.cols; ++u) m = std::max(m, p[u]);
    total += m;
  }
  return total;
}

StripeBenchResult measureStripeSpeed(int width, int height, double seconds_each) {
  if (width < 64 || height < 64)
    throw std::invalid_argument("measureStripeSpeed: width and height must be >= 64 (got " +
                                std::to_string(width) + " x " + std::to_string(height) + ")");
  if (!(seconds_each > 0))
    throw std::invalid_argument("measureStripeSpeed: seconds_each must be > 0");
  const SingleThreadScope single_thread;
  const cv::Mat frame = makeStripeBenchFrame(width, height);
  const StripeOptions options = stripeBenchOptions(StripeMethod::Steger);
  volatile std::size_t sink = 0;
  StripeBenchResult r;
  r.width = width;
  r.height = height;
  r.fps = runsPerSecond([&] { sink = sink + extractStripe(frame, options).points.size(); },
                        seconds_each);
  r.reference_fps = runsPerSecond(
      [&] { sink = sink + extractStripeReferenceHessian(frame, options).points.size(); },
      seconds_each);
  r.limit_fps = runsPerSecond([&] { sink = sink + rowMaxLimitPass(frame); }, seconds_each);
  r.ratio = r.reference_fps > 0 ? r.fps / r.reference_fps : 0;
  return r;
}

}  // namespace stria
