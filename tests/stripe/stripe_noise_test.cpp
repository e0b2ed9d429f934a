// The stripe threshold follows the image's noise: in a 12-bit image (noise ~30 DN) the 8-bit
// default of 30 DN would let a noise peak win every line the stripe does not cross.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "core/stripe/image_noise.h"
#include "core/stripe/stripe.h"

namespace stria {
namespace {

// A vertical Gaussian stripe (sigma 1.5 px, `amplitude` DN) at u = 200.3 in rows [0, rows/2),
// nothing below, on a `background` with Gaussian noise `sigma_dn`.
cv::Mat halfStripe(int type, double background, double amplitude, double sigma_dn) {
  cv::Mat f(400, 400, CV_64F);
  for (int v = 0; v < f.rows; ++v)
    for (int u = 0; u < f.cols; ++u) {
      const double x = (u - 200.3) / 1.5;
      f.at<double>(v, u) = background + (v < f.rows / 2 ? amplitude * std::exp(-0.5 * x * x) : 0);
    }
  cv::Mat noise(f.size(), CV_64F);
  cv::theRNG().state = 12345;
  cv::randn(noise, 0.0, sigma_dn);
  cv::Mat out;
  cv::Mat(f + noise).convertTo(out, type);
  return out;
}

TEST(StripeNoise, TheNoiseEstimateIsNearTheTruth) {
  const cv::Mat img12 = halfStripe(CV_16U, 300, 1500, 30);
  EXPECT_NEAR(estimateImageNoise(img12, {}, {0, 0, img12.cols, img12.rows}), 30, 3);
  const cv::Mat img8 = halfStripe(CV_8U, 40, 100, 2);
  EXPECT_NEAR(estimateImageNoise(img8, {}, {0, 0, img8.cols, img8.rows}), 2, 0.4);
  const cv::Mat tiny(2, 2, CV_8U, cv::Scalar(5));
  EXPECT_EQ(estimateImageNoise(tiny, {}, {0, 0, 2, 2}), 0);
}

TEST(StripeNoise, NoisePeaksOfA12BitImageAreNotTakenForTheStripe) {
  const cv::Mat img = halfStripe(CV_16U, 300, 1500, 30);
  StripeOptions fixed;
  fixed.direction = ScanDirection::Rows;
  fixed.min_peak_sigmas = 0;  // the 8-bit threshold alone
  const StripeResult bad = extractStripe(img, fixed);
  int below = 0;
  for (const auto& p : bad.points) below += p.v >= img.rows / 2;
  EXPECT_GT(below, 100);  // what the 12-bit galvo sessions suffered

  StripeOptions adaptive = fixed;
  adaptive.min_peak_sigmas = 8;
  const StripeResult good = extractStripe(img, adaptive);
  EXPECT_NEAR(good.noise_dn, 30, 3);
  EXPECT_NEAR(good.min_peak_used, 8 * good.noise_dn, 1e-9);
  int top = 0;
  for (const auto& p : good.points) {
    EXPECT_LT(p.v, img.rows / 2) << "a noise peak at v = " << p.v;
    EXPECT_NEAR(p.u, 200.3, 0.2);
    ++top;
  }
  EXPECT_GT(top, 190);
}

TEST(StripeNoise, ACleanEightBitImageKeepsItsThreshold) {
  const cv::Mat img = halfStripe(CV_8U, 40, 120, 1.5);
  StripeOptions o;
  o.direction = ScanDirection::Rows;
  const StripeResult r = extractStripe(img, o);
  EXPECT_EQ(r.min_peak_used, o.min_peak);  // 6 x 1.5 DN is below 30 DN
  EXPECT_GT(r.points.size(), 190u);
  StripeOptions negative = o;
  negative.min_peak_sigmas = -1;
  EXPECT_THROW(extractStripe(img, negative), std::invalid_argument);
}

}  // namespace
}  // namespace stria
