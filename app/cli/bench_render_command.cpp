// `stria bench render`: the virtual camera's rendering speed.
#include <cstdio>
#include <stdexcept>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/ops/bench_render.h"

namespace stria::cli {

int runBenchRender(Args& args) {
  ops::RenderBenchOptions o;
  o.rig = rigOption(args);
  o.frames = static_cast<int>(args.integer("--frames", o.frames));
  o.threads = static_cast<int>(args.integer("--threads", o.threads));
  const bool json = args.flag("--json");
  args.finish();
  try {
    o.check();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const ops::RenderBenchResult r = ops::measureRenderSpeed(o);
  if (json) {
    printJson({{"fps", r.fps},
               {"board_fps", r.board_fps},
               {"fps_1_thread", r.fps_1_thread},
               {"limit_fps", r.limit_fps},
               {"ratio", r.ratio},
               {"frame_cpu_ms", r.frame_cpu_ms},
               {"frame_cpu_ms_1_thread", r.frame_cpu_ms_1_thread},
               {"limit_cpu_ms", r.limit_cpu_ms},
               {"load_average", r.load_average},
               {"width", r.width},
               {"height", r.height},
               {"threads", r.threads},
               {"frames", r.frames},
               {"rig", o.rig.name}});
    return 0;
  }
  std::printf("virtual camera of rig '%s', %dx%d, fastest of %d frames:\n", o.rig.name.c_str(),
              r.width, r.height, r.frames);
  std::printf("  %-44s %8.1f frames/s\n",
              ("board + table + prism, " + std::to_string(r.threads) + " threads").c_str(), r.fps);
  std::printf("  %-44s %8.1f frames/s\n",
              ("board alone, " + std::to_string(r.threads) + " threads").c_str(), r.board_fps);
  std::printf("  %-44s %8.1f frames/s\n", "board + table + prism, 1 thread", r.fps_1_thread);
  std::printf(
      "  %-44s %8.1f frames/s\n",
      ("floor (one plane, one shade a pixel), " + std::to_string(r.threads) + " threads").c_str(),
      r.limit_fps);
  std::printf("  %-44s %8.2f\n", "ratio (fps / floor)", r.ratio);
  std::printf("  CPU time a frame: %.1f ms on %d threads, %.1f ms on 1 thread, floor %.1f ms\n",
              r.frame_cpu_ms, r.threads, r.frame_cpu_ms_1_thread, r.limit_cpu_ms);
  std::printf("  machine load while measured: %.2f (other work slows the frames/s above)\n",
              r.load_average);
  return 0;
}

}  // namespace stria::cli
