#include "core/ops/accuracy_handeye.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/ops/demo.h"

namespace stria::ops {
namespace fs = std::filesystem;

void HandEyeUncertaintyOptions::check() const {
  if (seeds < 1) throw std::invalid_argument("bench handeye: --seeds must be >= 1");
  if (camera_views < 3) throw std::invalid_argument("bench handeye: --views must be >= 3");
  if (handeye_poses < 4) throw std::invalid_argument("bench handeye: --poses must be >= 4");
  if (work_dir.empty()) throw std::invalid_argument("bench handeye: a work folder is required");
  if (fs::exists(work_dir) && (!fs::is_directory(work_dir) || !fs::is_empty(work_dir)))
    throw std::invalid_argument("bench handeye: work folder '" + work_dir.string() +
                                "' is not empty");
}

namespace {

double sqrtTrace(const Eigen::Matrix3d& C) { return std::sqrt(std::max(0.0, C.trace())); }

double rmsRatio(const std::vector<HandEyeUncertaintySeed>& seeds,
                double HandEyeUncertaintySeed::*error, double HandEyeUncertaintySeed::*sigma) {
  double sum = 0;
  int n = 0;
  for (const auto& s : seeds) {
    if (!(s.*sigma > 0)) continue;
    sum += std::pow(s.*error / (s.*sigma), 2);
    ++n;
  }
  return n ? std::sqrt(sum / n) : 0.0;
}

}  // namespace

HandEyeUncertaintyReport measureHandEyeUncertainty(const HandEyeUncertaintyOptions& o,
                                                   const Progress& progress) {
  o.check();
  const auto start = std::chrono::steady_clock::now();
  HandEyeUncertaintyReport report;
  for (int k = 0; k < o.seeds; ++k) {
    const uint64_t seed = o.first_seed + static_cast<uint64_t>(k);
    DemoOptions d;
    d.rig = o.rig;
    d.seed = seed;
    d.camera_views = o.camera_views;
    d.cross_validate = false;
    d.galvo_poses = 0;
    d.handeye_poses = o.handeye_poses;
    d.positioning = false;
    d.work_dir = o.work_dir / ("seed_" + std::to_string(seed));
    const DemoResult r = runDemo(d, scaledProgress(progress, static_cast<double>(k) / o.seeds,
                                                   static_cast<double>(k + 1) / o.seeds));
    if (!r.handeye) throw std::runtime_error("bench handeye: the demo made no hand-eye result");
    const HandEyeAccuracy& h = *r.handeye;
    HandEyeUncertaintySeed s;
    s.seed = seed;
    s.X_rot_error_deg = h.refined_X_rot_deg;
    s.X_rot_sigma_deg = sqrtTrace(h.covariance.block<3, 3>(0, 0)) * 180 / M_PI;
    s.X_trans_error_mm = h.refined_X_trans_mm;
    s.X_trans_sigma_mm = sqrtTrace(h.covariance.block<3, 3>(3, 3));
    s.tool_trans_error_mm = h.tool_trans_mm;
    s.tool_calibration_trans_error_mm = h.tool_calibration_trans_mm;
    if (h.tool_covariance) s.tool_trans_sigma_mm = sqrtTrace(h.tool_covariance->block<3, 3>(3, 3));
    s.sigma_px = h.sigma_px;
    s.robot_rot_deg = h.robot_rot_deg;
    s.robot_trans_mm = h.robot_trans_mm;
    report.seeds.push_back(s);
    fs::remove_all(d.work_dir);  // the images of 20 seeds add up
  }
  using S = HandEyeUncertaintySeed;
  report.ratio_X_rot = rmsRatio(report.seeds, &S::X_rot_error_deg, &S::X_rot_sigma_deg);
  report.ratio_X_trans = rmsRatio(report.seeds, &S::X_trans_error_mm, &S::X_trans_sigma_mm);
  report.ratio_tool_trans =
      rmsRatio(report.seeds, &S::tool_trans_error_mm, &S::tool_trans_sigma_mm);
  report.ratio_tool_calibration =
      rmsRatio(report.seeds, &S::tool_calibration_trans_error_mm, &S::tool_trans_sigma_mm);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace stria::ops
