#pragma once
// OpenCV's robot-world/hand-eye solvers (cv::calibrateRobotWorldHandEye: Shah 2013, Li 2010) on
// the canonical problem. OpenCV solves A'_i X' = Z' B'_i with, in its naming, A' = cTw
// (R_world2cam), X' = wTb (R_base2world), Z' = cTg (R_gripper2cam), B' = gTb (R_base2gripper).
// Inverting the canonical X A_i = B_i Y gives A_i^-1 X^-1 = Y^-1 B_i^-1, so we pass
// A' = A_i^-1 and B' = B_i^-1 and read X = inverse(X'), Y = inverse(Z').
// Poses are handed to OpenCV in metres (the unit of OpenCV's own tests; LI's joint linear system
// mixes rotation and translation rows, so its result depends on the unit, and metres balance the
// two for robot-sized rigs) and converted back to millimetres.
#include "core/handeye/problem.h"
#include "core/handeye/solution.h"

namespace stria::handeye {

enum class OpenCvMethod { Shah, Li };

std::string openCvMethodName(OpenCvMethod method);  // "opencv-shah" | "opencv-li"

// Throws std::invalid_argument for a malformed problem, std::runtime_error when OpenCV fails.
Solution solveOpenCv(const Problem& problem, OpenCvMethod method);

}  // namespace stria::handeye
