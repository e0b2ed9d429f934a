#pragma once
// The hand-eye and positioning parts of `stria demo`'s report: the paper's Tables 1 and 2 in
// text, and their JSON.
#include <nlohmann/json.hpp>

#include "core/ops/demo.h"
#include "core/ops/error_budget.h"

namespace stria::cli {

void printHandEyeAccuracy(const ops::HandEyeAccuracy& a);
void printPositioning(const ops::PositioningReport& r);
void printErrorBudget(const ops::ErrorBudget& b);
nlohmann::json handEyeAccuracyJson(const ops::HandEyeAccuracy& a);
// multi_position, multi_angle, touch_error_mm, summary (merged into the demo's JSON).
void addPositioningJson(const ops::PositioningReport& r, nlohmann::json& j);
nlohmann::json errorBudgetJson(const ops::ErrorBudget& b);

}  // namespace stria::cli
