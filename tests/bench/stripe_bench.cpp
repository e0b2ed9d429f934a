// Laser stripe centre extraction speed on a 2048x1536 Mono8 frame with one near-vertical stripe
// (sigma 2 px), single thread. The frame, options, reference and limit are the ones
// measureStripeSpeed() (`stria bench stripe`) uses. Run: build/release/bin/stripe_bench
//   BM_StripeSteger                 extractStripe, Steger, default options (Auto direction)
//   BM_StripeStegerRows             same, direction fixed to Rows (no Auto estimate)
//   BM_StripeGravity                extractStripe, grey-gravity
//   BM_StripeReferenceFullHessian   cv::GaussianBlur + cv::Sobel over the full frame
//   BM_RowMaxLimit                  one plain max per pixel: the memory-bound limit
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "core/stripe/reference_hessian.h"
#include "core/stripe/stripe.h"
#include "core/stripe/stripe_bench.h"

namespace {

constexpr int kWidth = 2048, kHeight = 1536;

const cv::Mat& frame() {
  static const cv::Mat f = stria::makeStripeBenchFrame(kWidth, kHeight);
  return f;
}

void counters(benchmark::State& state) {
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["Gpx/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kWidth * kHeight / 1e9,
                         benchmark::Counter::kIsRate);
}

template <typename Fn>
void run(benchmark::State& state, Fn&& fn) {
  cv::setNumThreads(1);
  const cv::Mat& f = frame();
  for (auto _ : state) benchmark::DoNotOptimize(fn(f));
  counters(state);
}

void BM_StripeSteger(benchmark::State& state) {
  const auto o = stria::stripeBenchOptions(stria::StripeMethod::Steger);
  run(state, [&](const cv::Mat& f) { return stria::extractStripe(f, o).points.size(); });
}
BENCHMARK(BM_StripeSteger)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_StripeStegerRows(benchmark::State& state) {
  auto o = stria::stripeBenchOptions(stria::StripeMethod::Steger);
  o.direction = stria::ScanDirection::Rows;
  run(state, [&](const cv::Mat& f) { return stria::extractStripe(f, o).points.size(); });
}
BENCHMARK(BM_StripeStegerRows)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_StripeGravity(benchmark::State& state) {
  const auto o = stria::stripeBenchOptions(stria::StripeMethod::Gravity);
  run(state, [&](const cv::Mat& f) { return stria::extractStripe(f, o).points.size(); });
}
BENCHMARK(BM_StripeGravity)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_StripeReferenceFullHessian(benchmark::State& state) {
  const auto o = stria::stripeBenchOptions(stria::StripeMethod::Steger);
  run(state,
      [&](const cv::Mat& f) { return stria::extractStripeReferenceHessian(f, o).points.size(); });
}
BENCHMARK(BM_StripeReferenceFullHessian)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_RowMaxLimit(benchmark::State& state) {
  run(state, [](const cv::Mat& f) { return stria::rowMaxLimitPass(f); });
}
BENCHMARK(BM_RowMaxLimit)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
