#pragma once
// The hand-eye wizard's pose plan: flange poses around a centre pose that turn the moving part
// (the board on the tool, or the camera on the flange) by 8-30 deg about axes spread over the
// sphere, so the relative motions determine X and Y well (docs/handeye.md, motion check).
//
// Only what the robot reports and its nominal kinematics are used, plus, once three poses are
// captured, a rough linear hand-eye estimate from them. Turning the moving part about the board
// centre keeps the board in view, but where the board sits on the flange is what the calibration
// finds out. So a plan made without an estimate holds only three "probe" stations (the centre
// and two 8-deg turns about the flange's own axes, small enough to keep the board in view); the
// rest is planned from the estimate once those are captured (`deferred`). With an estimate every
// pose is also checked to keep the whole board in the image. Every pose is checked with
// checkReach (joint limits, workspace box) and against the keep-out volumes before it is offered.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/board.h"
#include "core/camera/camera_model.h"
#include "core/geometry/transform.h"
#include "core/handeye/problem.h"
#include "core/robot/dh_robot.h"
#include "core/robot/positioning.h"

namespace stria::ops {

struct HandEyePlanOptions {
  int poses = 15;  // total, probe stations included
  double min_rotation_deg = 8, max_rotation_deg = 30;
  double max_offset_mm = 40;  // random shifts of the pivot, so the board covers more of the image
  double margin_px = 20;      // the board must stay this far inside the image
  double max_tilt_deg = 55;   // between the board normal and the camera's line of sight
  unsigned seed = 1;
  void check() const;  // throws std::invalid_argument naming the field
};

// A rough solution of X * A_i = B_i * Y (canonical form, problem.h) from the captures so far.
struct HandEyeEstimate {
  handeye::Setup setup = handeye::Setup::EyeToHand;
  Pose X = Pose::Identity(), Y = Pose::Identity();
};

struct PlannedPose {
  Pose T_base_flange = Pose::Identity();
  Eigen::VectorXd joints;  // radians, from checkReach (nearest to the centre joints)
  double angle_deg = 0;    // turn from the centre pose
  Eigen::Vector3d axis_base = Eigen::Vector3d::UnitZ();
  bool probe = false;  // planned without an estimate
};

struct HandEyePlanInput {
  const DhRobot* kinematics = nullptr;
  WorkspaceBox workspace;
  Eigen::VectorXd centre_joints;          // the robot's reported joints at the centre pose
  Pose T_base_centre = Pose::Identity();  // the reported flange pose there
  handeye::Setup setup = handeye::Setup::EyeToHand;
  CameraModel camera;
  BoardSpec board;
  std::optional<HandEyeEstimate> estimate;
  // Eye-in-hand probes turn about the point this far along the flange z (about where the camera
  // looks); 0: about the flange origin.
  double probe_pivot_mm = 0;
  // Points of what the flange carries that the caller knows (flange frame), kept out of
  // workspace.keep_out with the flange. With an estimate the planner adds the board (eye-to-hand)
  // or the camera and its bracket (eye-in-hand) itself.
  std::vector<Eigen::Vector3d> carried_flange;
};

struct HandEyePlan {
  std::vector<PlannedPose> poses;
  int deferred = 0;                      // poses still to plan once the probes are captured
  int unreachable = 0, out_of_view = 0;  // candidates refused while planning
  int keep_out = 0;           // candidates (or the moves to them) entering a keep-out volume
  std::string last_keep_out;  // why, for the last of them
};

// Throws std::invalid_argument for bad options or input (no kinematics, joint count), and
// std::runtime_error when the robot's keep-out volumes are not declared (keep_out.h). Every
// pose, and the joint move to it from the previous one in visiting order, keeps the flange and
// the carried points out of the keep-out volumes.
HandEyePlan planHandEyePoses(const HandEyePlanInput& input, const HandEyePlanOptions& options);

// The board pose the camera would measure at `T_base_flange` under `estimate`.
Pose predictedCamBoard(const HandEyeEstimate& estimate, const Pose& T_base_flange);
// True when the whole board (outer squares included) projects inside the image with
// `margin_px` to spare, in front of the camera, tilted less than `max_tilt_deg`.
bool boardInView(const CameraModel& camera, const BoardSpec& board, const Pose& T_cam_board,
                 double margin_px, double max_tilt_deg);

}  // namespace stria::ops
