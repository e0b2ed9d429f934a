#include "core/ops/error_budget.h"

#include <stdexcept>

#include "core/io/session.h"

namespace stria::ops {

const std::vector<std::string>& errorSources() {
  static const std::vector<std::string> names = {"image noise",           "blur",
                                                 "galvo jitter",          "robot repeatability",
                                                 "robot kinematic error", "board mount error"};
  return names;
}

sim::Rig withoutErrorSource(const sim::Rig& rig, const std::string& source) {
  sim::Rig r = rig;
  if (source == "image noise") {
    r.camera.read_noise_dn = 0;
    r.camera.full_well_electrons = 0;
  } else if (source == "blur") {
    r.camera.blur_sigma_px = 0;
  } else if (source == "galvo jitter") {
    r.galvo.angle_jitter_deg = 0;
  } else if (source == "robot repeatability") {
    r.robot.repeatability_mm = 0;
  } else if (source == "robot kinematic error") {
    r.robot.truth = r.robot.nominal;
  } else if (source == "board mount error") {
    r.robot.T_flange_board = r.robot.T_flange_tool * r.robot.T_tool_board;
  } else {
    throw std::invalid_argument("error budget: unknown error source '" + source + "'");
  }
  return r;
}

ErrorBudget runErrorBudget(const DemoOptions& base, const Progress& progress) {
  base.check();
  if (!base.positioning || base.handeye_poses == 0 || base.galvo_poses == 0)
    throw std::invalid_argument("demo --error-budget needs the positioning experiments");
  ErrorBudget b;
  const auto& sources = errorSources();
  const int runs = static_cast<int>(sources.size()) + 1;
  for (int k = 0; k < runs; ++k) {
    DemoOptions o = base;
    o.cross_validate = false;
    o.work_dir = base.work_dir / viewName("budget", k);
    ErrorBudgetRow row;
    row.source = k == 0 ? "none (all sources on)" : sources[static_cast<size_t>(k - 1)];
    if (k > 0) o.rig = withoutErrorSource(base.rig, row.source);
    const DemoResult r = runDemo(o, scaledProgress(progress, static_cast<double>(k) / runs,
                                                   static_cast<double>(k + 1) / runs));
    row.max_error_mm = r.positioning->summary.max_error_mm;
    row.mean_error_mm = r.positioning->summary.mean_error_mm;
    row.mean_touch_error_mm = r.positioning->summary.mean_touch_error_mm;
    b.rows.push_back(row);
  }
  return b;
}

}  // namespace stria::ops
