#include "core/ops/bench_render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <vector>

#include "core/sim/render_parallel.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace stria::ops {

namespace {

using Clock = std::chrono::steady_clock;

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The fastest of `frames` runs, in seconds: the run least disturbed by other work. `cpu`: the
// least CPU time (all threads) a run took, in milliseconds.
template <class F>
double fastest(int frames, double* cpu_ms, F&& f) {
  double best = std::numeric_limits<double>::infinity();
  *cpu_ms = std::numeric_limits<double>::infinity();
  for (int k = 0; k < frames; ++k) {
    const double c0 = processCpuSeconds();
    const auto t0 = Clock::now();
    f(k);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    *cpu_ms = std::min(*cpu_ms, 1e3 * (processCpuSeconds() - c0));
  }
  return best;
}

}  // namespace

void RenderBenchOptions::check() const {
  if (frames < 1) throw std::invalid_argument("bench render: frames must be >= 1");
  if (threads < 1 || threads > 256)
    throw std::invalid_argument("bench render: threads must be in [1, 256]");
}

RenderBenchResult measureRenderSpeed(const RenderBenchOptions& o) {
  o.check();
  const sim::Rig& rig = o.rig;
  // The board square to the camera's view at 750 mm, as in the camera wizard's first views.
  sim::BoardViewPlanOptions plan;
  plan.views = 1;
  plan.min_distance_mm = 750;
  plan.max_distance_mm = 760;
  const auto poses = sim::planBoardViews(rig, plan, {});
  if (poses.empty()) throw std::runtime_error("bench render: no board view on rig " + rig.name);
  sim::Scene board, full;
  board.surfaces.push_back(sim::boardSurface(rig.board, poses[0]));
  full = board;
  const Pose T_cam_base = rig.camera.T_base_cam.inverse();
  for (const auto& obj : rig.objects) sim::addObjectSurfaces(obj, T_cam_base, full);

  sim::Renderer renderer(rig.camera, o.threads);
  RenderBenchResult r;
  r.width = rig.camera.model.width;
  r.height = rig.camera.model.height;
  r.threads = o.threads;
  r.frames = o.frames;
  uint64_t seed = 1;
  cv::Mat image;
  renderer.render(full, seed++);  // warm-up
  r.fps =
      1.0 / fastest(o.frames, &r.frame_cpu_ms, [&](int) { image = renderer.render(full, seed++); });
  double board_cpu = 0;
  r.board_fps =
      1.0 / fastest(o.frames, &board_cpu, [&](int) { image = renderer.render(board, seed++); });
  renderer.setThreads(1);
  r.fps_1_thread = 1.0 / fastest(std::max(1, o.frames / 2), &r.frame_cpu_ms_1_thread,
                                 [&](int) { image = renderer.render(full, seed++); });

  // The floor: per pixel one precomputed ray, one intersection with the plane of the table (or
  // of the board when the rig has no objects) and one shade, on the same threads.
  const sim::Surface& plane = full.surfaces.size() > 1 ? full.surfaces[1] : full.surfaces[0];
  const Eigen::Vector3d n = plane.T_cam_surface.linear().col(2);
  const double n_dot_o = n.dot(plane.T_cam_surface.translation());
  const int W = r.width, H = r.height;
  const auto& corners = renderer.cornerRays();
  std::vector<Eigen::Vector3f> rays(static_cast<size_t>(W) * H);  // x, y, 1 / |(x, y, 1)|
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const size_t c = static_cast<size_t>(j) * (W + 1) + i;
      const Eigen::Vector2d xy =
          0.25 * ((corners[c] + corners[c + 1]) + (corners[c + W + 1] + corners[c + W + 2]));
      rays[static_cast<size_t>(j) * W + i] =
          Eigen::Vector3f(static_cast<float>(xy.x()), static_cast<float>(xy.y()),
                          static_cast<float>(1.0 / std::sqrt(xy.squaredNorm() + 1)));
    }
  cv::Mat radiance(H, W, CV_32F);
  const double ambient = rig.camera.ambient, albedo = plane.albedo;
  r.limit_fps =
      1.0 / fastest(o.frames, &r.limit_cpu_ms, [&](int) {
        sim::parallelChunks(H, 32, o.threads, [&](int j0, int j1) {
          for (int j = j0; j < j1; ++j) {
            float* row = radiance.ptr<float>(j);
            const Eigen::Vector3f* ray = &rays[static_cast<size_t>(j) * W];
            for (int i = 0; i < W; ++i) {
              const double denom = n.x() * ray[i].x() + n.y() * ray[i].y() + n.z();
              const double t = n_dot_o / denom;
              row[i] = t > 0
                           ? static_cast<float>(
                                 albedo * (ambient + (1 - ambient) * std::abs(denom) * ray[i].z()))
                           : 0.02f;
            }
          }
        });
      });
  r.ratio = r.fps / r.limit_fps;
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) r.load_average = load[0];
  return r;
}

}  // namespace stria::ops
