#pragma once
// `stria simulate`: renders a session folder from the virtual rig as an engineer would capture
// it with the real cell: camera-calibration views (the robot holding the board), the galvo
// calibration set (laser-off + laser-on images per board pose), the hand-eye set (board on the
// tool at varied orientations, with pose files and a pose-pairs file), a scan sweep of the rig's
// objects, and ground_truth.yaml beside them. A rig with a fixed line laser (`galvo: none`)
// gets a laser/ set instead of the galvo set, and plain plates under the line (scan/plate_NNN,
// one frame each) instead of the sweep.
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
  int camera_views = 20;  // 0 skips the camera set
  int galvo_poses = 4;    // 0 skips the galvo set (a fixed laser's: the laser set)
  int galvo_voltages = 11;
  int handeye_poses = 20;  // 0 skips the hand-eye set
  int scan_steps = 400;    // 0 skips the scan (a fixed laser: the plates; any other value: 3)
  bool noise = true;  // false: no sensor noise, robot repeatability or galvo jitter (blur stays)
  void check() const;
};

struct SimulateResult {
  std::filesystem::path session_dir;
  int camera_views = 0;
  int galvo_images = 0;
  int handeye_poses = 0;
  int scan_frames = 0;
  // The galvo set's voltages span this interval (where the stripe crosses two boards);
  // `galvo_uncovered` names its voltages whose stripe crosses fewer than two boards' patterns.
  double galvo_from_volts = 0, galvo_to_volts = 0;
  std::string galvo_uncovered;
  int laser_images = 0;  // fixed laser: the laser set's images
  int plates = 0;        // fixed laser: plate captures
  double seconds = 0;
};

SimulateResult simulate(const SimulateOptions& options, const Progress& progress = {});

}  // namespace stria::ops
