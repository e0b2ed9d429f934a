#pragma once
// A hand-eye estimate in the canonical form X * A_i = B_i * Y (see problem.h for what X and Y
// are in each setup).
#include "core/geometry/transform.h"
#include "core/handeye/method.h"

namespace stria::handeye {

struct Solution {
  Method method = Method::Linear;  // which method of the table (methods.h) produced it
  Pose X = Pose::Identity(), Y = Pose::Identity();
};

}  // namespace stria::handeye
