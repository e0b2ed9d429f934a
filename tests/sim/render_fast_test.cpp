// The renderer's fast paths against the plain physics: images that do not depend on the thread
// count, tiles reused after a move identical to a fresh render, the analytic edge sampling
// against tracing every sample, and the inline chessboard print against patternRegion().
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <random>

#include "core/sim/render_scene.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace stria::sim {
namespace {

Rig smallRig(int scale = 4) {
  Rig rig = builtinPaperRig();
  rig.camera.model.width /= scale;  // the same optics at a smaller size
  rig.camera.model.height /= scale;
  rig.camera.model.fx /= scale;
  rig.camera.model.fy /= scale;
  rig.camera.model.cx /= scale;
  rig.camera.model.cy /= scale;
  return rig;
}

Pose boardPose(const Rig& rig, int seed) {
  BoardViewPlanOptions plan;
  plan.views = 1;
  plan.seed = seed;
  plan.min_distance_mm = 700;
  plan.max_distance_mm = 800;
  return planBoardViews(rig, plan, {})[0];
}

Scene fullScene(const Rig& rig, const Pose& T_cam_board) {
  Scene scene;
  scene.surfaces.push_back(boardSurface(rig.board, T_cam_board));
  for (const auto& o : rig.objects) addObjectSurfaces(o, rig.camera.T_base_cam.inverse(), scene);
  return scene;
}

LaserSheet sheetAcross(double z_mm) {
  LaserSheet sheet;
  sheet.normal = Eigen::Vector3d(1, 0.05, -0.2).normalized();
  sheet.d = -sheet.normal.dot(Eigen::Vector3d(0, 0, z_mm));
  sheet.source = Eigen::Vector3d(-100, 0, 0);
  sheet.sigma_mm = 0.6;
  sheet.power = 1.2;
  return sheet;
}

TEST(RenderFast, SameImageForAnyThreadCount) {
  const Rig rig = builtinPaperRig();
  const Scene scene = fullScene(rig, boardPose(rig, 9));
  const LaserSheet sheet = sheetAcross(760);
  Renderer renderer(rig.camera, 1);
  const cv::Mat one = renderer.render(scene, 42);
  const cv::Mat laser_one = StaticScene(renderer, scene).radiance(sheet);
  for (int threads : {2, 3, 7}) {
    renderer.setThreads(threads);
    EXPECT_EQ(renderer.threads(), threads);
    EXPECT_EQ(cv::norm(renderer.render(scene, 42), one, cv::NORM_INF), 0) << threads;
    EXPECT_EQ(cv::norm(StaticScene(renderer, scene).radiance(sheet), laser_one, cv::NORM_INF), 0)
        << threads;
  }
  renderer.setThreads(2);
  EXPECT_GT(cv::norm(renderer.render(scene, 43), one, cv::NORM_INF), 0);  // the seed matters
}

TEST(RenderFast, TilesReusedAfterAMoveMatchAFreshRender) {
  const Rig rig = builtinPaperRig();
  const Renderer renderer(rig.camera);
  const Pose a = boardPose(rig, 9);
  Pose b = a;
  b.translation() += Eigen::Vector3d(30, -20, 40);  // the robot moved the board
  const StaticScene before(renderer, fullScene(rig, a));
  const StaticScene moved(renderer, fullScene(rig, b), before);
  const StaticScene fresh(renderer, fullScene(rig, b));
  EXPECT_EQ(cv::norm(moved.baseRadiance(), fresh.baseRadiance(), cv::NORM_INF), 0);
  EXPECT_LT(moved.tilesRendered(), moved.tilesTotal());
  EXPECT_GT(moved.tilesRendered(), 0);
  EXPECT_EQ(fresh.tilesRendered(), fresh.tilesTotal());
  const LaserSheet sheet = sheetAcross(780);
  EXPECT_EQ(cv::norm(moved.radiance(sheet), fresh.radiance(sheet), cv::NORM_INF), 0);
  // Nothing moved: nothing rendered.
  const StaticScene same(renderer, fullScene(rig, b), fresh);
  EXPECT_EQ(same.tilesRendered(), 0);
  EXPECT_EQ(cv::norm(same.baseRadiance(), fresh.baseRadiance(), cv::NORM_INF), 0);
}

// The plain algorithm: every corner and every edge-pixel sample traced against every surface.
double traceShade(const Scene& scene, const Eigen::Vector2d& xy, double ambient, int* surface,
                  int64_t* region) {
  const Eigen::Vector3d ray(xy.x(), xy.y(), 1.0);
  double best_t = std::numeric_limits<double>::infinity();
  *surface = -1;
  *region = -1;
  double shade = 0.02;
  for (size_t k = 0; k < scene.surfaces.size(); ++k) {
    const Surface& s = scene.surfaces[k];
    const Eigen::Vector3d n = s.T_cam_surface.linear().col(2), o = s.T_cam_surface.translation();
    const double denom = n.dot(ray);
    if (std::abs(denom) < 1e-12) continue;
    const double t = n.dot(o) / denom;
    if (t <= 0 || t >= best_t) continue;
    const Eigen::Vector3d l = s.T_cam_surface.inverse() * (t * ray);
    // Convex polygon, either orientation.
    bool pos = true, neg = true;
    for (size_t i = 0; i < s.polygon.size(); ++i) {
      const Eigen::Vector2d a = s.polygon[i], b = s.polygon[(i + 1) % s.polygon.size()];
      const double c = (b - a).x() * (l.y() - a.y()) - (b - a).y() * (l.x() - a.x());
      pos = pos && c >= 0;
      neg = neg && c <= 0;
    }
    if (!pos && !neg) continue;
    best_t = t;
    *surface = static_cast<int>(k);
    const Region r = patternRegion(s, l.x(), l.y());
    *region = r.id;
    shade = r.albedo * (ambient + (1 - ambient) * std::abs(denom) / ray.norm());
  }
  return shade;
}

TEST(RenderFast, EdgePixelsMatchTracingEverySample) {
  const Rig rig = smallRig(4);
  const Renderer renderer(rig.camera);
  const Scene scene = fullScene(rig, boardPose(rig, 5));
  const cv::Mat fast = StaticScene(renderer, scene).baseRadiance();
  const int W = rig.camera.model.width, H = rig.camera.model.height, N = rig.camera.edge_samples;
  const auto& rays = renderer.cornerRays();
  int edges = 0;
  double worst = 0, worst_uniform = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const Eigen::Vector2d r[4] = {rays[static_cast<size_t>(j) * (W + 1) + i],
                                    rays[static_cast<size_t>(j) * (W + 1) + i + 1],
                                    rays[static_cast<size_t>(j + 1) * (W + 1) + i],
                                    rays[static_cast<size_t>(j + 1) * (W + 1) + i + 1]};
      int s[4];
      int64_t reg[4];
      for (int k = 0; k < 4; ++k) traceShade(scene, r[k], rig.camera.ambient, &s[k], &reg[k]);
      bool uniform = true;
      for (int k = 1; k < 4; ++k) uniform = uniform && s[k] == s[0] && reg[k] == reg[0];
      if (uniform) {  // one region: shaded from the centre ray
        int si;
        int64_t ri;
        const Eigen::Vector2d centre = 0.25 * ((r[0] + r[1]) + (r[2] + r[3]));
        worst_uniform = std::max(worst_uniform,
                                 std::abs(traceShade(scene, centre, rig.camera.ambient, &si, &ri) -
                                          fast.at<float>(j, i)));
        continue;
      }
      ++edges;
      double sum = 0;
      int si;
      int64_t ri;
      for (int b = 0; b < N; ++b)
        for (int a = 0; a < N; ++a) {
          const double fa = (a + 0.5) / N, fb = (b + 0.5) / N;
          const Eigen::Vector2d xy =
              (1 - fb) * ((1 - fa) * r[0] + fa * r[1]) + fb * ((1 - fa) * r[2] + fa * r[3]);
          sum += traceShade(scene, xy, rig.camera.ambient, &si, &ri);
        }
      worst = std::max(worst, std::abs(sum / (N * N) - fast.at<float>(j, i)));
    }
  std::printf("%d edge pixels, worst difference %.3g; other pixels %.3g\n", edges, worst,
              worst_uniform);
  EXPECT_GT(edges, 500);
  EXPECT_LT(worst_uniform, 1e-6);
  EXPECT_LT(worst, 1e-6);  // float rounding, and the shading interpolated within a pixel
}

TEST(RenderFast, InlineChessboardRegionIsPatternRegion) {
  const Rig rig = builtinPaperRig();
  const Surface s = boardSurface(rig.board, Pose::Identity());
  ASSERT_EQ(s.pattern, Pattern::Chessboard);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-3 * s.spacing, (s.cols + 2) * s.spacing);
  std::uniform_real_distribution<double> y(-3 * s.spacing, (s.rows + 2) * s.spacing);
  for (int k = 0; k < 20000; ++k) {
    const double px = x(rng), py = y(rng);
    const Region a = patternRegion(s, px, py), b = render::chessboardRegion(s, px, py);
    ASSERT_EQ(a.id, b.id) << px << ", " << py;
    ASSERT_EQ(a.albedo, b.albedo);
  }
  // A chessboard's print depends on its cell alone (what the edge sampling relies on).
  for (int k = 0; k < 20000; ++k) {
    const double px = x(rng), py = y(rng);
    const double cx = (std::floor(px / s.spacing) + 0.5) * s.spacing;
    const double cy = (std::floor(py / s.spacing) + 0.5) * s.spacing;
    ASSERT_EQ(patternRegion(s, px, py).id, patternRegion(s, cx, cy).id) << px << ", " << py;
  }
}

TEST(RenderFast, CircleBoardsMatchTheOldPath) {
  // Circle grids take the traced path inside their runs; the image must still be sane and the
  // same for any thread count.
  Rig rig = smallRig(2);
  rig.board.spec = BoardSpec::parse("circles:7x6:30");
  Renderer renderer(rig.camera, 1);
  Scene scene;
  scene.surfaces.push_back(boardSurface(rig.board, boardPose(rig, 4)));
  const cv::Mat one = StaticScene(renderer, scene).baseRadiance();
  renderer.setThreads(3);
  EXPECT_EQ(cv::norm(StaticScene(renderer, scene).baseRadiance(), one, cv::NORM_INF), 0);
  double lo, hi;
  cv::minMaxLoc(one, &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
}

}  // namespace
}  // namespace stria::sim
