#pragma once
// HALCON-style consistency check of the pose pairs, before any solve. For stations i, j the
// relative motions A_i^-1 A_j (camera) and B_i^-1 B_j (robot) are conjugate,
// A_i^-1 A_j = Y^-1 (B_i^-1 B_j) Y, so their screw invariants agree whatever X and Y are: the
// rotation angle and the pitch (translation along the screw axis, mm). A pair whose invariants
// differ by more than the tolerance is inconsistent; a pose involved in most of the inconsistent
// pairs it takes part in is named (a wrong robot pose, a mis-detected board, a swapped file).
//
// Tolerances: an absolute floor, or k times a robust (median-based) noise scale estimated from
// all pairs, whichever is larger, so normal noise passes:
//   - angle: scale s_a with median(d_angle^2) = 0.455 s_a^2 (0.455 = median of chi^2 with 1 dof);
//   - pitch: rotation noise tilts the screw axis, which moves the pitch by about the axis'
//     distance r from the origin times the tilt, so a pair's pitch difference has variance
//     s_t^2 + s_a^2 r^2 (r the larger of the camera and robot motion's radius); s_t is found
//     (bisection) so that median(d_pitch^2 / (s_t^2 + s_a^2 r^2)) = 0.455, and each pair gets its
//     own tolerance k * sqrt(s_t^2 + s_a^2 r^2).
// Motions rotating less than small_angle_deg have no defined axis: their translation lengths are
// compared instead of the pitch. Near 180 deg the axis sign is ambiguous: |pitch| is compared.
#include <string>
#include <vector>

#include "core/handeye/problem.h"

namespace stria::handeye {

struct ConsistencyOptions {
  double angle_floor_deg = 0.05;
  double pitch_floor_mm = 0.5;
  double k_sigma = 4;          // tolerance in robust sigmas
  double small_angle_deg = 2;  // below: compare translation lengths instead of pitches
  double min_bad_share = 0.5;  // a pose is named when this share of its pairs is inconsistent
  void check() const;          // throws std::invalid_argument naming the bad field
};

struct PairCheck {
  int i = 0, j = 0;           // station indices, i < j
  double angle_diff_deg = 0;  // angle(A_i^-1 A_j) - angle(B_i^-1 B_j)
  double pitch_diff_mm = 0;   // pitch difference (or translation length difference)
  double pitch_tol_mm = 0;    // this pair's pitch tolerance
  bool consistent = true;
};

struct ConsistencyReport {
  std::vector<PairCheck> pairs;                 // all i < j
  std::vector<std::string> inconsistent_poses;  // names of the offending poses
  double angle_tol_deg = 0;
  double pitch_tol_mm = 0;  // median of the pairs' pitch tolerances
};

// Throws std::invalid_argument for a malformed problem or options.
ConsistencyReport checkConsistency(const Problem& problem, const ConsistencyOptions& options = {});

// "pose_003-pose_007" for every inconsistent pair (for JSON reports).
std::vector<std::string> inconsistentPairNames(const Problem& problem,
                                               const ConsistencyReport& report);

}  // namespace stria::handeye
