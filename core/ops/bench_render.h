#pragma once
// `stria bench render`: the virtual camera's rendering speed on the rig's own camera (the
// paper rig: 1280x1024): the board frame, the frame with the board over the table and prism,
// and that frame's floor (one ray-plane intersection and one shade per pixel).
#include "core/sim/rig.h"

namespace stria::ops {

struct RenderBenchOptions {
  sim::Rig rig = sim::builtinPaperRig();
  int frames = 10;     // frames rendered per measurement (the fastest counts)
  int threads = 2;     // for fps, board_fps and limit_fps
  void check() const;  // throws std::invalid_argument
};

struct RenderBenchResult {
  int width = 0, height = 0, threads = 0, frames = 0;
  double fps = 0;           // the board + table + prism frame (radiance, blur, noise, quantized)
  double board_fps = 0;     // the board alone
  double fps_1_thread = 0;  // the board + table + prism frame on one thread
  double limit_fps = 0;     // that frame's floor: one ray-plane intersection, one shade a pixel
  double ratio = 0;         // fps / limit_fps
  // CPU time (all threads) of one frame: what the frame costs without other work on the machine.
  double frame_cpu_ms = 0, frame_cpu_ms_1_thread = 0, limit_cpu_ms = 0;
  double load_average = 0;  // the machine's 1-minute load when measured (other work competes)
};

RenderBenchResult measureRenderSpeed(const RenderBenchOptions& options);

}  // namespace stria::ops
