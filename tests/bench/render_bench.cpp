// Rendering speed of the virtual camera: one 1280x1024 frame of the paper rig with the board,
// on one core (cv::setNumThreads(1)). Run: build/release/bin/render_bench
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace {

using namespace stria::sim;

Scene boardScene(const Rig& rig, bool with_objects) {
  BoardViewPlanOptions plan;
  plan.views = 1;
  plan.min_distance_mm = 750;
  plan.max_distance_mm = 760;
  const auto poses = planBoardViews(rig, plan, {});
  Scene scene;
  scene.surfaces.push_back(boardSurface(rig.board, poses[0]));
  if (with_objects)
    for (const auto& o : rig.objects) addObjectSurfaces(o, rig.camera.T_base_cam.inverse(), scene);
  return scene;
}

void BM_RenderBoardFrame(benchmark::State& state) {
  cv::setNumThreads(1);
  const Rig rig = builtinPaperRig();
  const Renderer renderer(rig.camera);
  const Scene scene = boardScene(rig, state.range(0) != 0);
  uint64_t seed = 1;
  for (auto _ : state) {
    cv::Mat image = renderer.render(scene, seed++);
    benchmark::DoNotOptimize(image.data);
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["Mpx/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * rig.camera.model.width *
                             rig.camera.model.height / 1e6,
                         benchmark::Counter::kIsRate);
}
// Arg 0: board only; 1: board plus the rig's table and prism.
BENCHMARK(BM_RenderBoardFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
