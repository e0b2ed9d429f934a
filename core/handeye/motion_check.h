#pragma once
// Is the robot motion rich enough to determine X and Y? Two robot stations related by a pure
// translation, or all rotations about one axis, leave part of X and Y undetermined (Tsai & Lenz:
// at least two motions with non-parallel rotation axes). Checked on the relative motions
// A_i^-1 A_j (camera) and B_i^-1 B_j (robot) of every pair of stations.
#include <stdexcept>
#include <string>

#include "core/handeye/problem.h"

namespace stria::handeye {

struct HandEyeMotionError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct MotionCheckOptions {
  double min_rotation_deg = 5;     // the largest relative rotation must reach this
  double min_axis_spread_deg = 5;  // some rotation axis must be this far from the common one
  // Relative motions rotating less than this are ignored for the axis spread (axis undefined).
  double min_axis_rotation_deg = 1;
  void check() const;  // throws std::invalid_argument naming the bad field
};

// What checkMotion measured (for reports).
struct MotionStats {
  double max_rotation_deg = 0;  // largest relative rotation (the smaller of camera and robot)
  double axis_spread_deg = 0;   // largest angle of a rotation axis from the principal axis
};
MotionStats motionStats(const Problem& problem, const MotionCheckOptions& options = {});

// Throws HandEyeMotionError (a std::invalid_argument) with a message that says what is wrong and
// what to do: fewer than 3 poses, rotations too small, or rotation axes nearly parallel.
void checkMotion(const Problem& problem, const MotionCheckOptions& options = {});

}  // namespace stria::handeye
