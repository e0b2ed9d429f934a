// Accuracy of extractStripe on synthetic stripes with known centres: Gaussian profile sigma
// 1.5-3 px, peak 200 DN over 10 DN, noise sigma 2 DN, exact pixel-area integration, quantised to
// 8 bit (and a 16-bit variant). Error is measured perpendicular to the true curve. Runs the same
// code path as the benchmark (default options: Auto direction, sigma_px 2).
#include <gtest/gtest.h>

#include <cstdio>

#include "stripe/stripe_test_util.h"

namespace stria {
namespace {

using test::CentreStats;

struct Shape {
  const char* name;
  SyntheticStripe (*make)(double sigma);
};

const Shape kShapes[] = {
    {"vertical", [](double s) { return test::lineStripe(300.37, 240, 0, s); }},
    {"tilt10", [](double s) { return test::lineStripe(320.2, 240, 10, s); }},
    {"tilt30", [](double s) { return test::lineStripe(319.6, 240, -30, s); }},
    {"tilt45", [](double s) { return test::lineStripe(320.1, 240, 45, s); }},
    {"horizontal", [](double s) { return test::lineStripe(320, 240.23, 90, s); }},
    // Arc of radius 1000 px bulging to -u: normal angle up to 14 deg over the image.
    {"curved", [](double s) { return test::circleStripe(1300.4, 240, 1000, s); }},
};

const cv::Size kSize(640, 480);
constexpr double kMargin = 8;  // > kernel radius ceil(3 * sigma_px) = 6

CentreStats runCase(const SyntheticStripe& st, StripeMethod method, int type, std::uint64_t seed,
                    int* points = nullptr) {
  SyntheticImageOptions io;
  io.size = kSize;
  io.type = type;
  io.seed = seed;
  StripeOptions o;
  o.method = method;
  SyntheticStripe s = st;
  if (type == CV_16UC1) {  // 12-bit-like data in 16-bit: everything x16
    s.peak *= 16;
    io.background *= 16;
    io.noise_sigma *= 16;
    o.min_peak *= 16;
  }
  const cv::Mat img = renderSyntheticStripes({s}, io);
  const StripeResult r = extractStripe(img, o);
  if (points) *points = static_cast<int>(r.points.size());
  return test::scoreCentres(r, s, kSize, kMargin);
}

void checkAll(StripeMethod method, int type, double max_rms, double max_bias) {
  const char* mname = method == StripeMethod::Steger ? "steger" : "gravity";
  std::uint64_t seed = 100;
  for (const Shape& shape : kShapes) {
    for (double sigma : {1.5, 2.0, 3.0}) {
      int points = 0;
      const CentreStats s = runCase(shape.make(sigma), method, type, ++seed, &points);
      std::printf(
          "[stripe accuracy] %-7s %s %-10s sigma %.1f: n %4d  rms %.4f  bias %+.4f  max %.4f px\n",
          mname, type == CV_8UC1 ? "8-bit " : "16-bit", shape.name, sigma, s.n, s.rms, s.bias,
          s.max_abs);
      SCOPED_TRACE(std::string(mname) + " " + shape.name + " sigma " + std::to_string(sigma));
      // One centre per scan line across the image (the scan direction is chosen by Auto).
      EXPECT_GE(points, 470);
      EXPECT_GE(s.n, 440);
      EXPECT_LE(s.rms, max_rms);
      EXPECT_LE(std::abs(s.bias), max_bias);
    }
  }
}

// The target: RMS <= 0.03 px, |bias| <= 0.01 px.
TEST(StripeAccuracy, StegerMeetsTarget8Bit) { checkAll(StripeMethod::Steger, CV_8UC1, 0.03, 0.01); }

TEST(StripeAccuracy, StegerMeetsTarget16Bit) {
  checkAll(StripeMethod::Steger, CV_16UC1, 0.03, 0.01);
}

// Grey-gravity meets the same target here (worst RMS ~0.025 px, see the printed table); it is
// noise-limited (no smoothing), so it has less margin than Steger.
TEST(StripeAccuracy, Gravity8Bit) { checkAll(StripeMethod::Gravity, CV_8UC1, 0.03, 0.01); }

TEST(StripeAccuracy, Gravity16Bit) { checkAll(StripeMethod::Gravity, CV_16UC1, 0.03, 0.01); }

}  // namespace
}  // namespace stria

namespace stria {
namespace {

// Pixel locking: a vertical stripe has one sub-pixel phase on every row, so its bias is the
// method's systematic error at that phase. Sweep 16 phases; each phase's bias and the pooled RMS
// must meet the target.
void phaseSweep(StripeMethod method, double max_rms, double max_bias) {
  for (double sigma : {1.5, 2.0, 3.0}) {
    double worst_bias = 0, sum2 = 0;
    int n = 0;
    for (int k = 0; k < 16; ++k) {
      const CentreStats s =
          runCase(test::lineStripe(300 + k / 16.0, 240, 0, sigma), method, CV_8UC1, 500 + k);
      worst_bias = std::max(worst_bias, std::abs(s.bias));
      sum2 += s.rms * s.rms * s.n;
      n += s.n;
    }
    const double rms = std::sqrt(sum2 / n);
    std::printf("[stripe phase sweep] %-7s sigma %.1f: 16 phases, rms %.4f, worst |bias| %.4f px\n",
                method == StripeMethod::Steger ? "steger" : "gravity", sigma, rms, worst_bias);
    EXPECT_LE(rms, max_rms) << "sigma " << sigma;
    EXPECT_LE(worst_bias, max_bias) << "sigma " << sigma;
  }
}

TEST(StripeAccuracy, StegerPhaseSweep) { phaseSweep(StripeMethod::Steger, 0.03, 0.01); }
TEST(StripeAccuracy, GravityPhaseSweep) { phaseSweep(StripeMethod::Gravity, 0.03, 0.01); }

}  // namespace
}  // namespace stria
