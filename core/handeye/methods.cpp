#include "core/handeye/methods.h"

#include "core/geometry/named_table.h"
#include "core/handeye/linear_solver.h"
#include "core/handeye/opencv_solvers.h"

namespace stria::handeye {

const std::vector<MethodInfo>& methods() {
  static const std::vector<MethodInfo> table = {
      {Method::Linear, "linear", QT_TRANSLATE_NOOP("stria::handeye::Method", "Linear (paper)"),
       "the paper's two-step linear solution (Eq. 6-9)", &solveLinear},
      {Method::Shah, "shah", QT_TRANSLATE_NOOP("stria::handeye::Method", "SHAH"),
       "OpenCV's calibrateRobotWorldHandEye, Shah 2013",
       [](const Problem& p) { return solveOpenCv(p, OpenCvMethod::Shah); }},
      {Method::Li, "li", QT_TRANSLATE_NOOP("stria::handeye::Method", "LI"),
       "OpenCV's calibrateRobotWorldHandEye, Li 2010",
       [](const Problem& p) { return solveOpenCv(p, OpenCvMethod::Li); }},
      {Method::Refined, "refined", QT_TRANSLATE_NOOP("stria::handeye::Method", "Refined"),
       "corner reprojection over all views (images), or maximum likelihood over both poses' "
       "noise (pose pairs), from the linear solution",
       nullptr},
  };
  return table;
}

const char* methodName(Method method) { return tableName(methods(), method); }

Method parseMethod(const std::string& name) { return tableParse(methods(), name, "--method"); }

}  // namespace stria::handeye
