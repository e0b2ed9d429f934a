#pragma once
// `stria calibrate laser`: one fixed laser plane (a line laser without a galvo, the common
// sheet-of-light sensor) from m >= 2 board poses, each a laser-off and a laser-on image: board
// pose from the laser-off image, stripe centres on the board from the laser-on image (minus the
// laser-off image), camera rays intersected with the board plane, one robust plane (RANSAC, then
// least squares on the inliers) through the points of all poses.
//
// `stria scan` triangulates with the saved plane (ops/scan.h) when the file has no galvo section.
//
// Input, in this order: DIR/laser/pose_NNN/capture.yaml (the laser capture set: the galvo
// layout, docs/session-layout.md, with one laser-on image per pose; its voltage is ignored), or
// DIR/galvo/ when every pose folder holds images at one and the same voltage.
//
// Uncertainty: the least-squares plane's, from its inlier points taken as independent with the
// fit's RMS as their noise: the normal's direction (1 sigma about the in-plane axis of least
// spread) and the offset at the points' centroid. Neighbouring stripe points are correlated, so
// this is a lower bound.
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/fit.h"
#include "core/geometry/progress.h"
#include "core/io/laser_capture.h"
#include "core/stripe/laser_channel.h"
#include "core/stripe/stripe.h"

namespace stria::ops {

struct CalibrateLaserOptions {
  std::filesystem::path calib;    // calibration file with a camera section
  std::filesystem::path session;  // session folder with laser/ (or galvo/ at one voltage)
  std::filesystem::path out;      // calibration file to write (may equal calib)
  double inlier_threshold_mm = 0.5;
  LaserChannel channel = LaserChannel::Auto;  // colour images (see calibrate_galvo.h)
  StripeOptions stripe;                       // mask is set per board pose
  void check() const;                         // throws std::invalid_argument naming the option
};

struct CalibrateLaserResult {
  Plane plane;  // camera frame, n . x + d = 0 (the file and JSON give d_mm = -d: n . x = d_mm)
  double rms_mm = 0;
  double std_angle_deg = 0, std_offset_mm = 0;
  int poses_used = 0;
  int points = 0, inliers = 0;
  std::string source;                      // "laser" or "galvo" (the folder read)
  std::vector<std::string> skipped_poses;  // "pose_003: board not found in laser_off.png"
  std::vector<std::string> channels;       // mono, red, green, blue, gray (once each)
  double seconds = 0;
};

CalibrateLaserResult calibrateLaserFromSession(const CalibrateLaserOptions& options,
                                               const Progress& progress = {});

}  // namespace stria::ops
