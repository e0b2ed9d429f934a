#include "core/ops/demo.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/io/calibration_file.h"
#include "core/io/session.h"
#include "core/ops/calibrate_galvo.h"
#include "core/ops/scan.h"
#include "core/ops/simulate.h"
#include "core/scan/cloud_io.h"
#include "core/sim/fixed_laser_capture.h"
#include "core/sim/galvo_sim.h"
#include "core/sim/ground_truth.h"

namespace stria::ops {
namespace fs = std::filesystem;

void DemoOptions::check() const {
  if (work_dir.empty()) throw std::invalid_argument("demo: a work folder is required");
  if (camera_views < 3)
    throw std::invalid_argument("demo: --views must be >= 3 (the demo calibrates the camera)");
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

// Hand-eye + tool from the session's handeye/ images (the camera as just calibrated), compared
// with the truth.
HandEyeAccuracy handEyeStep(const DemoResult& r, const sim::Rig& rig, const sim::GroundTruth& truth,
                            const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  CalibrateHandEyeOptions h;
  h.session = r.session_dir;
  h.calib = h.out = r.calibration_file;
  // The drawing's stated accuracy, as the engineer would give it (the rig's spec, not its truth).
  h.tool_board_sigma_mm = rig.robot.board_mount_tolerance_mm;
  h.tool_board_sigma_deg = rig.robot.board_mount_tolerance_deg;
  const CalibrateHandEyeResult hr = calibrateHandEye(h, progress);
  HandEyeAccuracy a;
  a.seconds = seconds(t0);
  a.chosen = hr.method;
  a.rms_reproj_px = hr.rms_reproj_px;
  a.std_X = hr.refined.std_X;
  a.std_Y = hr.refined.std_Y;
  a.std_tool = hr.std_tool;
  a.covariance = hr.refined.covariance;
  a.tool_covariance = hr.tool_covariance;
  a.sigma_px = hr.refined.sigma_px;
  a.robot_rot_deg = hr.refined.sigmas_used.rot_B_rad * 180 / M_PI;
  a.robot_trans_mm = hr.refined.sigmas_used.trans_B_mm;
  a.refined_X_rot_deg = rotationDistance(hr.refined.solution.X, truth.T_base_cam) * 180 / M_PI;
  a.refined_X_trans_mm = translationDistance(hr.refined.solution.X, truth.T_base_cam);
  a.inconsistent_poses = hr.inconsistent_poses;
  a.poses = hr.poses_used;
  constexpr double kDeg = 180.0 / M_PI;
  for (const auto& m : hr.methods)
    a.methods.push_back({m.method, rotationDistance(m.solution.X, truth.T_base_cam) * kDeg,
                         translationDistance(m.solution.X, truth.T_base_cam),
                         rotationDistance(m.solution.Y, truth.T_flange_board) * kDeg,
                         translationDistance(m.solution.Y, truth.T_flange_board), m.rms.rot_deg,
                         m.rms.trans_mm});
  if (hr.T_flange_tool) {
    a.tool_trans_mm = translationDistance(*hr.T_flange_tool, truth.T_flange_tool);
    a.tool_rot_deg = rotationDistance(*hr.T_flange_tool, truth.T_flange_tool) * kDeg;
    a.tool_calibration_trans_mm = translationDistance(
        *hr.T_flange_tool, Pose(truth.T_flange_board * hr.T_tool_board->inverse()));
  }
  return a;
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
  sim.galvo_poses = o.galvo_poses;
  sim.galvo_voltages = o.galvo_voltages;
  sim.scan_steps = o.galvo_poses > 0 ? o.scan_steps : 0;
  sim.handeye_poses = o.handeye_poses;
  // The positioning experiments scan the prism with the galvo's sweep: not with a fixed laser.
  const bool experiments =
      o.positioning && o.handeye_poses > 0 && o.galvo_poses > 0 && o.rig.has_galvo;
  // Shares of the progress bar: the experiments' scans take about as long as everything else.
  const double e0 = experiments ? 0.55 : 1.0;
  const SimulateResult simulated = simulate(sim, scaledProgress(progress, 0.0, 0.5 * e0));
  r.galvo_uncovered = simulated.galvo_uncovered;
  r.simulate_seconds = seconds(t0);

  // Calibrate from what is on disk only: the images and the session's board description.
  t0 = std::chrono::steady_clock::now();
  CalibrateCameraOptions cal;
  cal.board = sessionBoard(r.session_dir);
  for (const auto& v : listCaptureViews(r.session_dir / session_files::kCameraDir))
    cal.images.push_back(v.image);
  cal.cross_validate = o.cross_validate;
  cal.out = r.calibration_file;
  const CalibrateCameraResult cr =
      calibrateCameraFromImages(cal, scaledProgress(progress, 0.5 * e0, 0.75 * e0));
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
  if (o.handeye_poses > 0)
    r.handeye = handEyeStep(r, o.rig, truth, scaledProgress(progress, 0.75 * e0, 0.8 * e0));
  if (o.galvo_poses == 0) return r;
  if (!o.rig.has_galvo) {
    // A fixed line laser: its plane from the laser/ set, and the plates under it.
    const sim::PlateCapturePlan plates;
    r.laser = fixedLaserAccuracy(r.session_dir, r.calibration_file, o.work_dir, truth,
                                 plates.size_x_mm / 2, plates.size_y_mm / 2,
                                 scaledProgress(progress, 0.8 * e0, 1.0));
    return r;
  }

  t0 = std::chrono::steady_clock::now();
  CalibrateGalvoOptions gal;
  gal.calib = gal.out = r.calibration_file;
  gal.session = r.session_dir;
  gal.model = o.galvo_model;
  gal.choose_better_model = o.galvo_choose_better;
  const CalibrateGalvoResult gr =
      calibrateGalvoFromSession(gal, scaledProgress(progress, 0.8 * e0, 0.9 * e0));
  GalvoAccuracy g;
  g.seconds = seconds(t0);
  g.model = toString(gr.calibration.model.type);
  g.other_model = toString(gr.other.model.type);
  g.voltages = static_cast<int>(gr.calibration.planes.size());
  g.skipped_voltages = gr.skipped_voltages;
  g.rms_mm = gr.calibration.rms_mm;
  g.holdout_rms_mm = gr.calibration.holdout_rms_mm;
  g.other_rms_mm = gr.other.rms_mm;
  g.other_holdout_rms_mm = gr.other.holdout_rms_mm;
  std::vector<double> calibrated, between;
  for (const auto& p : gr.calibration.planes) calibrated.push_back(p.voltage);
  for (size_t i = 0; i + 1 < calibrated.size(); ++i)
    between.push_back(0.5 * (calibrated[i] + calibrated[i + 1]));
  g.calibrated = galvoPlaneErrors(o.rig, gr.calibration.model, calibrated);
  g.between = galvoPlaneErrors(o.rig, gr.calibration.model, between);
  const Eigen::Matrix3d R_frame = calibratedCameraFrame(a.truth, a.estimated);
  g.calibrated_camera_frame = galvoPlaneErrors(o.rig, gr.calibration.model, calibrated, R_frame);
  g.between_camera_frame = galvoPlaneErrors(o.rig, gr.calibration.model, between, R_frame);
  r.galvo = g;
  if (o.scan_steps > 0) {
    // The same operation as `stria scan`, on frames read once and processed twice.
    const RigCalibration calib = readCalibration(r.calibration_file);
    const ScanOptions sc;
    const ScanSweep sweep =
        readScanSweep(r.session_dir, "", sc.channel, calib.camera->model.width,
                      calib.camera->model.height, scaledProgress(progress, 0.9 * e0, 0.95 * e0));
    const ScanResult sr = scanFrames(sweep, calib, "cam", sc.stripe);
    ScanAccuracy s;
    s.frames = sr.frames;
    s.points = sr.cloud.size();
    s.valid_points = sr.cloud.validCount();
    s.frames_per_second = sr.frames_per_second;
    s.cloud_file = o.work_dir / "scan.ply";
    writeCloud(s.cloud_file, sr.cloud);
    // The table on its own: within 3 mm of its true plane (the prism stands 40 mm tall) and more
    // than 5 mm outside the prism's footprint (its edges and the stripe's step onto it).
    s.table = tableScanErrors(sr.cloud, o.rig, 3.0, kTableMarginMm);
    // Scoring only: the truth triangulates the same frames (the calibration never sees it).
    const OrganizedCloud perfect = processScanFrames(
        sweep.frames, o.rig.camera.model,
        [&](double u) {
          const sim::LaserSheet sheet =
              sim::laserSheetAtAngle(o.rig, sim::mirrorAngle(o.rig.galvo, u));
          return Plane{sheet.normal, sheet.d};
        },
        sc.stripe, scaledProgress(progress, 0.95 * e0, e0));
    s.floor = tableScanErrors(perfect, o.rig, 3.0, kTableMarginMm);
    s.floor_ratio =
        s.floor.rms_to_plane_mm > 0 ? s.table.rms_to_plane_mm / s.floor.rms_to_plane_mm : 0;
    r.scan = s;
  }
  if (!experiments) return r;
  PositioningOptions po;
  po.rig = o.rig;
  po.session = r.session_dir;
  po.calib = r.calibration_file;
  po.work_dir = o.work_dir;
  po.seed = o.seed;
  r.positioning = runPositioningExperiments(po, scaledProgress(progress, e0, 1.0));
  return r;
}

}  // namespace stria::ops
