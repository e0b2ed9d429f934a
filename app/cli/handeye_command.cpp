#include <cmath>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/ops/calibrate_handeye.h"
#include "core/ops/provenance.h"

namespace stria::cli {
namespace {

void printPose(const char* name, const Pose& T) {
  const Eigen::Vector3d t = T.translation();
  const Eigen::AngleAxisd aa(T.linear());
  std::printf(
      "  %-15s t = (%10.3f, %10.3f, %10.3f) mm, rotation %8.4f deg about (%.4f, %.4f, "
      "%.4f)\n",
      name, t.x(), t.y(), t.z(), aa.angle() * 180 / M_PI, aa.axis().x(), aa.axis().y(),
      aa.axis().z());
}

}  // namespace

int runCalibrateHandEye(Args& args) {
  ops::CalibrateHandEyeOptions o;
  if (auto v = args.value("--session")) o.session = *v;
  if (auto v = args.value("--pairs")) o.pairs_file = *v;
  if (auto v = args.value("--calib")) o.calib = *v;
  if (auto v = args.value("--setup")) o.setup = *v;
  if (auto v = args.value("--method")) o.method = *v;
  if (auto v = args.value("--tool-board")) o.tool_board = *v;
  o.out = args.required("--out");
  o.robust = args.flag("--robust");
  o.cross_validate = args.flag("--cross-validate");
  if (auto v = args.value("--tool-board-sigma")) {
    const auto comma = v->find(',');
    try {
      if (comma == std::string::npos) throw std::invalid_argument("");
      o.tool_board_sigma_mm = std::stod(v->substr(0, comma));
      o.tool_board_sigma_deg = std::stod(v->substr(comma + 1));
    } catch (const std::exception&) {
      throw UsageError("calibrate handeye: --tool-board-sigma takes MM,DEG (got '" + *v + "')");
    }
  }
  const bool json = args.flag("--json");
  args.finish();
  checkUsage(o);
  const auto r = ops::calibrateHandEyeWithProvenance(o, terminalProgress(json));
  const bool e2h = r.setup == "eye-to-hand";
  // The log lines on stderr, in both output modes.
  if (r.rotation_corrections > 0)
    std::fprintf(stderr,
                 "calibrate handeye: re-orthonormalized %d rotation block%s of '%s' (nearest "
                 "rotation); largest correction %.2e at %s\n",
                 r.rotation_corrections, r.rotation_corrections == 1 ? "" : "s",
                 o.pairs_file.c_str(), r.rotation_corrections_max,
                 r.rotation_correction_key.c_str());
  if (!r.unit_warning.empty())
    std::fprintf(stderr, "calibrate handeye: WARNING %s\n", r.unit_warning.c_str());
  if (r.likely_mistake)
    std::fprintf(stderr, "calibrate handeye: WARNING %s\n", r.likely_mistake->message.c_str());
  if (json) {
    nlohmann::json j;
    j["setup"] = r.setup;
    j["method"] = r.method;
    j["X"] = rowMajorJson(r.chosen.X);
    j["Y"] = rowMajorJson(r.chosen.Y);
    j["X_is"] = e2h ? "T_base_cam" : "T_flange_cam";
    j["Y_is"] = e2h ? "T_flange_board" : "T_base_board";
    j["poses_used"] = r.poses_used;
    j["methods"] = nlohmann::json::object();
    for (const auto& m : r.methods)
      j["methods"][m.method] = {{"X", rowMajorJson(m.solution.X)},
                                {"Y", rowMajorJson(m.solution.Y)},
                                {"rot_deg", m.rms.rot_deg},
                                {"trans_mm", m.rms.trans_mm}};
    j["std"] = {{"X",
                 {{"trans_mm", vec3Json(r.refined.std_X.trans_mm)},
                  {"rot_deg", vec3Json(r.refined.std_X.rot_deg)}}},
                {"Y",
                 {{"trans_mm", vec3Json(r.refined.std_Y.trans_mm)},
                  {"rot_deg", vec3Json(r.refined.std_Y.rot_deg)}}}};
    // The tool's std and the noise the refinement estimated from the data (issue 17).
    if (r.tool_covariance)
      j["std"]["tool"] = {{"trans_mm", vec3Json(r.std_tool.trans_mm)},
                          {"rot_deg", vec3Json(r.std_tool.rot_deg)}};
    j["noise"] = {{"image_px", r.refined.sigma_px},
                  {"robot_rot_deg", r.refined.sigmas_used.rot_B_rad * 180 / M_PI},
                  {"robot_trans_mm", r.refined.sigmas_used.trans_B_mm}};
    j["inconsistent_pairs"] = r.inconsistent_pairs;
    j["inconsistent_poses"] = r.inconsistent_poses;
    j["residuals"] = nlohmann::json::array();
    for (const auto& p : r.residuals) {
      nlohmann::json e{{"name", p.name}, {"rot_deg", p.rot_deg}, {"trans_mm", p.trans_mm}};
      if (p.reproj_px >= 0) e["reproj_px"] = p.reproj_px;
      j["residuals"].push_back(e);
    }
    if (r.rms_reproj_px >= 0) j["rms_reproj_px"] = r.rms_reproj_px;
    j["skipped_views"] = r.skipped_views;
    j["rotation_corrections_max"] = r.rotation_corrections_max;
    if (!r.unit_warning.empty()) j["unit_warning"] = r.unit_warning;
    if (r.likely_mistake)
      j["likely_mistake"] = {{"name", r.likely_mistake->name},
                             {"fix", r.likely_mistake->fix},
                             {"message", r.likely_mistake->message},
                             {"residual_before_mm", r.likely_mistake->residual_before_mm},
                             {"residual_after_mm", r.likely_mistake->residual_after_mm},
                             {"rot_before_deg", r.likely_mistake->rot_before_deg},
                             {"rot_after_deg", r.likely_mistake->rot_after_deg},
                             {"also_fits", r.likely_mistake->also_fits}};
    if (r.T_flange_tool) {
      j["T_flange_tool"] = rowMajorJson(*r.T_flange_tool);
      j["T_tool_board"] = rowMajorJson(*r.T_tool_board);
    }
    if (r.cross_validation) {
      const auto& cv = *r.cross_validation;
      nlohmann::json per = nlohmann::json::array();
      for (const auto& h : cv.per_pose) {
        nlohmann::json e{{"name", h.name}, {"trans_mm", h.trans_mm}, {"rot_deg", h.rot_deg}};
        if (h.reproj_px >= 0) e["reproj_px"] = h.reproj_px;
        per.push_back(e);
      }
      j["cross_validation"] = {{"trans_mm", cv.trans_mm},           {"rot_deg", cv.rot_deg},
                               {"X_std_mm", cv.X_std_mm},           {"X_std_deg", cv.X_std_deg},
                               {"Y_std_mm", cv.Y_std_mm},           {"Y_std_deg", cv.Y_std_deg},
                               {"outlier_poses", cv.outlier_poses}, {"per_pose", per}};
      if (cv.rms_px >= 0) j["cross_validation"]["rms_px"] = cv.rms_px;
    }
    j["seconds"] = r.seconds;
    j["out"] = o.out.string();
    printJson(j);
    return 0;
  }
  std::printf("Hand-eye calibration (%s), %d poses, %.1f s\n", r.setup.c_str(), r.poses_used,
              r.seconds);
  std::printf("  %-8s %14s %14s\n", "method", "rot RMS deg", "trans RMS mm");
  for (const auto& m : r.methods)
    std::printf("  %-8s %14.5f %14.4f%s\n", m.method.c_str(), m.rms.rot_deg, m.rms.trans_mm,
                m.method == r.method ? "   <- saved" : "");
  if (r.rms_reproj_px >= 0)
    std::printf("  refined: corner reprojection RMS %.4f px over all views\n", r.rms_reproj_px);
  printPose(e2h ? "T_base_cam" : "T_flange_cam", r.chosen.X);
  printPose(e2h ? "T_flange_board" : "T_base_board", r.chosen.Y);
  const auto& sx = r.refined.std_X;
  const auto& sy = r.refined.std_Y;
  std::printf("  1-sigma X: (%.3f, %.3f, %.3f) mm, (%.4f, %.4f, %.4f) deg\n", sx.trans_mm.x(),
              sx.trans_mm.y(), sx.trans_mm.z(), sx.rot_deg.x(), sx.rot_deg.y(), sx.rot_deg.z());
  std::printf("  1-sigma Y: (%.3f, %.3f, %.3f) mm, (%.4f, %.4f, %.4f) deg\n", sy.trans_mm.x(),
              sy.trans_mm.y(), sy.trans_mm.z(), sy.rot_deg.x(), sy.rot_deg.y(), sy.rot_deg.z());
  if (r.T_flange_tool)
    printPose("T_flange_tool", *r.T_flange_tool);
  else if (e2h)
    std::printf("  no --tool-board drawing given: the tool section was not written\n");
  if (!r.inconsistent_poses.empty()) {
    std::printf("  WARNING inconsistent poses (robot and camera motion disagree):");
    for (const auto& n : r.inconsistent_poses) std::printf(" %s", n.c_str());
    std::printf("\n");
  }
  if (r.cross_validation) {
    const auto& cv = *r.cross_validation;
    std::printf(
        "  leave-one-pose-out: each pose predicted from the others' X and Y: mean %.4f mm, "
        "%.4f deg",
        cv.trans_mm, cv.rot_deg);
    if (cv.rms_px >= 0) std::printf(", corners %.4f px RMS", cv.rms_px);
    std::printf(
        "\n    spread over the folds (jackknife 1-sigma): X %.3f mm %.4f deg, Y %.3f mm "
        "%.4f deg\n",
        cv.X_std_mm, cv.X_std_deg, cv.Y_std_mm, cv.Y_std_deg);
    if (!cv.outlier_poses.empty()) {
      std::printf("  WARNING poses the others do not predict (wrong pose file or image?):");
      for (const auto& n : cv.outlier_poses) std::printf(" %s", n.c_str());
      std::printf("\n");
    }
  }
  for (const auto& s : r.skipped_views) std::printf("  skipped %s\n", s.c_str());
  if (!r.unit_warning.empty()) std::printf("  WARNING %s\n", r.unit_warning.c_str());
  if (r.likely_mistake) std::printf("  WARNING %s\n", r.likely_mistake->message.c_str());
  std::printf("  per pose (rot deg, trans mm%s):\n", r.rms_reproj_px >= 0 ? ", reproj px" : "");
  for (const auto& p : r.residuals) {
    if (p.reproj_px >= 0)
      std::printf("    %-12s %9.5f %9.4f %8.4f\n", p.name.c_str(), p.rot_deg, p.trans_mm,
                  p.reproj_px);
    else
      std::printf("    %-12s %9.5f %9.4f\n", p.name.c_str(), p.rot_deg, p.trans_mm);
  }
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

}  // namespace stria::cli
