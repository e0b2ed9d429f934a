#pragma once
// The virtual cell's capture sessions: what an engineer would record with the real cell, written
// to a session folder image by image (docs/session-layout.md), with the truth kept aside.
#include <filesystem>
#include <string>

#include "core/geometry/progress.h"
#include "core/sim/ground_truth.h"
#include "core/sim/renderer.h"
#include "core/sim/rig.h"
#include "core/sim/robot_sim.h"

namespace stria::sim {

struct CaptureContext {
  const Rig& rig;
  const Renderer& renderer;
  RobotSim& robot;
  GroundTruth& truth;
  std::filesystem::path session;
  uint64_t seed = 1;
  bool noise = true;
};

// camera/view_NNN.png + .yaml: the robot holds the board at planned views.
void captureCameraViews(CaptureContext& ctx, int views, const Progress& progress);

struct GalvoCapturePlan {
  int poses = 4;
  int voltages = 11;      // evenly over the rig's voltage range
  double exposure = 0.5;  // relative; laser images are taken darker so the stripe never clips
};
// The voltages the galvo set spans (the widest interval in which the stripe crosses two boards),
// and those of its voltages whose stripe crosses the pattern of fewer than two boards, which the
// calibration will likely skip.
struct GalvoSetCoverage {
  double from_volts = 0, to_volts = 0;
  std::string uncovered;  // e.g. "-5.000 V (1 board), +3.600 V (0 boards)"; empty: none
};
// galvo/pose_NNN/laser_off.png, U_*.png, capture.yaml, pose.yaml: for each board pose the
// laser-off image and one laser-on image per voltage, at voltages evenly over the coverage.
GalvoSetCoverage captureGalvoSet(CaptureContext& ctx, const GalvoCapturePlan& plan,
                                 const Progress& progress);

struct HandEyeCapturePlan {
  int poses = 20;
  double max_rotation_deg = 30;  // board rotations about varied axes, from a central pose
  double min_rotation_deg = 8;
};
// handeye/pose_NNN.png + .yaml (the flange pose as the controller reported it), handeye/
// tool_board.yaml (the board-on-tool mount drawing) and handeye/pairs.yaml: the same poses as a
// pose-pairs file, with T_cam_board measured from each image by a camera whose intrinsics are
// known exactly (as a vendor-calibrated camera would report; the session route instead uses
// Stria's own camera calibration).
void captureHandEyeSet(CaptureContext& ctx, const HandEyeCapturePlan& plan,
                       const Progress& progress);

struct ScanPlan {
  std::string name = "scan_000";
  double from_volts = -5, to_volts = 5;
  int steps = 400;
  double exposure = 0.5;      // relative; with auto_exposure the starting point
  bool auto_exposure = true;  // expose for the surface from test frames (stripe_exposure.h)
  bool laser_off = true;      // also take a laser-off background frame (laser_off.png)
};
// scan/NAME/frame_NNNN.png + scan.yaml: a sweep over the rig's objects (the robot away).
void captureScan(CaptureContext& ctx, const ScanPlan& plan, const Progress& progress);

}  // namespace stria::sim
