#pragma once
// Robot orientation conventions, always named (never an unnamed "rpy"). Angles are radians here;
// the UI converts to degrees when conventionUsesAngles() says so.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/geometry/named_table.h"
#include "core/geometry/transform.h"

namespace stria {

enum class RotationConvention {
  KukaABC,         // A, B, C: ZYX intrinsic, R = Rz(A) * Ry(B) * Rx(C)
  FanucWPR,        // W, P, R: XYZ fixed (extrinsic), R = Rz(R) * Ry(P) * Rx(W)
  ZYZ,             // a, b, c: ZYZ Euler intrinsic, R = Rz(a) * Ry(b) * Rz(c)
  QuaternionWXYZ,  // w, x, y, z (ABB); normalised on input
  RotationVector,  // rx, ry, rz = axis * angle (UR)
};

// Rotation from the convention's values (radians). Throws std::invalid_argument on a wrong value
// count, a non-finite value or a zero quaternion.
Eigen::Matrix3d rotationFromValues(RotationConvention convention,
                                   const std::vector<double>& values);

// Canonical values for R (throws std::invalid_argument when R is not a rotation within 1e-6):
// - KukaABC: A, C in (-pi, pi], B in [-pi/2, pi/2]. At gimbal lock (cos B < 1e-10) C = 0.
// - FanucWPR: same solution as KukaABC, reported as W = C, P = B, R = A (so W = 0 at lock).
// - ZYZ: a, c in (-pi, pi], b in [0, pi]. At gimbal lock (sin b < 1e-10) c = 0.
// - QuaternionWXYZ: unit, w >= 0; when w == 0 the first non-zero of x, y, z is positive.
// - RotationVector: angle in [0, pi]; at exactly pi the axis sign follows the quaternion rule.
// Every result reproduces R through rotationFromValues (also near gimbal lock).
std::vector<double> valuesFromRotation(RotationConvention convention, const Eigen::Matrix3d& R);

// "kuka-abc", "fanuc-wpr", "zyz", "quat-wxyz", "rotvec" (case-insensitive, surrounding blanks
// ignored). Throws std::invalid_argument listing the valid names.
RotationConvention parseRotationConvention(const std::string& name);
// The table they come from, in the order above (named_table.h).
const std::vector<NamedValue<RotationConvention>>& rotationConventions();
std::string conventionName(RotationConvention convention);
int valueCount(RotationConvention convention);
// True when the values are angles (shown in degrees in the UI): all but the quaternion.
bool conventionUsesAngles(RotationConvention convention);

// Pose from a robot controller's x, y, z (mm) and orientation values.
Pose poseFromXYZValues(RotationConvention convention, double x, double y, double z,
                       const std::vector<double>& values);

}  // namespace stria
