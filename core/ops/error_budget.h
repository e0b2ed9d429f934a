#pragma once
// `stria demo --error-budget`: the whole demo again with each of the rig's error sources switched
// off in turn (image noise, blur, galvo jitter, robot repeatability, robot kinematic error, board
// mount error), so a user sees which one limits the positioning accuracy of a real cell.
#include <string>
#include <vector>

#include "core/ops/demo.h"

namespace stria::ops {

struct ErrorBudgetRow {
  std::string source;  // "none (all sources on)" for the first row
  double max_error_mm = 0, mean_error_mm = 0, mean_touch_error_mm = 0;
};

struct ErrorBudget {
  std::vector<ErrorBudgetRow> rows;  // baseline first, then one row per source switched off
};

// The names of the sources, in the order they are switched off.
const std::vector<std::string>& errorSources();
// A copy of `rig` with `source` switched off. Throws std::invalid_argument for an unknown name.
sim::Rig withoutErrorSource(const sim::Rig& rig, const std::string& source);

// Runs `base` once as given and once per source (work folders work_dir/budget_NN). The
// leave-one-out camera check is skipped in every run (it does not change the result).
ErrorBudget runErrorBudget(const DemoOptions& base, const Progress& progress = {});

}  // namespace stria::ops
