// `stria bench handeye`: is the hand-eye covariance honest? Actual error / predicted sigma over
// seeds of the virtual rig (core/ops/accuracy_handeye.h).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/ops/accuracy_handeye.h"

namespace stria::cli {

int runBenchHandEye(Args& args) {
  ops::HandEyeUncertaintyOptions o;
  o.rig = rigOption(args);
  o.seeds = static_cast<int>(args.integer("--seeds", o.seeds));
  o.first_seed = static_cast<uint64_t>(args.integer("--first-seed", 1));
  o.camera_views = static_cast<int>(args.integer("--views", o.camera_views));
  o.handeye_poses = static_cast<int>(args.integer("--poses", o.handeye_poses));
  const auto work = args.value("--work");
  const bool json = args.flag("--json");
  args.finish();
  o.work_dir = work ? std::filesystem::path(*work) : std::filesystem::path("(temporary)");
  checkUsage(o);
  std::filesystem::path temp;
  if (!work) {
    std::string tmpl =
        (std::filesystem::temp_directory_path() / "stria-bench-handeye-XXXXXX").string();
    if (!mkdtemp(tmpl.data()))
      throw std::runtime_error("bench handeye: cannot create a temporary folder");
    temp = o.work_dir = tmpl;
  }
  const ops::HandEyeUncertaintyReport r = ops::measureHandEyeUncertainty(o, terminalProgress(json));
  if (!temp.empty()) std::filesystem::remove_all(temp);
  if (json) {
    nlohmann::json seeds = nlohmann::json::array();
    for (const auto& s : r.seeds)
      seeds.push_back({{"seed", s.seed},
                       {"X_rot_error_deg", s.X_rot_error_deg},
                       {"X_rot_sigma_deg", s.X_rot_sigma_deg},
                       {"X_trans_error_mm", s.X_trans_error_mm},
                       {"X_trans_sigma_mm", s.X_trans_sigma_mm},
                       {"tool_trans_error_mm", s.tool_trans_error_mm},
                       {"tool_calibration_trans_error_mm", s.tool_calibration_trans_error_mm},
                       {"tool_trans_sigma_mm", s.tool_trans_sigma_mm},
                       {"sigma_px", s.sigma_px},
                       {"robot_rot_deg", s.robot_rot_deg},
                       {"robot_trans_mm", s.robot_trans_mm}});
    printJson({{"rig", o.rig.name},
               {"seeds", seeds},
               {"ratio_X_rot", r.ratio_X_rot},
               {"ratio_X_trans", r.ratio_X_trans},
               {"ratio_tool_trans", r.ratio_tool_trans},
               {"ratio_tool_calibration", r.ratio_tool_calibration},
               {"views", o.camera_views},
               {"poses", o.handeye_poses},
               {"seconds", r.seconds}});
    return 0;
  }
  std::printf("hand-eye uncertainty on rig '%s', %d seeds from %llu (%d camera views, %d poses)\n",
              o.rig.name.c_str(), o.seeds, static_cast<unsigned long long>(o.first_seed),
              o.camera_views, o.handeye_poses);
  std::printf("  %-5s %21s %21s %31s %8s %9s %9s\n", "seed", "X rot err/sig deg",
              "X trans err/sig mm", "tool err (calib) / sig mm", "px", "robot deg", "robot mm");
  for (const auto& s : r.seeds)
    std::printf("  %-5llu %10.5f %10.5f %10.4f %10.4f %9.4f (%8.4f) %10.4f %8.4f %9.5f %9.4f\n",
                static_cast<unsigned long long>(s.seed), s.X_rot_error_deg, s.X_rot_sigma_deg,
                s.X_trans_error_mm, s.X_trans_sigma_mm, s.tool_trans_error_mm,
                s.tool_calibration_trans_error_mm, s.tool_trans_sigma_mm, s.sigma_px,
                s.robot_rot_deg, s.robot_trans_mm);
  std::printf(
      "actual / predicted (RMS over seeds): X rot %.2f, X trans %.2f, tool trans %.2f "
      "(calibration's share %.2f)  [%.0f s]\n",
      r.ratio_X_rot, r.ratio_X_trans, r.ratio_tool_trans, r.ratio_tool_calibration, r.seconds);
  return 0;
}

}  // namespace stria::cli
