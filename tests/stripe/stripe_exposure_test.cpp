// Scan auto exposure (stripe_exposure.h) on synthetic frames whose brightness follows the
// exposure factor, as a camera's does: convergence, clipping, no stripe, limits, bad options.
#include "core/stripe/stripe_exposure.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "stripe/stripe_test_util.h"
#include "support/expect_throw.h"

namespace stria {
namespace {

// A surface returning `stripe_per_factor` DN of stripe and `background_per_factor` DN of
// ambient per unit exposure factor (8-bit, 2 DN noise; clipping by the quantiser).
auto camera(double stripe_per_factor, double background_per_factor, int* grabs = nullptr) {
  return [=](double factor) {
    if (grabs) ++*grabs;
    std::vector<cv::Mat> frames;
    for (int k = 0; k < 3; ++k) {
      SyntheticImageOptions io;
      io.background = background_per_factor * factor;
      io.seed = static_cast<std::uint64_t>(k + 1);
      frames.push_back(renderSyntheticStripes(
          {test::lineStripe(150.0 + 150 * k, 240, 5, 2.0, stripe_per_factor * factor)}, io));
    }
    return frames;
  };
}

TEST(StripeExposure, DarkSurfaceIsExposedUpToTheTarget) {
  // At factor 0.5 the stripe peaks at 30 + 20 DN: far below 80% of 255 = 204 DN.
  const StripeExposureResult r = chooseStripeExposure(0.5, camera(60, 40));
  EXPECT_TRUE(r.converged) << r.note;
  EXPECT_NEAR(r.peak_dn, 204, 0.05 * 204);
  // The continuous peak is (60 + 40) * factor; the sampled one a little lower.
  EXPECT_NEAR(r.factor, 2.04, 0.15);
  EXPECT_LE(r.rounds, 3);
}

TEST(StripeExposure, ClippingStripeIsHalvedThenScaled) {
  int grabs = 0;
  const StripeExposureResult r = chooseStripeExposure(2.0, camera(300, 30, &grabs));
  EXPECT_TRUE(r.converged) << r.note;
  EXPECT_NEAR(r.peak_dn, 204, 0.05 * 204);
  EXPECT_LT(r.factor, 0.7);
  EXPECT_EQ(grabs, r.rounds);
  EXPECT_GE(r.rounds, 2);
}

TEST(StripeExposure, NoStripeKeepsTheStartFactorAndSaysWhy) {
  const StripeExposureResult r = chooseStripeExposure(0.5, camera(0, 50));
  EXPECT_FALSE(r.converged);
  EXPECT_DOUBLE_EQ(r.factor, 0.5);
  EXPECT_EQ(r.peak_dn, 0);
  EXPECT_NE(r.note.find("no stripe found"), std::string::npos) << r.note;
}

TEST(StripeExposure, StopsAtTheFactorLimit) {
  // Too dim to reach the target within max_factor: the brightest allowed exposure is kept.
  StripeExposureOptions o;
  o.max_factor = 1.0;
  const StripeExposureResult r = chooseStripeExposure(0.5, camera(60, 20), o);
  EXPECT_FALSE(r.converged);
  EXPECT_DOUBLE_EQ(r.factor, 1.0);
  EXPECT_NEAR(r.peak_dn, 80, 10);
  EXPECT_NE(r.note.find("limit"), std::string::npos) << r.note;
}

TEST(StripeExposure, MeasuresThePercentilePeak) {
  const StripePeakLevel level = measureStripePeak(camera(150, 20)(1.0), {});
  EXPECT_EQ(level.points, 3u * 480u);
  EXPECT_NEAR(level.peak_dn, 165, 8);
  EXPECT_FALSE(level.saturated);
  EXPECT_TRUE(measureStripePeak(camera(400, 20)(1.0), {}).saturated);
}

TEST(StripeExposure, TestVoltagesSpreadOverTheSweep) {
  const std::vector<double> u = exposureTestVoltages(-5, 5);
  ASSERT_EQ(u.size(), 5u);
  EXPECT_DOUBLE_EQ(u.front(), -4);
  EXPECT_DOUBLE_EQ(u[2], 0);
  EXPECT_DOUBLE_EQ(u.back(), 4);
}

TEST(StripeExposure, BadOptionsNameTheParameter) {
  StripeExposureOptions o;
  o.target_fraction = 1.5;
  test::expectThrowWith<std::invalid_argument>(
      [&] { chooseStripeExposure(0.5, camera(60, 40), o); }, "target_fraction");
  test::expectThrowWith<std::invalid_argument>([&] { chooseStripeExposure(0, camera(60, 40)); },
                                               "start factor");
}

}  // namespace
}  // namespace stria
