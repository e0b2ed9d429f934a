// The full-frame reference Hessian and the speed-measurement entry point (smoke, not timing).
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/stripe/reference_hessian.h"
#include "core/stripe/stripe_bench.h"
#include "stripe/stripe_test_util.h"

namespace stria {
namespace {

TEST(StripeReference, FindsTheSameStripe) {
  const SyntheticStripe st = test::lineStripe(300.37, 240, 5, 2.0);
  SyntheticImageOptions io;
  const cv::Mat img = renderSyntheticStripes({st}, io);
  const StripeResult ref = extractStripeReferenceHessian(img, {});
  const StripeResult fast = extractStripe(img, {});
  EXPECT_EQ(ref.points.size(), 480u);
  const test::CentreStats sr = test::scoreCentres(ref, st, io.size, 8);
  const test::CentreStats sf = test::scoreCentres(fast, st, io.size, 8);
  std::printf(
      "[stripe reference] full-frame Hessian rms %.4f bias %+.4f; fast Steger rms %.4f "
      "bias %+.4f px\n",
      sr.rms, sr.bias, sf.rms, sf.bias);
  EXPECT_LT(sr.rms, 0.1);  // a sanity bound: 3x3 Sobel on the blurred image, no refinement
  EXPECT_LT(sf.rms, sr.rms + 0.01);
}

TEST(StripeReference, HonoursColumnsAndRoi) {
  const SyntheticStripe st = test::lineStripe(320, 200.6, 90, 2.0);
  const cv::Mat img = renderSyntheticStripes({st}, {});
  StripeOptions o;
  o.roi = cv::Rect(10, 0, 100, 480);
  const StripeResult ref = extractStripeReferenceHessian(img, o);
  EXPECT_EQ(ref.direction_used, ScanDirection::Cols);
  ASSERT_EQ(ref.points.size(), 100u);
  for (const auto& p : ref.points) EXPECT_NEAR(p.v, 200.6, 0.15);
}

TEST(StripeBench, MeasureStripeSpeedSmoke) {
  const StripeBenchResult r = measureStripeSpeed(256, 192, 0.02);
  EXPECT_EQ(r.width, 256);
  EXPECT_EQ(r.height, 192);
  EXPECT_GT(r.fps, 0);
  EXPECT_GT(r.reference_fps, 0);
  EXPECT_GT(r.limit_fps, 0);
  EXPECT_NEAR(r.ratio, r.fps / r.reference_fps, 1e-9 * r.ratio);
  EXPECT_THROW(measureStripeSpeed(10, 192, 0.1), std::invalid_argument);
  EXPECT_THROW(measureStripeSpeed(256, 192, 0), std::invalid_argument);
}

// The benchmark's own frame and options (2048 x 1536, the fast path that is timed) meet the
// accuracy target too.
TEST(StripeBench, BenchFrameIsExtractedAccurately) {
  const cv::Mat f = makeStripeBenchFrame(2048, 1536);
  const StripeResult r = extractStripe(f, stripeBenchOptions());
  EXPECT_EQ(r.direction_used, ScanDirection::Rows);
  EXPECT_EQ(r.points.size(), 1536u);
  EXPECT_EQ(r.rejected_candidates, 0);
  const test::CentreStats s = test::scoreCentres(r, stripeBenchStripe(2048, 1536), f.size(), 8);
  std::printf("[stripe bench frame] steger n %d rms %.4f bias %+.4f px\n", s.n, s.rms, s.bias);
  EXPECT_GE(s.n, 1500);
  EXPECT_LE(s.rms, 0.03);
  EXPECT_LE(std::abs(s.bias), 0.01);
}

TEST(StripeBench, FrameAndLimitPass) {
  const cv::Mat f = makeStripeBenchFrame(512, 384);
  ASSERT_EQ(f.type(), CV_8UC1);
  EXPECT_EQ(f.size(), cv::Size(512, 384));
  EXPECT_GT(rowMaxLimitPass(f), 384u * 150);
  const StripeResult r = extractStripe(f, stripeBenchOptions());
  EXPECT_EQ(r.points.size(), 384u);
}

}  // namespace
}  // namespace stria
