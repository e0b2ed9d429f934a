#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace stria::sim {
namespace {

Scene oneBoard(const Rig& rig) {
  BoardViewPlanOptions plan;
  plan.views = 1;
  plan.seed = 9;
  plan.min_distance_mm = 700;
  plan.max_distance_mm = 800;
  Scene scene;
  scene.surfaces.push_back(boardSurface(rig.board, planBoardViews(rig, plan, {})[0]));
  return scene;
}

TEST(Renderer, DeterministicForASeed) {
  Rig rig = builtinPaperRig();
  rig.camera.model.width = 320;  // small and quick; same optics scaled
  rig.camera.model.height = 256;
  rig.camera.model.fx /= 4;
  rig.camera.model.fy /= 4;
  rig.camera.model.cx /= 4;
  rig.camera.model.cy /= 4;
  const Renderer r(rig.camera);
  const Scene scene = oneBoard(rig);
  const cv::Mat a = r.render(scene, 42), b = r.render(scene, 42), c = r.render(scene, 43);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0);
}

TEST(Renderer, NoiseHasTheConfiguredSigma) {
  Rig rig = builtinPaperRig();
  rig.camera.full_well_electrons = 0;  // read noise only
  rig.camera.blur_sigma_px = 0;
  const Renderer r(rig.camera);
  cv::Mat flat(rig.camera.model.height, rig.camera.model.width, CV_32F, cv::Scalar(0.5));
  const cv::Mat clean = r.expose(flat, 1, false), noisy = r.expose(flat, 1, true);
  cv::Mat diff;
  cv::subtract(noisy, clean, diff, cv::noArray(), CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(diff, mean, sd);
  // Quantisation adds 1/12 DN^2 of variance.
  EXPECT_NEAR(sd[0], std::sqrt(4.0 + 1.0 / 12), 0.05);
  EXPECT_NEAR(mean[0], 0, 0.02);
  // A white surface facing the light lands at white_level of full scale plus the black level.
  EXPECT_NEAR(clean.at<uint8_t>(10, 10), std::round(0.5 * 0.8 * 255 + 4), 0.5);
}

TEST(Renderer, BitDepthsAndSaturation) {
  for (int bits : {8, 12, 16}) {
    Rig rig = builtinPaperRig();
    rig.camera.bit_depth = bits;
    rig.camera.exposure = 3.0;  // overexposed: must clip at full scale, not wrap
    const Renderer r(rig.camera);
    cv::Mat white(rig.camera.model.height, rig.camera.model.width, CV_32F, cv::Scalar(1.0));
    const cv::Mat img = r.expose(white, 1, true);
    double lo, hi;
    cv::minMaxLoc(img, &lo, &hi);
    EXPECT_EQ(img.depth(), bits == 8 ? CV_8U : CV_16U);
    EXPECT_EQ(hi, std::ldexp(1.0, bits) - 1) << bits << " bits";
  }
}

TEST(Renderer, EdgesAreAntialiased) {
  const Rig rig = builtinPaperRig();
  Rig noiseless = rig;
  noiseless.camera.blur_sigma_px = 0;
  const Renderer r(noiseless.camera);
  const cv::Mat rad = r.renderRadiance(oneBoard(noiseless));
  // Intermediate values exist only where edges cross pixels: many distinct levels, not two.
  int intermediate = 0;
  for (int j = 0; j < rad.rows; ++j)
    for (int i = 0; i < rad.cols; ++i) {
      const float v = rad.at<float>(j, i);
      if (v > 0.1f && v < 0.6f) ++intermediate;
    }
  EXPECT_GT(intermediate, 2000);
}

TEST(ViewPlan, ViewsAreVisibleAndVaried) {
  const Rig rig = builtinPaperRig();
  BoardViewPlanOptions plan;
  plan.views = 20;
  const auto views = planBoardViews(rig, plan, {});
  ASSERT_EQ(views.size(), 20u);
  double max_tilt = 0;
  for (const auto& T : views) {
    EXPECT_TRUE(boardFullyVisible(rig, T, 8));
    max_tilt = std::max(max_tilt, std::acos(T.linear().col(2).z()) * 180 / M_PI);
  }
  EXPECT_GT(max_tilt, 35);
  EXPECT_LE(max_tilt, 46);
}

}  // namespace
}  // namespace stria::sim
