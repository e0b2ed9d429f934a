#pragma once
// The hand-eye wizard's captured poses: what is in session/handeye/ (pose_NNN.png + .yaml), each
// with the board found in its image and its pose from PnP with the calibrated camera, and the
// live checks over all of them (motion diversity, pair consistency, a rough linear estimate that
// aims the rest of the plan). Everything here calls core; nothing is solved twice: the final
// solve is ops::calibrateHandEye on the same folder.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/board_pose.h"
#include "core/handeye/consistency.h"
#include "core/handeye/motion_check.h"
#include "core/io/session.h"
#include "core/ops/handeye_plan.h"

namespace stria::ops {

struct HandEyeCapture {
  std::string name;  // pose_003
  std::filesystem::path image;
  std::optional<RobotPoseRecord> flange;
  bool board_found = false;
  std::vector<cv::Point2f> corners;
  std::optional<BoardPose> board;  // when found and a camera is known
  std::string problem;             // why the pose cannot be used; empty when it can
  bool usable() const { return problem.empty() && flange && board; }
};

// Detects the board in `pixels` (sector-based detector, see the .cpp) and measures its pose (the
// camera may be null: no pose then).
HandEyeCapture analyseCapture(const std::string& name, const std::filesystem::path& image,
                              const cv::Mat& pixels, const std::optional<RobotPoseRecord>& flange,
                              const BoardSpec& board, const CameraModel* camera);

// Every pose_NNN in session/handeye/, analysed (resume). Unreadable images are listed with
// their problem, not thrown.
std::vector<HandEyeCapture> loadHandEyeCaptures(const std::filesystem::path& session,
                                                const BoardSpec& board, const CameraModel* camera);

struct HandEyeChecks {
  int usable = 0;
  std::optional<handeye::MotionStats> motion;  // with >= 3 usable poses
  std::string motion_problem;                  // checkMotion's message; empty when it passes
  std::optional<handeye::ConsistencyReport> consistency;
  std::vector<std::string> inconsistent_poses;
  std::vector<std::string> inconsistent_pairs;
  std::optional<HandEyeEstimate> estimate;  // linear solution, when the motion allows one
};
HandEyeChecks checkHandEyeCaptures(const std::vector<HandEyeCapture>& captures,
                                   handeye::Setup setup);

}  // namespace stria::ops
