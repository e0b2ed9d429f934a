#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/ops/calibrate_laser.h"

namespace stria::cli {

int runCalibrateLaser(Args& args) {
  ops::CalibrateLaserOptions o;
  o.calib = args.required("--calib");
  o.session = args.required("--session");
  o.out = args.required("--out");
  o.inlier_threshold_mm = args.number("--inlier-mm", o.inlier_threshold_mm);
  o.stripe.min_peak = args.number("--min-peak", o.stripe.min_peak);
  if (auto c = args.value("--channel")) {
    try {
      o.channel = parseLaserChannel(*c);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("calibrate laser: --channel: ") + e.what());
    }
  }
  const bool json = args.flag("--json");
  args.finish();
  checkUsage(o);
  const auto r = ops::calibrateLaserFromSession(o, terminalProgress(json));
  const Eigen::Vector3d n = r.plane.normal;
  const double d_mm = -r.plane.d;
  if (json) {
    printJson({{"plane", {{"normal", {n.x(), n.y(), n.z()}}, {"d_mm", d_mm}, {"frame", "cam"}}},
               {"rms_mm", r.rms_mm},
               {"std_angle_deg", r.std_angle_deg},
               {"std_offset_mm", r.std_offset_mm},
               {"poses_used", r.poses_used},
               {"points", r.points},
               {"inliers", r.inliers},
               {"source", r.source},
               {"channels", r.channels},
               {"skipped_poses", r.skipped_poses},
               {"seconds", r.seconds},
               {"out", o.out.string()}});
    return 0;
  }
  std::printf("Laser plane from %d board poses (%s/), %d stripe points (%d inliers), %.1f s\n",
              r.poses_used, r.source.c_str(), r.points, r.inliers, r.seconds);
  std::printf("  n = (%.6f, %.6f, %.6f), n . x = %.4f mm (camera frame)\n", n.x(), n.y(), n.z(),
              d_mm);
  // The fit's own uncertainty: the camera calibration's error (board poses, rays) is not in it.
  std::printf(
      "  point-to-plane RMS %.4f mm; 1-sigma of the fit alone (a lower bound: the camera's error "
      "is not in it) normal %.5f deg, offset %.4f mm\n",
      r.rms_mm, r.std_angle_deg, r.std_offset_mm);
  for (const auto& s : r.skipped_poses) std::printf("  skipped %s\n", s.c_str());
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

}  // namespace stria::cli
