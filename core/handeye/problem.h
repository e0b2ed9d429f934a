#pragma once
// The hand-eye problem in one canonical form, X * A_i = B_i * Y, for both mounting setups:
// - eye-to-hand (board on the flange, camera fixed): A_i = T_cam_board_i, B_i = T_base_flange_i,
//   X = T_base_cam, Y = T_flange_board (the paper's Eq. 6);
// - eye-in-hand (camera on the flange, board fixed): T_base_flange_i * X * A_i = Y with
//   X = T_flange_cam, Y = T_base_board, i.e. the canonical form with B_i =
//   inverse(T_base_flange_i).
// Every solver and check in core/handeye works on this form only.
#include <string>
#include <vector>

#include "core/geometry/named_table.h"
#include "core/geometry/transform.h"

namespace stria::handeye {

enum class Setup { EyeToHand, EyeInHand };

// The table of setups (named_table.h): names, parsers and help come from it.
const std::vector<NamedValue<Setup>>& setups();
std::string setupName(Setup setup);  // "eye-to-hand" | "eye-in-hand"
// Case-insensitive, surrounding blanks ignored; throws std::invalid_argument listing the names.
Setup parseSetup(const std::string& name);

// One robot station: the robot's flange pose and the board pose the camera measured there.
struct PosePair {
  std::string name;  // e.g. "pose_003"; empty: "pose_<index>" is used
  Pose T_base_flange = Pose::Identity();
  Pose T_cam_board = Pose::Identity();
};

struct Problem {
  Setup setup = Setup::EyeToHand;
  std::vector<std::string> names;  // one per pair, unique
  std::vector<Pose> A, B;          // canonical X * A_i = B_i * Y
};

// Throws std::invalid_argument on fewer than 3 pairs, a duplicate name, or a pose that is
// not finite or not rigid (message names the pair and the pose).
Problem makeProblem(Setup setup, const std::vector<PosePair>& pairs);

// Throws std::invalid_argument when the problem is malformed (sizes differ, fewer than 3 pairs,
// non-rigid poses). Every solver calls it first.
void checkProblem(const Problem& problem);

// Per pair: how far X * A_i is from B_i * Y.
struct PoseResidual {
  std::string name;
  double rot_deg = 0;     // rotation angle between X*A_i and B_i*Y
  double trans_mm = 0;    // distance between their origins
  double reproj_px = -1;  // corner reprojection RMS of the view; -1 when no image
};
std::vector<PoseResidual> poseResiduals(const Problem& problem, const Pose& X, const Pose& Y);
// Same, with reproj_px filled from `view_rms_px` (one per pair, e.g. Refined::view_rms_px).
std::vector<PoseResidual> poseResiduals(const Problem& problem, const Pose& X, const Pose& Y,
                                        const std::vector<double>& view_rms_px);

struct ResidualRms {
  double rot_deg = 0, trans_mm = 0;
};
ResidualRms residualRms(const std::vector<PoseResidual>& residuals);  // zeros for an empty list

// Throws std::invalid_argument "<what>: ... " when T is not finite or not rigid (tolerance 1e-6
// on R^T R = I, det R > 0, last row 0 0 0 1).
void checkRigid(const Pose& T, const std::string& what);

}  // namespace stria::handeye
