#include "app/cli/demo_report.h"

#include <cstdio>

#include "app/cli/common.h"

namespace stria::cli {

void printHandEyeAccuracy(const ops::HandEyeAccuracy& a) {
  std::printf("\nHand-eye + tool from %d robot poses (%.1f s); against the truth:\n", a.poses,
              a.seconds);
  std::printf("  %-8s %12s %12s %12s %12s   %s\n", "method", "X rot deg", "X trans mm", "Y rot deg",
              "Y trans mm", "own residual RMS (deg, mm)");
  for (const auto& m : a.methods)
    std::printf("  %-8s %12.5f %12.4f %12.5f %12.4f   %.5f, %.4f%s\n", m.method.c_str(),
                m.X_rot_deg, m.X_trans_mm, m.Y_rot_deg, m.Y_trans_mm, m.rms_rot_deg, m.rms_trans_mm,
                m.method == a.chosen ? "  <- saved" : "");
  std::printf("  refined: corner reprojection RMS %.4f px; 1-sigma X (%.3f, %.3f, %.3f) mm\n",
              a.rms_reproj_px, a.std_X.trans_mm.x(), a.std_X.trans_mm.y(), a.std_X.trans_mm.z());
  std::printf("  tool T_flange_tool vs truth: %.4f mm, %.5f deg (includes the board mount error)\n",
              a.tool_trans_mm, a.tool_rot_deg);
  if (!a.inconsistent_poses.empty()) {
    std::printf("  inconsistent poses:");
    for (const auto& n : a.inconsistent_poses) std::printf(" %s", n.c_str());
    std::printf("\n");
  }
}

namespace {

void printCases(const std::vector<ops::PositioningCase>& cases, bool show_target) {
  std::printf("  %-4s %-30s %-29s %-30s %-30s %8s %8s\n", "case",
              show_target ? "target position (x, y, z) mm" : "located vertex (x, y, z) mm",
              "robot orientation (a, b, c)", "theoretical (x, y, z) mm", "vision (x, y, z) mm",
              "error mm", "touch mm");
  for (const auto& c : cases) {
    if (!c.failure.empty()) {
      std::printf("  %-4d FAILED: %.300s\n", c.index, c.failure.c_str());
      continue;
    }
    const auto& o = c.robot_orientation_deg;
    char orient[64];
    if (o.size() == 3)
      std::snprintf(orient, sizeof orient, "(%.3f, %.3f, %.3f)", o[0], o[1], o[2]);
    else
      std::snprintf(orient, sizeof orient, "(%zu values)", o.size());
    std::printf(
        "  %-4d (%8.3f, %8.3f, %8.3f) %-29s (%8.3f, %8.3f, %8.3f) (%8.3f, %8.3f, %8.3f) "
        "%8.3f %8.3f\n",
        c.index, c.target_base.x(), c.target_base.y(), c.target_base.z(), orient,
        c.theoretical_flange.x(), c.theoretical_flange.y(), c.theoretical_flange.z(),
        c.vision_flange.x(), c.vision_flange.y(), c.vision_flange.z(), c.error_mm,
        c.touch_error_mm);
  }
}

nlohmann::json casesJson(const std::vector<ops::PositioningCase>& cases) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& c : cases) {
    if (!c.failure.empty()) {
      a.push_back({{"case", c.index}, {"failure", c.failure}, {"error_mm", nullptr}});
      continue;
    }
    a.push_back({{"case", c.index},
                 {"target_position_mm", vec3Json(c.target_base)},
                 {"true_vertex_mm", vec3Json(c.target_true_base)},
                 {"vertex_error_mm", c.vertex_error_mm},
                 {"commanded_orientation", c.orientation},
                 {"robot_orientation_deg", c.robot_orientation_deg},
                 {"theoretical_position_mm", vec3Json(c.theoretical_flange)},
                 {"vision_position_mm", vec3Json(c.vision_flange)},
                 {"error_mm", c.error_mm},
                 {"touch_error_mm", c.touch_error_mm}});
    // The calibration's prediction for the case (null with the reason without a covariance).
    a.back()["predicted_error_mm"] =
        c.predicted_error_mm ? nlohmann::json(*c.predicted_error_mm) : nlohmann::json(nullptr);
    a.back()["predicted_error_largest"] = c.predicted_error_largest;
    if (!c.predicted_error_reason.empty())
      a.back()["predicted_error_reason"] = c.predicted_error_reason;
  }
  return a;
}

}  // namespace

void printPositioning(const ops::PositioningReport& r) {
  std::printf("\nTable 1: multi-position positioning (prism at 6 places; orientation %s, deg)\n",
              r.convention.c_str());
  printCases(r.multi_position, true);
  std::printf("\nTable 2: multi-angle positioning (one place, 6 tool orientations)\n");
  printCases(r.multi_angle, true);
  const auto& s = r.summary;
  std::printf(
      "\n  %d cases: error max %.3f mm, mean %.3f mm (paper: 4.27 and 2.8 mm); "
      "touch test max %.3f mm, mean %.3f mm\n",
      s.cases, s.max_error_mm, s.mean_error_mm, s.max_touch_error_mm, s.mean_touch_error_mm);
  if (s.predicted > 0)
    std::printf("  actual / predicted error (RMS over %d cases): %.2f\n", s.predicted,
                s.prediction_ratio);
  std::printf(
      "  error = |vision-guided - theoretical flange position|; theoretical = the\n"
      "  controller's report where the true tool touches the true vertex (taught by hand);\n"
      "  touch = true tool tip to true vertex after moving to the vision-guided pose\n");
}

void addPositioningJson(const ops::PositioningReport& r, nlohmann::json& j) {
  j["multi_position"] = casesJson(r.multi_position);
  j["multi_angle"] = casesJson(r.multi_angle);
  j["touch_error_mm"] = r.summary.max_touch_error_mm;
  j["summary"] = {
      {"cases", r.summary.cases},
      {"failed", r.summary.failed},
      {"max_error_mm", r.summary.max_error_mm},
      {"mean_error_mm", r.summary.mean_error_mm},
      {"max_touch_error_mm", r.summary.max_touch_error_mm},
      {"mean_touch_error_mm", r.summary.mean_touch_error_mm},
      {"orientation_convention", r.convention},
      {"prediction_ratio", r.summary.predicted > 0 ? nlohmann::json(r.summary.prediction_ratio)
                                                   : nlohmann::json(nullptr)},
      {"predicted_cases", r.summary.predicted}};
}

nlohmann::json handEyeAccuracyJson(const ops::HandEyeAccuracy& a) {
  nlohmann::json methods = nlohmann::json::object();
  for (const auto& m : a.methods)
    methods[m.method] = {{"X_rot_error_deg", m.X_rot_deg}, {"X_trans_error_mm", m.X_trans_mm},
                         {"Y_rot_error_deg", m.Y_rot_deg}, {"Y_trans_error_mm", m.Y_trans_mm},
                         {"rot_deg", m.rms_rot_deg},       {"trans_mm", m.rms_trans_mm}};
  return {
      {"poses", a.poses},
      {"method", a.chosen},
      {"methods", methods},
      {"rms_reproj_px", a.rms_reproj_px},
      {"std",
       {{"X", {{"trans_mm", vec3Json(a.std_X.trans_mm)}, {"rot_deg", vec3Json(a.std_X.rot_deg)}}},
        {"Y", {{"trans_mm", vec3Json(a.std_Y.trans_mm)}, {"rot_deg", vec3Json(a.std_Y.rot_deg)}}}}},
      {"tool_error_mm", a.tool_trans_mm},
      {"tool_error_deg", a.tool_rot_deg},
      {"tool_calibration_error_mm", a.tool_calibration_trans_mm},
      {"std_tool",
       {{"trans_mm", vec3Json(a.std_tool.trans_mm)}, {"rot_deg", vec3Json(a.std_tool.rot_deg)}}},
      {"noise",
       {{"image_px", a.sigma_px},
        {"robot_rot_deg", a.robot_rot_deg},
        {"robot_trans_mm", a.robot_trans_mm}}},
      {"inconsistent_poses", a.inconsistent_poses},
      {"seconds", a.seconds}};
}

void printErrorBudget(const ops::ErrorBudget& b) {
  std::printf("\nError budget: the experiments again with one error source off at a time\n");
  std::printf("  %-26s %10s %10s %10s %12s\n", "switched off", "max mm", "mean mm", "touch mm",
              "mean change");
  for (const auto& row : b.rows)
    std::printf("  %-26s %10.3f %10.3f %10.3f %+12.3f\n", row.source.c_str(), row.max_error_mm,
                row.mean_error_mm, row.mean_touch_error_mm,
                row.mean_error_mm - b.rows[0].mean_error_mm);
  std::printf(
      "  (first row: everything on; a source's contribution is how much the mean drops\n"
      "  without it)\n");
}

nlohmann::json errorBudgetJson(const ops::ErrorBudget& b) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : b.rows)
    rows.push_back({{"switched_off", row.source},
                    {"max_error_mm", row.max_error_mm},
                    {"mean_error_mm", row.mean_error_mm},
                    {"mean_touch_error_mm", row.mean_touch_error_mm},
                    {"mean_change_mm", row.mean_error_mm - b.rows[0].mean_error_mm}});
  return rows;
}

}  // namespace stria::cli
