#pragma once
// Rigid transforms. Naming: T_a_b is the pose of frame b in frame a, so p_a = T_a_b * p_b.
#include <Eigen/Geometry>
#include <array>

namespace stria {

using Pose = Eigen::Isometry3d;

// Row-major 4x4 <-> Pose (the 16-number form used in JSON and pose-pair files).
std::array<double, 16> toRowMajor(const Pose& T);
// Throws std::invalid_argument when the rotation block is not orthonormal (tolerance 1e-6)
// or the last row is not 0 0 0 1.
Pose fromRowMajor(const std::array<double, 16>& m);

// Rotation angle (radians) of R_a^-1 R_b, and translation distance (mm).
double rotationDistance(const Pose& a, const Pose& b);
double translationDistance(const Pose& a, const Pose& b);

// Nearest rotation matrix (SVD projection, det = +1).
Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& M);

}  // namespace stria
