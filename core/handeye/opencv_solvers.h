#pragma once
// OpenCV's robot-world/hand-eye solvers (cv::calibrateRobotWorldHandEye) on the canonical problem.
// OpenCV solves A'_i X' = Z' B'_i with A' = T_world_cam... in its naming: A' = cTw (world2cam),
// X' = wTb (base2world), Z' = cTg (gripper2cam), B' = gTb (base2gripper). Inverting the canonical
// X A_i = B_i Y gives A_i^-1 X^-1 = Y^-1 B_i^-1, so A' = A_i^-1, B' = B_i^-1, and
// X = inverse(X'), Y = inverse(Z').
// Poses are handed to OpenCV in metres (OpenCV's own tests use metres; Li's joint linear system
// mixes rotation and translation rows, so its result depends on the unit) and converted back.
#include "core/handeye/problem.h"
#include "core/handeye/solution.h"

namespace stria::handeye {

enum class OpenCvMethod { Shah, Li };

std::string openCvMethodName(OpenCvMethod method);  // "opencv-shah" | "opencv-li"

// Throws std::invalid_argument for a malformed problem, std::runtime_error when OpenCV fails.
Solution solveOpenCv(const Problem& problem, OpenCvMethod method);

}  // namespace stria::handeye
