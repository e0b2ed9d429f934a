#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/ops/locate.h"

namespace stria::cli {

int runLocate(Args& args) {
  ops::LocateOptions o;
  if (auto v = args.value("--calib")) o.calib = *v;
  o.cloud = args.required("--cloud");
  if (auto v = args.value("--target")) o.target = *v;
  if (auto v = args.value("--prism")) {
    try {
      o.prism.prism = parsePrismSpec(*v);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("locate: --prism: ") + e.what());
    }
  }
  o.prism.inlier_mm = args.number("--inlier-mm", o.prism.inlier_mm);
  if (auto v = args.value("--point")) o.point = parseVec3(*v, "--point");
  o.radius_mm = args.number("--radius", o.radius_mm);
  if (auto v = args.value("--out")) o.out = *v;
  const bool json = args.flag("--json");
  args.finish();
  checkUsage(o);
  const auto r = ops::locateTarget(o, terminalProgress(json));
  const Eigen::Vector3d v_cam = r.T_cam_target.translation();
  if (json) {
    nlohmann::json j;
    j["target"] = r.target;
    j["cloud_frame"] = r.cloud_frame;
    j["vertex_cam_mm"] = vec3Json(v_cam);
    j["T_cam_target"] = rowMajorJson(r.T_cam_target);
    if (r.T_base_target) {
      j["vertex_base_mm"] = vec3Json(r.T_base_target->translation());
      j["T_base_target"] = rowMajorJson(*r.T_base_target);
    } else {
      j["vertex_base_mm"] = nullptr;
      j["T_base_target"] = nullptr;
    }
    j["planes"] = nlohmann::json::array();
    if (r.prism) {
      for (const auto& p : r.prism->planes)
        j["planes"].push_back({{"role", p.role},
                               {"normal", vec3Json(p.plane.normal)},
                               {"d_mm", p.plane.d},
                               {"rms_mm", p.rms_mm},
                               {"inliers", p.inliers}});
      j["ridge_length_mm"] = r.prism->ridge_length_mm;
    }
    if (r.picked) {
      j["normal"] = vec3Json(r.picked->normal);
      j["rms_mm"] = r.picked->rms_mm;
      j["neighbours"] = r.picked->neighbours;
    }
    j["warnings"] = r.warnings;
    j["seconds"] = r.seconds;
    predictedErrorJson(r.predicted_error, j);
    printJson(j);
    return 0;
  }
  std::printf("%s target in %s (cloud frame %s), %.2f s\n", r.target.c_str(), o.cloud.c_str(),
              r.cloud_frame.c_str(), r.seconds);
  std::printf("  vertex in cam:  (%.3f, %.3f, %.3f) mm\n", v_cam.x(), v_cam.y(), v_cam.z());
  if (r.T_base_target) {
    const Eigen::Vector3d b = r.T_base_target->translation();
    std::printf("  vertex in base: (%.3f, %.3f, %.3f) mm\n", b.x(), b.y(), b.z());
  }
  if (r.prism)
    for (const auto& p : r.prism->planes)
      std::printf("  plane %-11s %7d inliers, RMS %.4f mm\n", p.role.c_str(), p.inliers, p.rms_mm);
  if (r.picked)
    std::printf("  local plane: %d neighbours, RMS %.4f mm\n", r.picked->neighbours,
                r.picked->rms_mm);
  printPredictedError(r.predicted_error, "target");
  for (const auto& w : r.warnings) std::printf("  note: %s\n", w.c_str());
  if (!o.out.empty()) std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

}  // namespace stria::cli
