#pragma once
// The paper's two-step linear hand-eye solution (Xie et al. 2016, Sec. 3.2, Eq. 6-9).
// Rotation: R_X R_A_i = R_B_i R_Y for all i, written with the Kronecker identities
//   vec(R_X R_A) = (R_A^T (x) I) vec(R_X),  vec(R_B R_Y) = (I (x) R_B) vec(R_Y)
// as a homogeneous 9N x 18 system whose null vector (smallest right singular vector) holds
// vec(R_X) and vec(R_Y) up to one common scale; the scale is chosen so det(R_X) = 1 (which fixes
// the sign) and each block is projected onto the nearest rotation (SVD).
// Translation: R_X t_A_i + t_X = R_B_i t_Y + t_B_i for all i, linear least squares for t_X, t_Y.
#include "core/handeye/problem.h"
#include "core/handeye/solution.h"

namespace stria::handeye {

// Throws std::invalid_argument for a malformed problem (checkProblem); does not check the
// motion (call checkMotion first for a user-facing error on degenerate data).
Solution solveLinear(const Problem& problem);

}  // namespace stria::handeye
