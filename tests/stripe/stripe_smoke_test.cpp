#include <gtest/gtest.h>

#include "core/stripe/stripe.h"
#include "core/stripe/synthetic_stripe.h"

TEST(StripeSmoke, Vertical) {
  stria::SyntheticStripe s;
  s.u0 = 300.3;
  s.v0 = 240;
  const cv::Mat img = stria::renderSyntheticStripes({s}, {});
  const auto r = stria::extractStripe(img, {});
  EXPECT_EQ(r.points.size(), 480u);
}
