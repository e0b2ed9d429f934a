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

#include "core/geometry/progress.h"
#include "core/handeye/cross_validation.h"
#include "core/handeye/mistakes.h"
#include "core/handeye/problem.h"
#include "core/handeye/refined.h"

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
  // Leave-one-pose-out: each station predicted from the others (handeye/cross_validation.h);
  // one more refinement per pose. `stria calibrate handeye --cross-validate`.
  bool cross_validate = false;
  void check() const;
};

struct HandEyeMethodResult {
  std::string method;  // linear | shah | li | refined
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
  std::optional<handeye::CrossValidation> cross_validation;  // with options.cross_validate
  int poses_used = 0;
  double rms_reproj_px = -1;
  double seconds = 0;
};

CalibrateHandEyeResult calibrateHandEye(const CalibrateHandEyeOptions& options,
                                        const Progress& progress = {});

}  // namespace stria::ops
