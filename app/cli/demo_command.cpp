#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/demo_report.h"
#include "core/ops/demo.h"
#include "core/ops/error_budget.h"

namespace stria::cli {
namespace {

std::filesystem::path makeWorkDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "stria-demo-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("demo: cannot create a temporary folder");
  return tmpl;
}

void printHuman(const ops::DemoResult& r, const sim::Rig& rig) {
  const auto& a = r.camera;
  std::printf("Stria demo on the virtual rig '%s' (%s)\n", rig.name.c_str(), rig.source.c_str());
  std::printf("session: %s   calibration: %s\n\n", r.session_dir.c_str(),
              r.calibration_file.c_str());
  std::printf("Camera calibration from %d rendered views (%.1f s to render, %.1f s to calibrate)\n",
              a.views_used, r.simulate_seconds, r.calibrate_seconds);
  std::printf("  %-4s %14s %14s %12s\n", "", "true", "estimated", "error");
  std::printf("  %-4s %14.4f %14.4f %+11.4f%%\n", "fx", a.truth.fx, a.estimated.fx, a.fx_error_pct);
  std::printf("  %-4s %14.4f %14.4f %+11.4f%%\n", "fy", a.truth.fy, a.estimated.fy, a.fy_error_pct);
  std::printf("  %-4s %14.4f %14.4f %+9.4f px\n", "cx", a.truth.cx, a.estimated.cx, a.cx_error_px);
  std::printf("  %-4s %14.4f %14.4f %+9.4f px\n", "cy", a.truth.cy, a.estimated.cy, a.cy_error_px);
  const char* names[5] = {"k1", "k2", "p1", "p2", "k3"};
  const double t[5] = {a.truth.dist.k1, a.truth.dist.k2, a.truth.dist.p1, a.truth.dist.p2,
                       a.truth.dist.k3};
  const double e[5] = {a.estimated.dist.k1, a.estimated.dist.k2, a.estimated.dist.p1,
                       a.estimated.dist.p2, a.estimated.dist.k3};
  for (int i = 0; i < 5; ++i)
    std::printf("  %-4s %14.6f %14.6f %+12.6f\n", names[i], t[i], e[i], e[i] - t[i]);
  std::printf("  RMS reprojection %.4f px, leave-one-out %.4f px\n", a.rms_px, a.loo_rms_px);
  std::printf("  largest image displacement between estimated and true model: %.4f px\n",
              a.max_model_difference_px);
  if (r.galvo) {
    const auto& g = *r.galvo;
    std::printf("\nGalvo laser planes (%s model, %d voltages, %.1f s)\n", g.model.c_str(),
                g.voltages, g.seconds);
    std::printf("  point-to-plane RMS %.4f mm, held-out voltages %.4f mm (%s model: %.4f / %.4f)\n",
                g.rms_mm, g.holdout_rms_mm, g.other_model.c_str(), g.other_rms_mm,
                g.other_holdout_rms_mm);
    if (!r.galvo_uncovered.empty())
      std::printf("  the capture plan had fewer than two boards' patterns at %s\n",
                  r.galvo_uncovered.c_str());
    for (const auto& why : g.skipped_voltages) std::printf("  skipped %s\n", why.c_str());
    std::printf("  vs true planes, at calibrated voltages: angle <= %.4f deg, offset <= %.4f mm\n",
                g.calibrated.worst_angle_deg, g.calibrated.worst_offset_mm);
    std::printf("  vs true planes, midway between them:   angle <= %.4f deg, offset <= %.4f mm\n",
                g.between.worst_angle_deg, g.between.worst_offset_mm);
    std::printf(
        "  the same in the calibrated camera's frame (without the turn its principal-point error "
        "gives every ray):\n"
        "    at calibrated voltages: angle <= %.4f deg, offset <= %.4f mm; midway: %.4f deg, "
        "%.4f mm\n",
        g.calibrated_camera_frame.worst_angle_deg, g.calibrated_camera_frame.worst_offset_mm,
        g.between_camera_frame.worst_angle_deg, g.between_camera_frame.worst_offset_mm);
  }
  if (r.laser) {
    const auto& l = *r.laser;
    std::printf("\nFixed laser plane from %d board poses (%d points, %.1f s with the plates)\n",
                l.poses_used, l.points, l.seconds);
    std::printf("  point-to-plane RMS %.4f mm; 1 sigma of the fit alone %.5f deg, %.4f mm\n",
                l.rms_mm, l.std_angle_deg, l.std_offset_mm);
    std::printf("  vs the true plane: angle %.5f deg, offset %.4f mm (900 mm out)\n",
                l.angle_error_deg, l.offset_error_mm);
    for (const auto& p : l.plates)
      std::printf(
          "  %s (plain plate, its line triangulated): %d points, RMS to true plane %.4f mm\n",
          p.name.c_str(), p.points, p.rms_to_plane_mm);
    std::printf("  (no scan sweep or positioning experiments: they need a galvo)\n");
  }
  if (r.scan) {
    const auto& s = *r.scan;
    std::printf(
        "\nScan of the rig's objects: %d frames, %zu of %zu cloud cells valid, %.0f frames/s\n",
        s.frames, s.valid_points, s.points, s.frames_per_second);
    std::printf(
        "  table (flat plate across the field, > 5 mm from the prism, %zu points): RMS to true "
        "plane %.4f mm, "
        "point error %.4f mm RMS, flatness %.4f mm\n",
        s.table.points, s.table.rms_to_plane_mm, s.table.point_rms_mm, s.table.flatness_mm);
    std::printf(
        "  the same frames with a perfect calibration (true camera and planes): %.4f mm RMS to "
        "the plane, the floor of stripe noise and galvo jitter; Stria's / floor = %.2f\n",
        s.floor.rms_to_plane_mm, s.floor_ratio);
    std::printf("  cloud: %s\n", s.cloud_file.c_str());
  }
  if (r.handeye) printHandEyeAccuracy(*r.handeye);
  if (r.positioning) printPositioning(*r.positioning);
}

}  // namespace

int runDemo(Args& args) {
  ops::DemoOptions o;
  o.rig = rigOption(args);
  o.seed = static_cast<uint64_t>(args.integer("--seed", 1));
  o.camera_views = static_cast<int>(args.integer("--views", 20));
  o.galvo_poses = static_cast<int>(args.integer("--galvo-poses", 4));
  o.galvo_voltages = static_cast<int>(args.integer("--galvo-voltages", 11));
  o.scan_steps = static_cast<int>(args.integer("--scan-steps", 400));
  o.handeye_poses = static_cast<int>(args.integer("--handeye-poses", 20));
  o.positioning = !args.flag("--no-positioning");
  o.cross_validate = !args.flag("--no-loo");
  const bool budget = args.flag("--error-budget");
  if (auto m = args.value("--galvo-model"); m && *m != "auto") {
    o.galvo_choose_better = false;
    try {
      o.galvo_model = galvoModelTypeFromString(*m);
    } catch (const std::invalid_argument&) {
      throw UsageError("demo: --galvo-model must be paper, mirror or auto");
    }
  }
  const auto work = args.value("--work");
  const bool json = args.flag("--json");
  args.finish();
  o.work_dir = work ? std::filesystem::path(*work) : std::filesystem::path("(temporary)");
  checkUsage(o);
  if (!work) o.work_dir = makeWorkDir();
  if (budget) {
    if (!o.positioning || o.handeye_poses == 0 || o.galvo_poses == 0 || !o.rig.has_galvo)
      throw UsageError("demo: --error-budget needs the positioning experiments (and a galvo)");
    const ops::ErrorBudget b = ops::runErrorBudget(o, terminalProgress(json));
    if (json) {
      printJson({{"rig", o.rig.name},
                 {"seed", o.seed},
                 {"work", o.work_dir.string()},
                 {"error_budget", errorBudgetJson(b)}});
    } else {
      std::printf("Stria demo error budget on the virtual rig '%s' (seed %llu), work %s\n",
                  o.rig.name.c_str(), static_cast<unsigned long long>(o.seed), o.work_dir.c_str());
      printErrorBudget(b);
    }
    return 0;
  }
  const auto r = ops::runDemo(o, terminalProgress(json));
  if (!json) {
    printHuman(r, o.rig);
    return 0;
  }
  const auto& a = r.camera;
  nlohmann::json j(
      {{"rig", o.rig.name},
       {"seed", o.seed},
       {"session", r.session_dir.string()},
       {"calibration", r.calibration_file.string()},
       {"camera",
        {{"true", cameraJson(a.truth)},
         {"estimated", cameraJson(a.estimated)},
         {"rms_px", a.rms_px},
         {"loo_rms_px", a.loo_rms_px},
         {"views_used", a.views_used},
         {"errors",
          {{"fx_pct", a.fx_error_pct},
           {"fy_pct", a.fy_error_pct},
           {"cx_px", a.cx_error_px},
           {"cy_px", a.cy_error_px},
           {"max_model_difference_px", a.max_model_difference_px}}}}},
       {"seconds", {{"simulate", r.simulate_seconds}, {"calibrate", r.calibrate_seconds}}}});
  auto nanToNull = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  if (r.galvo) {
    const auto& g = *r.galvo;
    j["galvo"] = {
        {"model", g.model},
        {"voltages", g.voltages},
        {"skipped_voltages", g.skipped_voltages},
        {"uncovered_voltages", r.galvo_uncovered},
        {"rms_mm", g.rms_mm},
        {"holdout_rms_mm", nanToNull(g.holdout_rms_mm)},
        {"comparison",
         {{"model", g.other_model},
          {"rms_mm", g.other_rms_mm},
          {"holdout_rms_mm", nanToNull(g.other_holdout_rms_mm)}}},
        {"calibrated_voltages",
         {{"max_angle_error_deg", g.calibrated.worst_angle_deg},
          {"max_offset_error_mm", g.calibrated.worst_offset_mm},
          {"camera_frame_max_angle_error_deg", g.calibrated_camera_frame.worst_angle_deg},
          {"camera_frame_max_offset_error_mm", g.calibrated_camera_frame.worst_offset_mm}}},
        {"between_voltages",
         {{"max_angle_error_deg", g.between.worst_angle_deg},
          {"max_offset_error_mm", g.between.worst_offset_mm},
          {"camera_frame_max_angle_error_deg", g.between_camera_frame.worst_angle_deg},
          {"camera_frame_max_offset_error_mm", g.between_camera_frame.worst_offset_mm}}}};
  }
  if (r.scan) {
    const auto& s = *r.scan;
    j["scan"] = {{"frames", s.frames},
                 {"points", s.points},
                 {"valid_points", s.valid_points},
                 {"frames_per_second", s.frames_per_second},
                 {"cloud", s.cloud_file.string()},
                 {"plate",
                  {{"points", s.table.points},
                   {"rms_to_true_plane_mm", s.table.rms_to_plane_mm},
                   {"point_error_rms_mm", s.table.point_rms_mm},
                   {"flatness_mm", s.table.flatness_mm}}},
                 {"plate_rms_mm", s.table.rms_to_plane_mm},
                 {"floor_rms_mm", s.floor.rms_to_plane_mm},
                 {"floor_ratio", s.floor_ratio}};
  }
  if (r.laser) {
    const auto& l = *r.laser;
    nlohmann::json plates = nlohmann::json::array();
    for (const auto& p : l.plates)
      plates.push_back(
          {{"name", p.name}, {"points", p.points}, {"rms_to_true_plane_mm", p.rms_to_plane_mm}});
    j["laser"] = {{"poses_used", l.poses_used},
                  {"points", l.points},
                  {"rms_mm", l.rms_mm},
                  {"std_angle_deg", l.std_angle_deg},
                  {"std_offset_mm", l.std_offset_mm},
                  {"angle_error_deg", l.angle_error_deg},
                  {"offset_error_mm", l.offset_error_mm},
                  {"plates", plates}};
  }
  if (r.handeye) j["handeye"] = handEyeAccuracyJson(*r.handeye);
  if (r.positioning) addPositioningJson(*r.positioning, j);
  printJson(j);
  return 0;
}

}  // namespace stria::cli
