// Image refinement on a synthetic camera: 11 x 8 board, 25 mm squares, 0.1 px corner noise.
// The camera's board poses come from PnP on the noisy corners, as in the real pipeline.
#include "core/handeye/refine_images.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "core/handeye/linear_solver.h"
#include "tests/handeye/handeye_synth.h"

namespace stria::handeye {
namespace {

using test::expectThrowWith;
using test::kDeg;

struct ImageData {
  Pose X, Y;  // truth
  Problem problem;
  std::vector<BoardObservation> views;
};

ImageData imageData(unsigned seed, Setup setup = Setup::EyeToHand, int n = 15,
                    double noise_px = 0.1) {
  std::mt19937 rng(seed);
  const CameraModel cam = test::testCamera();
  const test::Rig rig = test::randomRig(rng, n);
  ImageData d{rig.X, rig.Y, {}, {}};
  std::vector<Pose> A;
  for (const auto& T : rig.A) {
    d.views.push_back(test::observe(rng, cam, T, noise_px));
    A.push_back(test::boardPoseByPnP(cam, d.views.back()));
  }
  d.problem = makeProblem(setup, test::pairsOf(A, rig.B, setup));
  return d;
}

struct Errors {
  double xr = 0, xt = 0, yr = 0, yt = 0;  // deg, mm
};
Errors errorsOf(const Solution& s, const ImageData& d) {
  return {rotationDistance(s.X, d.X) / kDeg, translationDistance(s.X, d.X),
          rotationDistance(s.Y, d.Y) / kDeg, translationDistance(s.Y, d.Y)};
}

TEST(RefineImages, RecoversXAndYTightlyAndBeatsLinearFromPnP) {
  Errors lin_sum, ref_sum;
  constexpr int kSeeds = 5;
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    for (handeye::Setup setup : {handeye::Setup::EyeToHand, handeye::Setup::EyeInHand}) {
      const ImageData d = imageData(seed, setup);
      const Solution lin = solveLinear(d.problem);
      const Refined r = refineWithImages(d.problem, d.views, test::testCamera(), lin);
      const Errors e = errorsOf(r.solution, d), el = errorsOf(lin, d);
      // About 4x the mean errors of these 10 runs (0.0005 deg, 0.007 mm, 0.002 deg, 0.004 mm).
      EXPECT_LT(e.xr, 0.002) << "seed " << seed;
      EXPECT_LT(e.xt, 0.03) << "seed " << seed;
      EXPECT_LT(e.yr, 0.008) << "seed " << seed;
      EXPECT_LT(e.yt, 0.016) << "seed " << seed;
      // The corners are fitted to their noise level.
      EXPECT_NEAR(r.rms_px, 0.1 * std::sqrt(2.0), 0.02);
      EXPECT_NEAR(r.sigma_px, 0.1, 0.01);
      ASSERT_EQ(r.view_rms_px.size(), d.problem.A.size());
      for (double v : r.view_rms_px) EXPECT_LT(v, 0.25);
      lin_sum = {lin_sum.xr + el.xr, lin_sum.xt + el.xt, lin_sum.yr + el.yr, lin_sum.yt + el.yt};
      ref_sum = {ref_sum.xr + e.xr, ref_sum.xt + e.xt, ref_sum.yr + e.yr, ref_sum.yt + e.yt};
    }
  }
  std::printf(
      "[ refine-images ] mean error X %.5f deg %.4f mm, Y %.5f deg %.4f mm "
      "(linear from PnP: %.5f deg %.4f mm, %.5f deg %.4f mm)\n",
      ref_sum.xr / 10, ref_sum.xt / 10, ref_sum.yr / 10, ref_sum.yt / 10, lin_sum.xr / 10,
      lin_sum.xt / 10, lin_sum.yr / 10, lin_sum.yt / 10);
  EXPECT_LT(ref_sum.xr, 0.7 * lin_sum.xr);
  EXPECT_LT(ref_sum.xt, 0.7 * lin_sum.xt);
  EXPECT_LT(ref_sum.yr, 0.7 * lin_sum.yr);
  EXPECT_LT(ref_sum.yt, 0.7 * lin_sum.yt);
}

TEST(RefineImages, RobustLossRejectsAViewWithCorruptedPixels) {
  const ImageData clean = imageData(7);
  const Refined r_clean =
      refineWithImages(clean.problem, clean.views, test::testCamera(), solveLinear(clean.problem));
  ImageData d = clean;
  std::mt19937 rng(8);
  std::normal_distribution<double> g(0, 2);
  for (auto& px : d.views[4].pixels) px += Eigen::Vector2d(8 + g(rng), -5 + g(rng));
  const Solution init = solveLinear(d.problem);  // from the clean PnP poses
  const Refined plain = refineWithImages(d.problem, d.views, test::testCamera(), init);
  ImageRefineOptions ro;
  ro.robust = true;
  const Refined robust = refineWithImages(d.problem, d.views, test::testCamera(), init, ro);
  const Errors ec = errorsOf(r_clean.solution, clean), ep = errorsOf(plain.solution, d),
               er = errorsOf(robust.solution, d);
  std::printf(
      "[ robust        ] X trans error clean %.4f mm, corrupted view plain %.4f mm, "
      "robust %.4f mm; view 4 RMS %.2f px\n",
      ec.xt, ep.xt, er.xt, robust.view_rms_px[4]);
  EXPECT_GT(ep.xt, 10 * ec.xt);  // the corrupted view does pull the plain solution
  // The robust solution is as good as without the corrupted view (14 views instead of 15).
  EXPECT_LT(er.xt, 2 * ec.xt + 0.005);
  EXPECT_LT(er.xr, 2 * ec.xr + 0.0005);
  EXPECT_LT(er.yt, 2 * ec.yt + 0.005);
  EXPECT_LT(er.yr, 2 * ec.yr + 0.0005);
  EXPECT_EQ(robust.rejected_corners, 88);  // exactly the corrupted view's corners
  EXPECT_EQ(plain.rejected_corners, 0);
  EXPECT_GT(robust.view_rms_px[4], 5);  // the bad view stands out in the report
  for (int i = 0; i < 15; ++i)
    if (i != 4) {
      EXPECT_LT(robust.view_rms_px[i], 0.25) << "view " << i;
    }
  EXPECT_NEAR(robust.sigma_px, 0.1, 0.02);  // robust scale ignores the bad view
}

TEST(RefineImages, EmptyViewsAreAllowedAndReportedAsMinusOne) {
  ImageData d = imageData(9);
  d.views[2] = BoardObservation{};
  const Refined r =
      refineWithImages(d.problem, d.views, test::testCamera(), solveLinear(d.problem));
  EXPECT_EQ(r.view_rms_px[2], -1);
  EXPECT_LT(errorsOf(r.solution, d).xt, 0.2);
}

TEST(RefineImages, BadInputIsReported) {
  const ImageData d = imageData(10, Setup::EyeToHand, 5);
  const Solution init = solveLinear(d.problem);
  const CameraModel cam = test::testCamera();
  auto fewer = d.views;
  fewer.pop_back();
  expectThrowWith<std::invalid_argument>(
      [&] { refineWithImages(d.problem, fewer, cam, init); },
      "4 board observations for 5 pose pairs (need one per pair, in the same order)");
  auto mismatch = d.views;
  mismatch[3].pixels.pop_back();
  expectThrowWith<std::invalid_argument>([&] { refineWithImages(d.problem, mismatch, cam, init); },
                                         "view 3 ('pose_3') has 88 board points but 87 pixels");
  CameraModel bad = cam;
  bad.fx = 0;
  expectThrowWith<std::invalid_argument>([&] { refineWithImages(d.problem, d.views, bad, init); },
                                         "fx and fy must be positive");
  ImageRefineOptions ro;
  ro.huber_px = 0;
  expectThrowWith<std::invalid_argument>(
      [&] { refineWithImages(d.problem, d.views, cam, init, ro); }, "huber_px must be positive");
}

}  // namespace
}  // namespace stria::handeye
