#include "core/ops/handeye_captures.h"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "core/camera/detect.h"
#include "core/handeye/linear_solver.h"

namespace stria::ops {
namespace fs = std::filesystem;

HandEyeCapture analyseCapture(const std::string& name, const fs::path& image, const cv::Mat& pixels,
                              const std::optional<RobotPoseRecord>& flange, const BoardSpec& board,
                              const CameraModel* camera) {
  HandEyeCapture c;
  c.name = name;
  c.image = image;
  c.flange = flange;
  if (pixels.empty()) {
    c.problem = "image not readable";
    return c;
  }
  if (!flange) c.problem = "no flange pose file";
  // The sector-based detector only: the classic fallback of the automatic one can take minutes
  // on an image without a board (noise gives it countless candidate quads). The solve detects
  // again with the automatic detector (SB plus sub-pixel refinement), so the checks here see the
  // same board, to a fraction of a pixel.
  const Detection d = detectBoard(pixels, board, ChessboardDetector::SectorBased);
  c.board_found = d.found;
  c.corners = d.points;
  if (!d.found) {
    if (c.problem.empty()) c.problem = "board not found; delete it before solving";
    return c;
  }
  if (!d.orientation_unique && c.problem.empty())
    c.problem = "board looks the same after a half turn (ambiguous frame)";
  if (camera) {
    if (pixels.cols != camera->width || pixels.rows != camera->height) {
      if (c.problem.empty()) c.problem = "image size differs from the calibrated camera";
    } else {
      c.board = estimateBoardPose(*camera, board, d.points);
    }
  }
  return c;
}

std::vector<HandEyeCapture> loadHandEyeCaptures(const fs::path& session, const BoardSpec& board,
                                                const CameraModel* camera) {
  const fs::path dir = session / "handeye";
  std::vector<HandEyeCapture> out;
  if (!fs::is_directory(dir)) return out;
  for (const CaptureView& v : listCaptureViews(dir)) {
    const cv::Mat pixels = cv::imread(v.image.string(), cv::IMREAD_UNCHANGED);
    out.push_back(analyseCapture(v.name, v.image, pixels, v.flange, board, camera));
  }
  return out;
}

HandEyeChecks checkHandEyeCaptures(const std::vector<HandEyeCapture>& captures,
                                   handeye::Setup setup) {
  HandEyeChecks checks;
  std::vector<handeye::PosePair> pairs;
  for (const auto& c : captures)
    if (c.usable()) pairs.push_back({c.name, c.flange->T_base_flange, c.board->T_cam_board});
  checks.usable = static_cast<int>(pairs.size());
  if (pairs.size() < 3) return checks;
  const handeye::Problem problem = handeye::makeProblem(setup, pairs);
  checks.motion = handeye::motionStats(problem);
  try {
    handeye::checkMotion(problem);
  } catch (const handeye::HandEyeMotionError& e) {
    checks.motion_problem = e.what();
  }
  checks.consistency = handeye::checkConsistency(problem);
  checks.inconsistent_poses = checks.consistency->inconsistent_poses;
  checks.inconsistent_pairs = handeye::inconsistentPairNames(problem, *checks.consistency);
  if (checks.motion_problem.empty()) {
    const handeye::Solution s = handeye::solveLinear(problem);
    checks.estimate = HandEyeEstimate{setup, s.X, s.Y};
  }
  return checks;
}

}  // namespace stria::ops
