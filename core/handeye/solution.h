#pragma once
// A hand-eye estimate in the canonical form X * A_i = B_i * Y (see problem.h for what X and Y
// are in each setup).
#include <string>

#include "core/geometry/transform.h"

namespace stria::handeye {

struct Solution {
  std::string method;  // "linear", "opencv-shah", "opencv-li", "refine-pairs", "refine-images"
  Pose X = Pose::Identity(), Y = Pose::Identity();
};

}  // namespace stria::handeye
