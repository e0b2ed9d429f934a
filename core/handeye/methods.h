#pragma once
// The table of hand-eye methods. Every report, the CLI's --method, its help and the workbench's
// solve page are built from it. A new closed-form method is one entry here plus its solver; the
// refinement (last) starts from the linear solution and needs the views or the pose noise model.
#include <string>
#include <vector>

#include "core/handeye/method.h"
#include "core/handeye/problem.h"
#include "core/handeye/solution.h"

namespace stria::handeye {

struct MethodInfo {
  Method value;
  const char* name;   // in files, JSON and --method: "linear", "shah", "li", "refined"
  const char* label;  // column header in the workbench (translated there)
  const char* summary;
  // Closed-form solver; nullptr for the refinement.
  Solution (*solve)(const Problem& problem);
};

const std::vector<MethodInfo>& methods();
const char* methodName(Method method);
// Throws std::invalid_argument "--method must be linear, shah, li or refined (got 'x')".
Method parseMethod(const std::string& name);

}  // namespace stria::handeye
