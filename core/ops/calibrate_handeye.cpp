#include "core/ops/calibrate_handeye.h"

#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "core/camera/board_pose.h"
#include "core/camera/detect.h"
#include "core/handeye/consistency.h"
#include "core/handeye/linear_solver.h"
#include "core/handeye/mistakes.h"
#include "core/handeye/motion_check.h"
#include "core/handeye/opencv_solvers.h"
#include "core/handeye/refine_images.h"
#include "core/handeye/refine_pairs.h"
#include "core/io/calibration_file.h"
#include "core/io/pose_pairs_file.h"
#include "core/io/session.h"
#include "core/io/tool_board_file.h"

namespace stria::ops {
namespace fs = std::filesystem;
using handeye::Problem;
using handeye::Solution;

void CalibrateHandEyeOptions::check() const {
  if (session.empty() == pairs_file.empty())
    throw std::invalid_argument(
        "calibrate handeye: give either --session DIR (with --calib) or "
        "--pairs FILE");
  if (!session.empty() && calib.empty())
    throw std::invalid_argument(
        "calibrate handeye: --session needs --calib CALIB.yaml (the camera's intrinsics)");
  if (method != "linear" && method != "shah" && method != "li" && method != "refined")
    throw std::invalid_argument(
        "calibrate handeye: --method must be linear, shah, li or refined "
        "(got '" +
        method + "')");
  if (!setup.empty()) handeye::parseSetup(setup);
  if (out.empty()) throw std::invalid_argument("calibrate handeye: --out is required");
  if (!session.empty() && !fs::is_directory(session / "handeye"))
    throw std::invalid_argument("calibrate handeye: '" + (session / "handeye").string() +
                                "' does not exist (no hand-eye captures in the session)");
  if (!pairs_file.empty() && !fs::exists(pairs_file))
    throw std::invalid_argument("calibrate handeye: pairs file '" + pairs_file.string() +
                                "' does not exist");
  if (!tool_board.empty() && !fs::exists(tool_board))
    throw std::invalid_argument("calibrate handeye: --tool-board '" + tool_board.string() +
                                "' does not exist");
}

namespace {

struct Input {
  std::vector<handeye::PosePair> pairs;
  std::vector<handeye::BoardObservation> observations;  // session route only
  std::string setup;
};

Input readSession(const CalibrateHandEyeOptions& o, const CameraModel& camera,
                  CalibrateHandEyeResult& r, const Progress& progress) {
  const BoardSpec board = sessionBoard(o.session);
  const fs::path dir = o.session / "handeye";
  const auto views = listCaptureViews(dir);
  if (views.empty())
    throw std::runtime_error("calibrate handeye: no images in '" + dir.string() + "'");
  Input in;
  std::vector<Eigen::Vector3d> object_mm;  // the same board points for every view
  for (const auto& p : board.objectPoints()) object_mm.emplace_back(p.x, p.y, p.z);
  for (size_t k = 0; k < views.size(); ++k) {
    const CaptureView& v = views[k];
    reportProgress(progress, 0.6 * k / views.size(), "detecting the board in " + v.name);
    if (!v.flange)
      throw std::runtime_error("calibrate handeye: '" + (dir / (v.name + ".yaml")).string() +
                               "' is missing: every hand-eye image needs the flange pose the "
                               "robot reported when it was taken");
    const cv::Mat image = cv::imread(v.image.string(), cv::IMREAD_UNCHANGED);
    if (image.empty())
      throw std::runtime_error("calibrate handeye: '" + v.image.string() +
                               "' is not a readable image");
    if (image.cols != camera.width || image.rows != camera.height)
      throw std::runtime_error("calibrate handeye: '" + v.image.string() + "' is " +
                               std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                               " but the calibrated camera is " + std::to_string(camera.width) +
                               "x" + std::to_string(camera.height));
    const Detection d = detectBoard(image, board);
    if (!d.found) {
      r.skipped_views.push_back(v.name + ": board not found");
      continue;
    }
    if (!d.orientation_unique)
      throw std::runtime_error(
          "calibrate handeye: board " + board.toString() +
          " looks the same after a half turn, so its frame is ambiguous between views; use a "
          "chessboard whose column and row counts add up to an odd number, or an asymmetric "
          "circle grid");
    const BoardPose pose = estimateBoardPose(camera, board, d.points);
    in.pairs.push_back({v.name, v.flange->T_base_flange, pose.T_cam_board});
    handeye::BoardObservation obs;
    obs.object_mm = object_mm;
    for (const auto& px : d.points) obs.pixels.emplace_back(px.x, px.y);
    in.observations.push_back(std::move(obs));
  }
  in.setup = "eye-to-hand";
  return in;
}

Input readPairs(const CalibrateHandEyeOptions& o, CalibrateHandEyeResult& r) {
  const PosePairsFile f = readPosePairs(o.pairs_file);
  r.rotation_corrections_max = f.rotation_correction_max;
  r.rotation_correction_key = f.rotation_correction_key;
  r.rotation_corrections = f.rotation_corrections;
  r.unit_warning = f.unit_warning;
  Input in;
  for (const auto& p : f.pairs) in.pairs.push_back({p.name, p.T_base_flange, p.T_cam_board});
  in.setup = f.setup;
  return in;
}

HandEyeMethodResult methodResult(const std::string& name, const Solution& s, const Problem& p) {
  return {name, s, handeye::residualRms(handeye::poseResiduals(p, s.X, s.Y))};
}

// Every method on the same problem, the refinement last (from the linear solution).
void solveAllMethods(const CalibrateHandEyeOptions& o, const Problem& problem, const Input& in,
                     const RigCalibration& calib, CalibrateHandEyeResult& r,
                     const Progress& progress) {
  reportProgress(progress, 0.7, "linear, SHAH and LI solutions");
  const Solution linear = handeye::solveLinear(problem);
  r.methods.push_back(methodResult("linear", linear, problem));
  r.methods.push_back(
      methodResult("shah", handeye::solveOpenCv(problem, handeye::OpenCvMethod::Shah), problem));
  r.methods.push_back(
      methodResult("li", handeye::solveOpenCv(problem, handeye::OpenCvMethod::Li), problem));

  reportProgress(progress, 0.8, "refining");
  if (!in.observations.empty()) {
    handeye::ImageRefineOptions ro;
    ro.robust = o.robust;
    r.refined =
        handeye::refineWithImages(problem, in.observations, calib.camera->model, linear, ro);
    r.rms_reproj_px = r.refined.rms_px;
  } else {
    handeye::PairRefineOptions ro;
    ro.robust = o.robust;
    r.refined = handeye::refineWithPairs(problem, linear, ro);
  }
  r.methods.push_back(methodResult("refined", r.refined.solution, problem));
}

}  // namespace

CalibrateHandEyeResult calibrateHandEye(const CalibrateHandEyeOptions& o,
                                        const Progress& progress) {
  o.check();
  const auto start = std::chrono::steady_clock::now();
  CalibrateHandEyeResult r;
  // Read the files first so a bad one is reported before any work.
  RigCalibration calib;
  if (!o.calib.empty()) calib = readCalibration(o.calib);
  RigCalibration out = calibrationToUpdate(o.out, o.calib, calib);
  fs::path tool_board = o.tool_board;
  if (tool_board.empty() && !o.session.empty() &&
      fs::exists(o.session / "handeye" / "tool_board.yaml"))
    tool_board = o.session / "handeye" / "tool_board.yaml";
  if (!tool_board.empty()) r.T_tool_board = readToolBoard(tool_board);

  Input in;
  if (!o.session.empty()) {
    if (!calib.camera)
      throw std::runtime_error("calibrate handeye: '" + o.calib.string() +
                               "' has no camera section; run `stria calibrate camera` first");
    in = readSession(o, calib.camera->model, r, progress);
  } else {
    in = readPairs(o, r);
  }
  const handeye::Setup setup = handeye::parseSetup(o.setup.empty() ? in.setup : o.setup);
  r.setup = handeye::setupName(setup);
  const Problem problem = handeye::makeProblem(setup, in.pairs);
  handeye::checkMotion(problem);
  r.poses_used = static_cast<int>(problem.A.size());

  reportProgress(progress, 0.65, "checking pose-pair consistency");
  const handeye::ConsistencyReport consistency = handeye::checkConsistency(problem);
  r.inconsistent_pairs = handeye::inconsistentPairNames(problem, consistency);
  r.inconsistent_poses = consistency.inconsistent_poses;

  // Systematic mistakes in the poses (inverted, swapped, metres): re-solved with each fixed.
  r.likely_mistake = handeye::likelyMistake(setup, in.pairs);

  try {
    solveAllMethods(o, problem, in, calib, r, progress);
  } catch (const Cancelled&) {
    throw;
  } catch (const std::runtime_error& e) {
    if (!r.likely_mistake) throw;
    throw std::runtime_error(std::string(e.what()) + " (" + r.likely_mistake->message + ")");
  }

  if (o.cross_validate) {
    handeye::ImageRefineOptions io;
    io.robust = o.robust;
    handeye::PairRefineOptions po;
    po.robust = o.robust;
    r.cross_validation = handeye::crossValidate(problem, in.observations,
                                                calib.camera ? calib.camera->model : CameraModel{},
                                                io, po, scaledProgress(progress, 0.85, 0.98));
  }
  r.method = o.method;
  for (const auto& m : r.methods)
    if (m.method == o.method) r.chosen = m.solution;
  r.residuals = o.method == "refined" && !r.refined.view_rms_px.empty()
                    ? handeye::poseResiduals(problem, r.chosen.X, r.chosen.Y, r.refined.view_rms_px)
                    : handeye::poseResiduals(problem, r.chosen.X, r.chosen.Y);
  const bool eye_to_hand = r.setup == "eye-to-hand";
  if (r.T_tool_board && eye_to_hand) r.T_flange_tool = r.chosen.Y * r.T_tool_board->inverse();

  HandEyeSection h;
  h.setup = r.setup;
  h.method = r.method;
  h.X = r.chosen.X;
  h.Y = r.chosen.Y;
  const auto rms = handeye::residualRms(r.residuals);
  h.rms_rot_deg = rms.rot_deg;
  h.rms_trans_mm = rms.trans_mm;
  h.rms_reproj_px = o.method == "refined" ? r.rms_reproj_px : -1;
  if (o.method == "refined") {
    h.std_X_trans_mm = r.refined.std_X.trans_mm;
    h.std_X_rot_deg = r.refined.std_X.rot_deg;
    h.std_Y_trans_mm = r.refined.std_Y.trans_mm;
    h.std_Y_rot_deg = r.refined.std_Y.rot_deg;
  }
  h.poses_used = r.poses_used;
  h.inconsistent_poses = r.inconsistent_poses;
  h.solved_at = utcNowIso8601();
  out.handeye = h;
  if (r.T_flange_tool) {
    ToolSection t;
    t.T_flange_tool = *r.T_flange_tool;
    t.T_tool_board = *r.T_tool_board;
    t.source = tool_board.filename().string();
    t.solved_at = h.solved_at;
    out.tool = t;
  }
  out.software_version.clear();
  writeCalibration(o.out, out);
  reportProgress(progress, 1.0, "done");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace stria::ops
