#pragma once
// `stria simulate`: renders a session folder from the virtual rig: camera-calibration views with
// the robot holding the board (image + reported flange pose per view), plus ground_truth.yaml.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/geometry/progress.h"
#include "core/sim/rig.h"

namespace stria::ops {

struct SimulateOptions {
  sim::Rig rig;
  std::filesystem::path out_dir;
  uint64_t seed = 1;
  int camera_views = 20;
  bool noise = true;  // false: no sensor noise and no robot repeatability (blur stays)
  void check() const;
};

struct SimulateResult {
  std::filesystem::path session_dir;
  int camera_views = 0;
  double seconds = 0;
};

SimulateResult simulate(const SimulateOptions& options, const Progress& progress = {});

}  // namespace stria::ops
