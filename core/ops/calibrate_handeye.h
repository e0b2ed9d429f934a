#pragma once
// `stria calibrate handeye`: hand-eye and tool calibration together (paper 3.2-3.3, Eq. 6-11).
// Input is a session's handeye/ folder (images + flange pose files; board poses measured with the
// calibrated camera) or a pose-pairs file. Every method is run on the same input so the report
// can compare them: the paper's two-step linear solution, OpenCV's SHAH and LI, and the
// refinement (corner reprojection over all views with images, maximum likelihood over both
// poses' noise with pairs only). One of them is saved in the calibration file's handeye section,
// and with a board-on-tool drawing the tool frame T_flange_tool = T_flange_board *
// inverse(T_tool_board) in its tool section.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/progress.h"
#include "core/handeye/cross_validation.h"
#include "core/handeye/methods.h"
#include "core/handeye/mistakes.h"
#include "core/handeye/problem.h"
#include "core/handeye/refined.h"
#include "core/io/calibration_file.h"

namespace stria::ops {

struct CalibrateHandEyeOptions {
  std::filesystem::path session;     // with handeye/pose_NNN.png + .yaml (needs calib), or
  std::filesystem::path pairs_file;  // a pose-pairs file
  std::filesystem::path calib;       // calibration file with a camera section (session route)
  std::string setup;                 // eye-to-hand | eye-in-hand; empty: the pairs file's, or
                                     // eye-to-hand
  std::string method = "refined";    // linear | shah | li | refined: the one saved
  std::filesystem::path tool_board;  // mount drawing; empty: session/handeye/tool_board.yaml
                                     // when it exists
  std::filesystem::path out;         // calibration file to write (may equal calib)
  bool robust = false;               // Huber loss in the refinement
  // The mount drawing's stated accuracy, 1 sigma per axis (mm, deg; 0: none stated): added to
  // the tool's covariance (`--tool-board-sigma MM,DEG`).
  double tool_board_sigma_mm = 0, tool_board_sigma_deg = 0;
  // Leave-one-pose-out: each station predicted from the others (handeye/cross_validation.h);
  // one more refinement per pose. `stria calibrate handeye --cross-validate`.
  bool cross_validate = false;
  void check() const;
};

struct HandEyeMethodResult {
  std::string method;  // handeye::methodName(): linear | shah | li | refined
  handeye::Solution solution;
  handeye::ResidualRms rms;
};

struct CalibrateHandEyeResult {
  std::string setup, method;
  handeye::Solution chosen;
  std::vector<HandEyeMethodResult> methods;
  std::vector<handeye::PoseResidual> residuals;  // of the chosen method
  handeye::Refined refined;                      // std and sigmas of the refinement
  std::vector<std::string> inconsistent_pairs;   // "pose_003-pose_007"
  std::vector<std::string> inconsistent_poses;
  std::vector<std::string> skipped_views;  // "pose_004: board not found"
  // Pairs file route: the largest rotation correction the reader applied (|R_nearest - R|,
  // Frobenius; 0 when none), where, and how many rotation blocks were corrected.
  double rotation_corrections_max = 0;
  std::string rotation_correction_key;
  int rotation_corrections = 0;
  std::string unit_warning;  // translations that do not fit the file's unit; "" when they do
  // Set when one of the usual pose-file mistakes (handeye/mistakes.h) fits decisively better than
  // the data as given; the calibration itself is still solved from the data as given.
  std::optional<handeye::MistakeFit> likely_mistake;
  std::optional<Pose> T_flange_tool, T_tool_board;
  // The refined tool's covariance (rotation rad, translation mm, flange-frame axes): Y's, plus
  // the drawing's stated accuracy when given; and its std. Only with the refinement and a tool.
  std::optional<Eigen::Matrix<double, 6, 6>> tool_covariance;
  handeye::PoseStd std_tool;
  std::optional<handeye::CrossValidation> cross_validation;  // with options.cross_validate
  // The calibration file's sections this result makes (what calibrateHandEye writes and the
  // workbench saves); the tool section only with a board-on-tool drawing in eye-to-hand.
  HandEyeSection section;
  std::optional<ToolSection> tool_section;
  int poses_used = 0;
  double rms_reproj_px = -1;
  double seconds = 0;
};

// The operation on data. The views of a session (board corners found in each image with the
// calibrated camera) or the pairs of a pose-pairs file, and what the readers found on the way.
struct HandEyeData {
  std::vector<handeye::PosePair> pairs;
  std::vector<handeye::BoardObservation> observations;       // one per pair with images; else empty
  std::optional<CameraModel> camera;                         // the camera of the observations
  std::string setup = "eye-to-hand";                         // the data's own (a pairs file's)
  std::optional<Pose> T_tool_board;                          // the board-on-tool drawing
  std::string tool_board_source;                             // its file name, for the tool section
  double tool_board_sigma_mm = 0, tool_board_sigma_deg = 0;  // its stated accuracy (1 sigma)
  std::vector<std::string> skipped_views;                    // "pose_004: board not found"
  // What the pose-pairs reader corrected or noticed (CalibrateHandEyeResult has the meaning).
  double rotation_corrections_max = 0;
  std::string rotation_correction_key;
  int rotation_corrections = 0;
  std::string unit_warning;
};

struct HandEyeParams {
  std::optional<handeye::Setup> setup;  // empty: the data's
  handeye::Method method = handeye::Method::Refined;
  bool robust = false;
  bool cross_validate = false;
};

// Every method on the same data; the chosen one in `section`. Throws std::runtime_error when
// the motion is degenerate or a solver fails (naming the likely pose-file mistake when one fits).
CalibrateHandEyeResult solveHandEye(const HandEyeData& data, const HandEyeParams& params,
                                    const Progress& progress = {});

// Readers (file adapters): a session's handeye/ folder with the calibrated camera (the board
// is detected in every image; the mount drawing tool_board.yaml is read when present), and a
// pose-pairs file. Errors name the file.
// `tool_board`: the mount drawing to use instead of the session's tool_board.yaml.
HandEyeData readHandEyeSession(const std::filesystem::path& session, const CameraModel& camera,
                               const std::filesystem::path& tool_board = {},
                               const Progress& progress = {});
HandEyeData readHandEyePairs(const std::filesystem::path& pairs_file,
                             const std::filesystem::path& tool_board = {});

// `calib` with the result's hand-eye (and tool) sections: what is saved, by the CLI and the
// workbench alike.
RigCalibration withHandEyeResult(RigCalibration calib, const CalibrateHandEyeResult& result);

// The file adapter behind `stria calibrate handeye`: reads the files the options name, solves,
// and writes the sections into options.out.
CalibrateHandEyeResult calibrateHandEye(const CalibrateHandEyeOptions& options,
                                        const Progress& progress = {});

}  // namespace stria::ops
