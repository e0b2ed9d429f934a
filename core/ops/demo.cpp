#include "core/ops/demo.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/io/session.h"
#include "core/ops/simulate.h"
#include "core/sim/ground_truth.h"

namespace stria::ops {
namespace fs = std::filesystem;

void DemoOptions::check() const {
  if (work_dir.empty()) throw std::invalid_argument("demo: a work folder is required");
  if (fs::exists(work_dir) && (!fs::is_directory(work_dir) || !fs::is_empty(work_dir)))
    throw std::invalid_argument("demo: work folder '" + work_dir.string() + "' is not empty");
}

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Largest pixel distance between where the two models put the same 3D point, over a grid of
// rays of the true camera.
double modelDifference(const CameraModel& truth, const CameraModel& est) {
  double worst = 0;
  for (int j = 0; j <= 16; ++j)
    for (int i = 0; i <= 20; ++i) {
      const Eigen::Vector2d uv(i * (truth.width - 1) / 20.0, j * (truth.height - 1) / 16.0);
      const Eigen::Vector3d p = truth.ray(uv) * 900.0;
      worst = std::max(worst, (est.project(p) - uv).norm());
    }
  return worst;
}

Progress scaled(const Progress& p, double from, double to) {
  if (!p) return {};
  return [=](double f, std::string_view what) { return p(from + (to - from) * f, what); };
}

}  // namespace

DemoResult runDemo(const DemoOptions& o, const Progress& progress) {
  o.check();
  DemoResult r;
  r.session_dir = o.work_dir / "session";
  r.calibration_file = o.work_dir / "calibration.yaml";

  auto t0 = std::chrono::steady_clock::now();
  SimulateOptions sim;
  sim.rig = o.rig;
  sim.out_dir = r.session_dir;
  sim.seed = o.seed;
  sim.camera_views = o.camera_views;
  sim.galvo_poses = 0;  // the scanner steps join the demo with their operations
  sim.scan_steps = 0;
  simulate(sim, scaled(progress, 0.0, 0.6));
  r.simulate_seconds = seconds(t0);

  // Calibrate from what is on disk only: the images and the session's board description.
  t0 = std::chrono::steady_clock::now();
  const SessionInfo info = readSessionInfo(r.session_dir);
  CalibrateCameraOptions cal;
  cal.board = BoardSpec::parse(info.board);
  for (const auto& v : listCaptureViews(r.session_dir / session_files::kCameraDir))
    cal.images.push_back(v.image);
  cal.cross_validate = o.cross_validate;
  cal.out = r.calibration_file;
  const CalibrateCameraResult cr = calibrateCameraFromImages(cal, scaled(progress, 0.6, 1.0));
  r.calibrate_seconds = seconds(t0);

  // The accuracy report: compare with the truth the rig rendered.
  const sim::GroundTruth truth = sim::readGroundTruth(r.session_dir / session_files::kGroundTruth);
  CameraAccuracy& a = r.camera;
  a.truth = truth.camera;
  a.estimated = cr.calibration.model;
  a.rms_px = cr.calibration.rms_px;
  a.loo_rms_px = cr.cross_validation ? cr.cross_validation->mean_rms_px : 0.0;
  a.fx_error_pct = (a.estimated.fx - a.truth.fx) / a.truth.fx * 100;
  a.fy_error_pct = (a.estimated.fy - a.truth.fy) / a.truth.fy * 100;
  a.cx_error_px = a.estimated.cx - a.truth.cx;
  a.cy_error_px = a.estimated.cy - a.truth.cy;
  a.max_model_difference_px = modelDifference(a.truth, a.estimated);
  a.views_used = static_cast<int>(cr.used_files.size());
  return r;
}

}  // namespace stria::ops
