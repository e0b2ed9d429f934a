// Rendering speed of the virtual camera: one 1280x1024 frame of the paper rig with the board
// (radiance, blur, noise, quantisation), on 1 and 2 threads, and a frame after the robot moved
// the board (only the tiles it covers, or covered, rendered again, as the virtual cell does).
// Run: build/release/bin/render_bench (stria bench render measures the same frames).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace {

using namespace stria::sim;

stria::Pose boardPose(const Rig& rig) {
  BoardViewPlanOptions plan;
  plan.views = 1;
  plan.min_distance_mm = 750;
  plan.max_distance_mm = 760;
  return planBoardViews(rig, plan, {})[0];
}

Scene boardScene(const Rig& rig, const stria::Pose& T_cam_board, bool with_objects) {
  Scene scene;
  scene.surfaces.push_back(boardSurface(rig.board, T_cam_board));
  if (with_objects)
    for (const auto& o : rig.objects) addObjectSurfaces(o, rig.camera.T_base_cam.inverse(), scene);
  return scene;
}

void rates(benchmark::State& state, const Rig& rig) {
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["Mpx/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * rig.camera.model.width *
                             rig.camera.model.height / 1e6,
                         benchmark::Counter::kIsRate);
}

// Arg 0: board only; 1: board plus the rig's table and prism. Arg 1: threads.
void BM_RenderBoardFrame(benchmark::State& state) {
  const Rig rig = builtinPaperRig();
  const Renderer renderer(rig.camera, static_cast<int>(state.range(1)));
  const Scene scene = boardScene(rig, boardPose(rig), state.range(0) != 0);
  uint64_t seed = 1;
  for (auto _ : state) {
    cv::Mat image = renderer.render(scene, seed++);
    benchmark::DoNotOptimize(image.data);
  }
  rates(state, rig);
}
BENCHMARK(BM_RenderBoardFrame)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 2})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The board moved 5 mm between frames over the table and prism, on 2 threads: what a grab after
// a robot move costs in the virtual cell.
void BM_FrameAfterMove(benchmark::State& state) {
  const Rig rig = builtinPaperRig();
  const Renderer renderer(rig.camera, 2);
  const stria::Pose T = boardPose(rig);
  StaticScene previous(renderer, boardScene(rig, T, true));
  uint64_t seed = 1;
  int step = 0;
  for (auto _ : state) {
    stria::Pose moved = T;
    moved.translation().x() += 5.0 * (++step % 2);
    const StaticScene scene(renderer, boardScene(rig, moved, true), previous);
    cv::Mat image = renderer.expose(scene.baseRadiance(), seed++);
    benchmark::DoNotOptimize(image.data);
    previous = scene;
  }
  rates(state, rig);
}
BENCHMARK(BM_FrameAfterMove)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
