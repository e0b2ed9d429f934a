// The rendered images must put board corners exactly where the true camera projects them:
// every later accuracy figure stands on this.
#include <gtest/gtest.h>

#include <cmath>

#include "core/camera/detect.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace stria::sim {
namespace {

struct CornerErrors {
  double rms = 0, mean_u = 0, mean_v = 0;
  int views = 0;
};

CornerErrors cornerErrors(const Rig& rig, bool noise, int views) {
  const Renderer renderer(rig.camera);
  BoardViewPlanOptions plan;
  plan.views = views;
  plan.seed = 3;
  plan.min_distance_mm = 650;
  plan.max_distance_mm = 880;
  const auto poses = planBoardViews(rig, plan, {});
  const auto object = rig.board.spec.objectPoints();
  CornerErrors e;
  double sum2 = 0;
  int n = 0;
  for (size_t k = 0; k < poses.size(); ++k) {
    Scene scene;
    scene.surfaces.push_back(boardSurface(rig.board, poses[k]));
    const cv::Mat image = renderer.render(scene, 100 + k, nullptr, noise);
    const Detection det = detectBoard(image, rig.board.spec);
    EXPECT_TRUE(det.found) << "view " << k;
    if (!det.found) continue;
    ++e.views;
    // The detector may start from either end (180-degree symmetry): pick the matching order.
    double best = 1e30;
    std::vector<Eigen::Vector2d> best_d;
    for (int flip = 0; flip < 2; ++flip) {
      std::vector<Eigen::Vector2d> d;
      double s = 0;
      for (size_t i = 0; i < object.size(); ++i) {
        const auto& o = object[flip ? object.size() - 1 - i : i];
        const Eigen::Vector2d uv =
            rig.camera.model.project(poses[k] * Eigen::Vector3d(o.x, o.y, o.z));
        d.emplace_back(det.points[i].x - uv.x(), det.points[i].y - uv.y());
        s += d.back().squaredNorm();
      }
      if (s < best) {
        best = s;
        best_d = d;
      }
    }
    for (const auto& d : best_d) {
      sum2 += d.squaredNorm();
      e.mean_u += d.x();
      e.mean_v += d.y();
      ++n;
    }
  }
  e.rms = std::sqrt(sum2 / n);
  e.mean_u /= n;
  e.mean_v /= n;
  return e;
}

TEST(RenderAccuracy, NoiseFreeCornersMatchProjectedTruth) {
  const Rig rig = builtinPaperRig();
  const CornerErrors e = cornerErrors(rig, false, 8);
  EXPECT_EQ(e.views, 8);
  RecordProperty("corner_rms_px", std::to_string(e.rms));
  std::printf("noise-free corner error: rms %.4f px, mean (%.4f, %.4f) px\n", e.rms, e.mean_u,
              e.mean_v);
  EXPECT_LE(e.rms, 0.05);
  EXPECT_LE(std::abs(e.mean_u), 0.01);  // no half-pixel or other systematic shift
  EXPECT_LE(std::abs(e.mean_v), 0.01);
}

}  // namespace
}  // namespace stria::sim
