#pragma once
// Chooses where the robot holds the board for camera-calibration views: board centres spread
// over a jittered grid of the image, distances around the working distance, tilts up to
// max_tilt_deg about varied axes, all fully visible and reachable.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/geometry/transform.h"
#include "core/sim/rig.h"

namespace stria::sim {

struct BoardViewPlanOptions {
  int views = 20;
  double min_distance_mm = 780, max_distance_mm = 1000;
  double min_tilt_deg = 10, max_tilt_deg = 45;
  double max_inplane_deg = 25;
  double image_margin_px = 8;
  uint64_t seed = 1;
};

// `feasible(T_cam_board)` adds the caller's checks (robot reach). Throws when a view cannot be
// placed after many attempts.
std::vector<Pose> planBoardViews(const Rig& rig, const BoardViewPlanOptions& options,
                                 const std::function<bool(const Pose&)>& feasible);

// The board's outline corners (the printed plate) in the board frame.
std::vector<Eigen::Vector3d> boardOutline(const SimBoard& board);
// True when the whole board outline projects inside the image with `margin_px` to spare and the
// printed face is towards the camera.
bool boardFullyVisible(const Rig& rig, const Pose& T_cam_board, double margin_px);

}  // namespace stria::sim
