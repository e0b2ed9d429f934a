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
#include "core/handeye/pose_covariance.h"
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
  try {
    handeye::parseMethod(method);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("calibrate handeye: ") + e.what());
  }
  if (!setup.empty()) handeye::parseSetup(setup);
  if (out.empty()) throw std::invalid_argument("calibrate handeye: --out is required");
  if (!session.empty() && !fs::is_directory(session / "handeye"))
    throw std::invalid_argument("calibrate handeye: '" + (session / "handeye").string() +
                                "' does not exist (no hand-eye captures in the session)");
  if (!pairs_file.empty() && !fs::exists(pairs_file))
    throw std::invalid_argument("calibrate handeye: pairs file '" + pairs_file.string() +
                                "' does not exist");
  if (!(tool_board_sigma_mm >= 0) || !(tool_board_sigma_deg >= 0))
    throw std::invalid_argument("calibrate handeye: --tool-board-sigma must be >= 0");
  if (!tool_board.empty() && !fs::exists(tool_board))
    throw std::invalid_argument("calibrate handeye: --tool-board '" + tool_board.string() +
                                "' does not exist");
}

namespace {

void readToolBoardInto(HandEyeData& in, const fs::path& file) {
  in.T_tool_board = readToolBoard(file);
  in.tool_board_source = file.filename().string();
}

}  // namespace

HandEyeData readHandEyeSession(const fs::path& session, const CameraModel& camera,
                               const fs::path& tool_board, const Progress& progress) {
  const BoardSpec board = sessionBoard(session);
  const fs::path dir = session / "handeye";
  const auto views = listCaptureViews(dir);
  if (views.empty())
    throw std::runtime_error("calibrate handeye: no images in '" + dir.string() + "'");
  HandEyeData in;
  in.camera = camera;
  if (!tool_board.empty())
    readToolBoardInto(in, tool_board);
  else if (fs::exists(dir / "tool_board.yaml"))
    readToolBoardInto(in, dir / "tool_board.yaml");
  for (size_t k = 0; k < views.size(); ++k) {
    const CaptureView& v = views[k];
    reportProgress(progress, static_cast<double>(k) / views.size(),
                   "detecting the board in " + v.name);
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
      in.skipped_views.push_back(v.name + ": board not found");
      continue;
    }
    if (!d.orientation_unique)
      throw std::runtime_error(
          "calibrate handeye: board " + board.toString() +
          " looks the same after a half turn, so its frame is ambiguous between views; use a "
          "chessboard whose column and row counts add up to an odd number, or an asymmetric "
          "circle grid");
    // A board seen in part (ChArUco) gives its points with ids: only those enter the refinement.
    const BoardPose pose = estimateBoardPose(camera, board, d);
    in.pairs.push_back({v.name, v.flange->T_base_flange, pose.T_cam_board});
    handeye::BoardObservation obs;
    for (const auto& p : detectedObjectPoints(board, d)) obs.object_mm.emplace_back(p.x, p.y, p.z);
    for (const auto& px : d.points) obs.pixels.emplace_back(px.x, px.y);
    in.observations.push_back(std::move(obs));
  }
  in.setup = "eye-to-hand";
  return in;
}

HandEyeData readHandEyePairs(const fs::path& pairs_file, const fs::path& tool_board) {
  const PosePairsFile f = readPosePairs(pairs_file);
  HandEyeData in;
  if (!tool_board.empty()) readToolBoardInto(in, tool_board);
  in.rotation_corrections_max = f.rotation_correction_max;
  in.rotation_correction_key = f.rotation_correction_key;
  in.rotation_corrections = f.rotation_corrections;
  in.unit_warning = f.unit_warning;
  for (const auto& p : f.pairs) in.pairs.push_back({p.name, p.T_base_flange, p.T_cam_board});
  in.setup = f.setup;
  return in;
}

namespace {

HandEyeMethodResult methodResult(handeye::Method method, const Solution& s, const Problem& p) {
  return {handeye::methodName(method), s,
          handeye::residualRms(handeye::poseResiduals(p, s.X, s.Y))};
}

// Every method of the table on the same problem; the refinement last, from the linear solution.
void solveAllMethods(const HandEyeData& in, const HandEyeParams& params, const Problem& problem,
                     CalibrateHandEyeResult& r, const Progress& progress) {
  reportProgress(progress, 0.1, "closed-form solutions");
  std::optional<Solution> linear;
  for (const auto& m : handeye::methods()) {
    if (!m.solve) continue;
    const Solution s = m.solve(problem);
    if (m.value == handeye::Method::Linear) linear = s;
    r.methods.push_back(methodResult(m.value, s, problem));
  }
  reportProgress(progress, 0.4, "refining");
  if (!in.observations.empty()) {
    handeye::ImageRefineOptions ro;
    ro.robust = params.robust;
    r.refined = handeye::refineWithImages(problem, in.observations, *in.camera, *linear, ro);
    r.rms_reproj_px = r.refined.rms_px;
  } else {
    handeye::PairRefineOptions ro;
    ro.robust = params.robust;
    r.refined = handeye::refineWithPairs(problem, *linear, ro);
  }
  r.methods.push_back(methodResult(handeye::Method::Refined, r.refined.solution, problem));
}

}  // namespace

CalibrateHandEyeResult solveHandEye(const HandEyeData& in, const HandEyeParams& params,
                                    const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  if (!in.observations.empty() && (!in.camera || in.observations.size() != in.pairs.size()))
    throw std::invalid_argument(
        "calibrate handeye: board observations need the camera and one observation per pair");
  CalibrateHandEyeResult r;
  r.skipped_views = in.skipped_views;
  r.rotation_corrections_max = in.rotation_corrections_max;
  r.rotation_correction_key = in.rotation_correction_key;
  r.rotation_corrections = in.rotation_corrections;
  r.unit_warning = in.unit_warning;
  r.T_tool_board = in.T_tool_board;
  const handeye::Setup setup = params.setup ? *params.setup : handeye::parseSetup(in.setup);
  r.setup = handeye::setupName(setup);
  const Problem problem = handeye::makeProblem(setup, in.pairs);
  handeye::checkMotion(problem);
  r.poses_used = static_cast<int>(problem.A.size());

  reportProgress(progress, 0.05, "checking pose-pair consistency");
  const handeye::ConsistencyReport consistency = handeye::checkConsistency(problem);
  r.inconsistent_pairs = handeye::inconsistentPairNames(problem, consistency);
  r.inconsistent_poses = consistency.inconsistent_poses;

  // Systematic mistakes in the poses (inverted, swapped, metres): re-solved with each fixed.
  r.likely_mistake = handeye::likelyMistake(setup, in.pairs);

  try {
    solveAllMethods(in, params, problem, r, scaledProgress(progress, 0.1, 0.7));
  } catch (const Cancelled&) {
    throw;
  } catch (const std::runtime_error& e) {
    if (!r.likely_mistake) throw;
    throw std::runtime_error(std::string(e.what()) + " (" + r.likely_mistake->message + ")");
  }

  if (params.cross_validate) {
    handeye::ImageRefineOptions io;
    io.robust = params.robust;
    handeye::PairRefineOptions po;
    po.robust = params.robust;
    r.cross_validation =
        handeye::crossValidate(problem, in.observations, in.camera ? *in.camera : CameraModel{}, io,
                               po, scaledProgress(progress, 0.7, 0.98));
  }
  const bool refined = params.method == handeye::Method::Refined;
  r.method = handeye::methodName(params.method);
  for (const auto& m : r.methods)
    if (m.method == r.method) r.chosen = m.solution;
  r.residuals = refined && !r.refined.view_rms_px.empty()
                    ? handeye::poseResiduals(problem, r.chosen.X, r.chosen.Y, r.refined.view_rms_px)
                    : handeye::poseResiduals(problem, r.chosen.X, r.chosen.Y);
  const bool eye_to_hand = setup == handeye::Setup::EyeToHand;
  if (r.T_tool_board && eye_to_hand) r.T_flange_tool = r.chosen.Y * r.T_tool_board->inverse();
  if (r.T_flange_tool && refined) {
    r.tool_covariance = handeye::composedCovariance(r.chosen.Y, r.T_tool_board->inverse(),
                                                    r.refined.covariance.bottomRightCorner<6, 6>());
    if (in.tool_board_sigma_mm > 0 || in.tool_board_sigma_deg > 0)
      *r.tool_covariance +=
          handeye::drawingCovariance(r.chosen.Y, *r.T_tool_board,
                                     in.tool_board_sigma_deg * M_PI / 180, in.tool_board_sigma_mm);
    r.std_tool = handeye::poseStd(*r.tool_covariance);
  }

  HandEyeSection& h = r.section;
  h.setup = r.setup;
  h.method = r.method;
  h.X = r.chosen.X;
  h.Y = r.chosen.Y;
  const auto rms = handeye::residualRms(r.residuals);
  h.rms_rot_deg = rms.rot_deg;
  h.rms_trans_mm = rms.trans_mm;
  h.rms_reproj_px = refined ? r.rms_reproj_px : -1;
  if (refined) {
    h.std_X_trans_mm = r.refined.std_X.trans_mm;
    h.std_X_rot_deg = r.refined.std_X.rot_deg;
    h.std_Y_trans_mm = r.refined.std_Y.trans_mm;
    h.std_Y_rot_deg = r.refined.std_Y.rot_deg;
    h.covariance = r.refined.covariance;
    h.noise_image_px = r.refined.sigma_px;
    h.robot_sigma_rot_deg = r.refined.sigmas_used.rot_B_rad * 180 / M_PI;
    h.robot_sigma_trans_mm = r.refined.sigmas_used.trans_B_mm;
  }
  h.poses_used = r.poses_used;
  h.inconsistent_poses = r.inconsistent_poses;
  h.solved_at = utcNowIso8601();
  if (r.T_flange_tool) {
    ToolSection t;
    t.T_flange_tool = *r.T_flange_tool;
    t.T_tool_board = *r.T_tool_board;
    t.covariance = r.tool_covariance;
    t.source = in.tool_board_source;
    t.solved_at = h.solved_at;
    r.tool_section = t;
  }
  reportProgress(progress, 1.0, "done");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

CalibrateHandEyeResult calibrateHandEye(const CalibrateHandEyeOptions& o,
                                        const Progress& progress) {
  o.check();
  const auto start = std::chrono::steady_clock::now();
  // Read the files first so a bad one is reported before any work.
  RigCalibration calib;
  if (!o.calib.empty()) calib = readCalibration(o.calib);
  RigCalibration out = calibrationToUpdate(o.out, o.calib, calib);
  // The mount drawing before the images, so a bad one is reported before the detection.
  if (!o.tool_board.empty()) readToolBoard(o.tool_board);

  HandEyeData in;
  if (!o.session.empty()) {
    if (!calib.camera)
      throw std::runtime_error("calibrate handeye: '" + o.calib.string() +
                               "' has no camera section; run `stria calibrate camera` first");
    in = readHandEyeSession(o.session, calib.camera->model, o.tool_board,
                            scaledProgress(progress, 0, 0.6));
  } else {
    in = readHandEyePairs(o.pairs_file, o.tool_board);
  }
  HandEyeParams params;
  if (!o.setup.empty()) params.setup = handeye::parseSetup(o.setup);
  params.method = handeye::parseMethod(o.method);
  params.robust = o.robust;
  params.cross_validate = o.cross_validate;
  in.tool_board_sigma_mm = o.tool_board_sigma_mm;
  in.tool_board_sigma_deg = o.tool_board_sigma_deg;
  CalibrateHandEyeResult r = solveHandEye(in, params, scaledProgress(progress, 0.6, 0.98));

  writeCalibration(o.out, withHandEyeResult(std::move(out), r));
  reportProgress(progress, 1.0, "done");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

RigCalibration withHandEyeResult(RigCalibration calib, const CalibrateHandEyeResult& result) {
  calib.handeye = result.section;
  if (result.tool_section) calib.tool = result.tool_section;
  calib.software_version.clear();  // the writer's own version
  return calib;
}

}  // namespace stria::ops
