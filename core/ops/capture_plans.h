#pragma once
// Captures driven by a plan, the same plans and capture code the wizards use, for the CLI
// (`stria capture camera|handeye`) and any script: the robot is moved through the motion
// executor to each planned station and the image and pose are taken there (ops/capture.h).
// The robot must start with the board in full view of the camera (jogged there, or the virtual
// rig's presentation pose), and its keep-out volumes must be declared (keep_out.h): checked
// before the first probe moves.
#include <filesystem>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/progress.h"
#include "core/handeye/problem.h"
#include "core/ops/camera_view_plan.h"
#include "core/ops/capture.h"
#include "core/ops/handeye_plan.h"
#include "core/ops/motion.h"

namespace stria::ops {

struct PlanCaptureResult {
  int planned = 0;
  std::vector<std::string> captured;  // capture names (view_003, pose_007)
  std::vector<std::string> skipped;   // "view 4 of 12: <why>"
  int keep_out_refused = 0;           // candidates the planner turned down near a keep-out
  std::string last_keep_out;          // why, for the last of them
};

struct CameraPlanCaptureOptions {
  std::string board_spec;  // required: the board on the robot
  int views = 12;
  ViewPlanOptions plan;  // plan.views is set from `views`
  ProbeMoves probes;
  double probe_speed_mm_s = 50, joint_speed_deg_s = 30;
  MotionOptions motion;
  void check() const;  // std::invalid_argument naming the option
};
// The probing and the plan, without visiting: six small probe moves from the current pose
// and back, the board image model from their detections, and the views planned from it (in
// visiting order, from `start_joints`). Throws as capturePlannedCameraViews does.
struct CameraViewPlanFromHere {
  BoardImageModel model;
  std::vector<PlannedView> plan;
  ViewPlanRefusals refusals;
  Eigen::VectorXd start_joints;
};
CameraViewPlanFromHere planCameraViewsFromHere(const CaptureDevices& devices, cv::Size image_size,
                                               const CameraPlanCaptureOptions& options,
                                               const Progress& progress = {});

// Probes how the board moves in the image (six small moves from the current pose), plans
// `views` views that cover the image with tilted boards (camera_view_plan.h), visits them and
// captures camera/view_NNN.png + .yaml at each. Throws std::runtime_error when the board is not
// in view at the start or a probe loses it; a view the robot cannot reach is skipped and listed.
PlanCaptureResult capturePlannedCameraViews(const CaptureDevices& devices,
                                            const std::filesystem::path& session,
                                            const CameraPlanCaptureOptions& options,
                                            const Progress& progress = {});

struct HandEyePlanCaptureOptions {
  std::string board_spec;  // required
  handeye::Setup setup = handeye::Setup::EyeToHand;
  int poses = 12;
  HandEyePlanOptions plan;  // plan.poses is set from `poses`
  double joint_speed_deg_s = 30;
  MotionOptions motion;
  void check() const;
};
// The hand-eye plan around the current pose: three probe stations first; from their captures a
// linear estimate, then the rest planned to keep the board in view; handeye/pose_NNN.png + .yaml
// at each. `camera` measures the board poses for the estimate.
PlanCaptureResult capturePlannedHandEyePoses(const CaptureDevices& devices,
                                             const std::filesystem::path& session,
                                             const CameraModel& camera,
                                             const HandEyePlanCaptureOptions& options,
                                             const Progress& progress = {});

}  // namespace stria::ops
