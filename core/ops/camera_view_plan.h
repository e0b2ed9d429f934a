#pragma once
// Robot poses for camera-calibration views, planned without any calibration: the robot holds
// the board in front of the camera (jogged there, or "Present board" on the virtual rig), makes
// six small probe moves (three translations, three rotations about its flange), and how the
// board moved in the image tells where the board's centre is on the flange, which way the camera
// looks and roughly how far away it is. The views then tilt the board 15-40 degrees about that
// centre around varied axes, shift it across the image and change its distance, each checked
// to keep the whole board in the image (by the same image model) and reachable by the robot's
// own kinematics. Uses only the robot's reported poses and the board detections.
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/camera/board.h"
#include "core/devices/robot.h"
#include "core/geometry/transform.h"

namespace stria::ops {

struct ProbeMoves {
  double step_mm = 15;  // translation probes along base x, y, z
  double step_deg = 4;  // rotation probes about base x, y, z through the flange origin
};

// The six probe poses around `start` (translations first, then rotations).
std::vector<Pose> probePoses(const Pose& start, const ProbeMoves& moves = {});

// How the board moves in the image when the robot moves, linearised at the start pose.
struct BoardImageModel {
  cv::Size image_size;
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // board centre in the image at start
  double size_px = 0;  // sqrt of the area of the outer corner quad at start
  Eigen::Matrix<double, 2, 3> J = Eigen::Matrix<double, 2, 3>::Zero();  // px per mm (base)
  Eigen::Vector3d centre_base = Eigen::Vector3d::Zero();                // board centre, base frame
  Eigen::Vector3d centre_flange = Eigen::Vector3d::Zero();  // the same in the flange frame
  Eigen::Vector3d view_dir = Eigen::Vector3d::UnitZ();      // unit, from the camera to the board
  double distance_mm = 0;                                   // camera to board centre
  std::vector<Eigen::Vector3d> outline_base;  // the board's printed area at start, base frame
  Pose T_base_flange_start = Pose::Identity();

  // Where a base-frame point appears in the image (perspective about the estimated camera
  // centre, scaled by the probed Jacobian).
  Eigen::Vector2d project(const Eigen::Vector3d& p_base) const;
};

// Fits the model from the corners at `start` and at each of probePoses(start, moves) (same
// order). Throws std::runtime_error saying what went wrong (a probe lost the board, the board
// did not change size when moving along the view, degenerate motions).
BoardImageModel fitBoardImageModel(const BoardSpec& board, cv::Size image_size, const Pose& start,
                                   const std::vector<cv::Point2f>& start_corners,
                                   const ProbeMoves& moves,
                                   const std::vector<std::vector<cv::Point2f>>& probe_corners);

struct ViewPlanOptions {
  int views = 15;
  double min_tilt_deg = 15, max_tilt_deg = 40;
  double max_twist_deg = 12;                        // about the view direction
  double min_distance = 0.82, max_distance = 1.04;  // times the start distance
  double image_margin = 0.025;                      // of the image width, kept free at the border
  double max_joint_change_deg = 110;                // from the start joints (no wrist flips)
  uint64_t seed = 1;
};

struct PlannedView {
  Pose T_base_flange = Pose::Identity();
  Eigen::VectorXd joints;  // nominal IK solution, radians
  double tilt_deg = 0, twist_deg = 0, distance_mm = 0;
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // predicted board centre
};

// Candidates the planner turned down, and why (for the user when fewer views come out).
struct ViewPlanRefusals {
  int unreachable = 0;        // joint limits, workspace box, joint change
  int keep_out = 0;           // the board or flange in a keep-out volume, at the view or on the way
  std::string last_keep_out;  // the last such reason, for the message
};

// Plans up to options.views views (fewer when not enough candidates are visible, reachable and
// clear of the keep-out volumes; the caller reports how many), in the order to visit them
// (nearest in joint space next). `start_joints` seeds the IK. Every view and the joint move to it
// from the previous one (from the start for the first) keeps the board's printed area and the
// flange out of `workspace.keep_out`; throws std::runtime_error when no keep-out is declared.
std::vector<PlannedView> planCameraViews(const BoardImageModel& model, const DhRobot& robot,
                                         const WorkspaceBox& workspace,
                                         const Eigen::VectorXd& start_joints,
                                         const ViewPlanOptions& options = {},
                                         ViewPlanRefusals* refusals = nullptr);

// The board's printed area as the model saw it at the start (outline and an interior grid),
// grown by 10 % on every side for the plate's unknown white margin, and each point also where a
// start tilted up to 17 deg either way would put it along the view (the outline assumes a
// square-on start), in the flange frame: what the keep-out checks carry.
std::vector<Eigen::Vector3d> boardPointsOnFlange(const BoardImageModel& model);

// True when the model predicts the whole board outline inside the image with `margin_px` to
// spare, seen from its front, after the flange moved from the start pose to `T_base_flange`.
bool predictBoardVisible(const BoardImageModel& model, const Pose& T_base_flange, double margin_px);

}  // namespace stria::ops
