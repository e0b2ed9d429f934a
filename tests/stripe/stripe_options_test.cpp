// Behaviour of extractStripe beyond accuracy: reflections and their count, continuity tracking,
// mask / ROI, minimum peak and width limits, the Auto direction, reported fields, bad input.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "stripe/stripe_test_util.h"

namespace stria {
namespace {

const cv::Size kSize(640, 480);

cv::Mat render(const std::vector<SyntheticStripe>& stripes, std::uint64_t seed = 1) {
  SyntheticImageOptions io;
  io.size = kSize;
  io.seed = seed;
  return renderSyntheticStripes(stripes, io);
}

// A strong stripe at u = 200 and a weaker reflection at u = 420 on every row.
const SyntheticStripe kStrong = test::lineStripe(200.3, 240, 0, 2.0, 200);
const SyntheticStripe kWeak = test::lineStripe(420.6, 240, 0, 2.0, 100);

void expectAllNear(const StripeResult& r, double u, double tol = 0.1) {
  for (const auto& p : r.points) ASSERT_NEAR(p.u, u, tol) << "at v " << p.v;
}

TEST(StripeOptions, ReflectionWeakerRejectedAndCounted) {
  const StripeResult r = extractStripe(render({kStrong, kWeak}), {});
  EXPECT_EQ(r.direction_used, ScanDirection::Rows);
  EXPECT_EQ(r.points.size(), 480u);
  expectAllNear(r, 200.3);
  EXPECT_EQ(r.rejected_candidates, 480);
  // The same with grey-gravity.
  StripeOptions g;
  g.method = StripeMethod::Gravity;
  const StripeResult rg = extractStripe(render({kStrong, kWeak}), g);
  EXPECT_EQ(rg.points.size(), 480u);
  expectAllNear(rg, 200.3);
  EXPECT_EQ(rg.rejected_candidates, 480);
}

TEST(StripeOptions, ContinuityTrackingFollowsThePreviousLine) {
  // Upper half: only the weak stripe; lower half: both. Without tracking the centre jumps to the
  // strong stripe at row 240; with tracking it stays on the weak one.
  cv::Mat img = render({kWeak});
  render({kStrong, kWeak}).rowRange(240, 480).copyTo(img.rowRange(240, 480));
  StripeOptions o;
  o.direction = ScanDirection::Rows;
  const StripeResult plain = extractStripe(img, o);
  ASSERT_EQ(plain.points.size(), 480u);
  EXPECT_NEAR(plain.points[100].u, 420.6, 0.1);
  EXPECT_NEAR(plain.points[300].u, 200.3, 0.1);
  EXPECT_EQ(plain.rejected_candidates, 240);
  o.track_continuity = true;
  const StripeResult tracked = extractStripe(img, o);
  ASSERT_EQ(tracked.points.size(), 480u);
  expectAllNear(tracked, 420.6);
  EXPECT_EQ(tracked.rejected_candidates, 240);
}

TEST(StripeOptions, MaskHidesTheStrongStripe) {
  StripeOptions o;
  o.mask = cv::Mat(kSize, CV_8UC1, cv::Scalar(255));
  o.mask.colRange(180, 220).setTo(0);
  const StripeResult r = extractStripe(render({kStrong, kWeak}), o);
  EXPECT_EQ(r.points.size(), 480u);
  expectAllNear(r, 420.6);
  EXPECT_EQ(r.rejected_candidates, 0);
}

TEST(StripeOptions, RoiLimitsLinesAndSearchRange) {
  StripeOptions o;
  o.roi = cv::Rect(300, 100, 240, 100);
  const StripeResult r = extractStripe(render({kStrong, kWeak}), o);
  ASSERT_EQ(r.points.size(), 100u);
  expectAllNear(r, 420.6);
  for (const auto& p : r.points) {
    EXPECT_GE(p.v, 99.5);  // Steger centres sit on the ridge, off the row by < 0.01 px here
    EXPECT_LT(p.v, 199.5);
  }
  EXPECT_EQ(r.rejected_candidates, 0);
}

TEST(StripeOptions, RoiAndMaskOnColumns) {
  // Horizontal stripes scan columns (on the transposed image); ROI and mask follow.
  const SyntheticStripe a = test::lineStripe(320, 100.4, 90, 2.0, 200);
  const SyntheticStripe b = test::lineStripe(320, 300.7, 90, 2.0, 120);
  StripeOptions o;
  o.roi = cv::Rect(50, 0, 200, 480);
  o.mask = cv::Mat(kSize, CV_8UC1, cv::Scalar(1));
  o.mask.rowRange(80, 120).setTo(0);
  const StripeResult r = extractStripe(render({a, b}), o);
  EXPECT_EQ(r.direction_used, ScanDirection::Cols);
  ASSERT_EQ(r.points.size(), 200u);
  for (const auto& p : r.points) {
    EXPECT_NEAR(p.v, 300.7, 0.1);
    EXPECT_GE(p.u, 49.5);
    EXPECT_LT(p.u, 249.5);
  }
}

TEST(StripeOptions, MinPeakAndEmptyImagesGiveNoPoints) {
  StripeOptions o;
  EXPECT_TRUE(extractStripe(render({}), o).points.empty());  // noise only
  EXPECT_TRUE(extractStripe(render({test::lineStripe(300, 240, 0, 2.0, 20)}), o).points.empty());
  EXPECT_TRUE(extractStripe(cv::Mat(kSize, CV_8UC1, cv::Scalar(0)), o).points.empty());
  EXPECT_TRUE(extractStripe(cv::Mat(kSize, CV_8UC1, cv::Scalar(255)), o).points.empty());
  EXPECT_TRUE(extractStripe(cv::Mat(kSize, CV_16UC1, cv::Scalar(65535)), o).points.empty());
  // A dim stripe is found once min_peak allows it.
  o.min_peak = 10;
  EXPECT_GE(extractStripe(render({test::lineStripe(300, 240, 0, 2.0, 20)}), o).points.size(), 470u);
}

TEST(StripeOptions, TinyImagesAndBordersDoNotCrash) {
  StripeOptions o;
  for (int n : {1, 2, 3, 7, 16}) {
    cv::Mat img(n, n, CV_8UC1, cv::Scalar(0));
    img.at<std::uint8_t>(n / 2, n / 2) = 255;
    EXPECT_NO_THROW(extractStripe(img, o)) << n;
    o.method = StripeMethod::Gravity;
    EXPECT_NO_THROW(extractStripe(img, o)) << n;
    o.method = StripeMethod::Steger;
  }
  // Stripes cut by the left / right border (the replicated border biases them; no accuracy is
  // promised there, only sane output).
  for (double u : {0.3, 1.5, 638.6}) {
    const StripeResult r = extractStripe(render({test::lineStripe(u, 240, 0, 2.0)}), o);
    for (const auto& p : r.points) {
      EXPECT_GE(p.u, -0.5);
      EXPECT_LE(p.u, 639.5);
    }
  }
}

TEST(StripeOptions, WidthLimits) {
  const cv::Mat img = render({test::lineStripe(300.5, 240, 0, 3.0)});  // FWHM ~7.1 px
  StripeOptions o;
  const StripeResult r = extractStripe(img, o);
  ASSERT_EQ(r.points.size(), 480u);
  o.max_width_px = 5;
  EXPECT_TRUE(extractStripe(img, o).points.empty());
  o.max_width_px = 20;
  o.min_width_px = 10;
  EXPECT_TRUE(extractStripe(img, o).points.empty());
}

TEST(StripeOptions, ReportedFields) {
  // sigma 2 px profile integrated over the pixel: FWHM = 2.3548 * sqrt(4 + 1/12) = 4.76 px.
  const StripeResult r = extractStripe(render({test::lineStripe(300.5, 240, 0, 2.0)}), {});
  ASSERT_EQ(r.points.size(), 480u);
  double width = 0, peak = 0, quality = 0;
  for (const auto& p : r.points) {
    width += p.width / 480;
    peak += p.peak / 480;
    quality += p.quality / 480;
  }
  EXPECT_NEAR(width, 4.76, 0.15);
  EXPECT_NEAR(peak, 10 + 200 * 0.97, 4);  // a pixel half a pixel off the centre: 0.97 of peak
  EXPECT_GT(quality, 50);                 // ~195 DN over ~2 DN noise
  // A vertical stripe's ridge normal is horizontal: the centres stay on their rows.
  for (size_t i = 0; i < r.points.size(); ++i) EXPECT_NEAR(r.points[i].v, double(i), 0.01);
}

TEST(StripeOptions, AutoDirection) {
  StripeOptions o;
  EXPECT_EQ(estimateStripeDirection(render({test::lineStripe(300, 240, 0, 2.0)}), o),
            ScanDirection::Rows);
  EXPECT_EQ(estimateStripeDirection(render({test::lineStripe(300, 240, 30, 2.0)}), o),
            ScanDirection::Rows);
  EXPECT_EQ(estimateStripeDirection(render({test::lineStripe(300, 240, 60, 2.0)}), o),
            ScanDirection::Cols);
  EXPECT_EQ(estimateStripeDirection(render({test::lineStripe(300, 240.5, 90, 1.5)}), o),
            ScanDirection::Cols);
  EXPECT_EQ(estimateStripeDirection(render({}), o), ScanDirection::Rows);  // nothing: Rows
  const StripeResult r = extractStripe(render({test::lineStripe(320, 200.25, 80, 2.0)}), o);
  EXPECT_EQ(r.direction_used, ScanDirection::Cols);
  EXPECT_GE(r.points.size(), 630u);
}

void expectThrowsNaming(const cv::Mat& img, const StripeOptions& o, const std::string& name) {
  try {
    extractStripe(img, o);
    ADD_FAILURE() << "no exception, expected one naming " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(StripeOptions, InvalidInputThrowsNamingTheParameter) {
  const cv::Mat img = render({kStrong});
  StripeOptions o;
  o.sigma_px = 0;
  expectThrowsNaming(img, o, "sigma_px");
  o = {};
  o.min_peak = -1;
  expectThrowsNaming(img, o, "min_peak");
  o = {};
  o.min_width_px = 5;
  o.max_width_px = 4;
  expectThrowsNaming(img, o, "max_width_px");
  o = {};
  o.roi = cv::Rect(600, 0, 100, 10);
  expectThrowsNaming(img, o, "roi");
  o = {};
  o.mask = cv::Mat(10, 10, CV_8UC1, cv::Scalar(1));
  expectThrowsNaming(img, o, "mask");
  o = {};
  o.mask = cv::Mat(kSize, CV_32FC1, cv::Scalar(1));
  expectThrowsNaming(img, o, "mask");
  o = {};
  o.max_jump_px = 0;
  expectThrowsNaming(img, o, "max_jump_px");
  o = {};
  expectThrowsNaming(cv::Mat(), o, "empty");
  expectThrowsNaming(cv::Mat(kSize, CV_32FC1, cv::Scalar(0)), o, "CV_8UC1");
  expectThrowsNaming(cv::Mat(kSize, CV_8UC3, cv::Scalar(0)), o, "CV_8UC1");
}

TEST(StripeOptions, CentresAtTheImageBorderAreDroppedAndCounted) {
  // Steger reads ceil(3 sigma) = 6 px either side: a stripe 3 px from the left border would be
  // biased by the replicated border column, so its rows get no centre; one 9 px in is measured.
  const StripeResult near = extractStripe(render({test::lineStripe(3.0, 240, 0, 2.0, 200)}), {});
  EXPECT_EQ(near.points.size(), 0u);
  EXPECT_EQ(near.border_rejected, 480);
  const StripeResult right =
      extractStripe(render({test::lineStripe(kSize.width - 4.0, 240, 0, 2.0, 200)}), {});
  EXPECT_EQ(right.points.size(), 0u);
  EXPECT_EQ(right.border_rejected, 480);
  const StripeResult in = extractStripe(render({test::lineStripe(9.0, 240, 0, 2.0, 200)}), {});
  EXPECT_EQ(in.points.size(), 480u);
  EXPECT_EQ(in.border_rejected, 0);
  expectAllNear(in, 9.0, 0.05);
  // Grey-gravity: its window is 1.5 FWHM (FWHM ~4.7 px here) + 1 px.
  StripeOptions g;
  g.method = StripeMethod::Gravity;
  const StripeResult gn = extractStripe(render({test::lineStripe(5.0, 240, 0, 2.0, 200)}), g);
  EXPECT_EQ(gn.points.size(), 0u);
  EXPECT_EQ(gn.border_rejected, 480);
  // Scanning columns, the border is the top and bottom of the image.
  const StripeResult top = extractStripe(render({test::lineStripe(320, 2.5, 90, 2.0, 200)}), {});
  EXPECT_EQ(top.direction_used, ScanDirection::Cols);
  EXPECT_EQ(top.points.size(), 0u);
  EXPECT_EQ(top.border_rejected, kSize.width);
}

}  // namespace
}  // namespace stria
