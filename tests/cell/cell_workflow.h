#pragma once
// The whole method run on a set of devices, as an engineer would run it on a real cell:
// camera-calibration views, hand-eye poses and galvo board poses captured by driving the robot,
// calibrated from what is on disk; then the board is taken off, the robot parked, the prism
// scanned and located, and the robot moved so the tool is on its vertex. Runs the same on the
// in-process virtual rig and on real drivers connected to `stria virtual-cell`.
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <string>

#include "core/geometry/transform.h"
#include "core/ops/capture.h"
#include "core/sim/rig.h"

namespace stria::test {

struct CellWorkflowPlan {
  int camera_views = 10;
  int handeye_poses = 8;
  int galvo_poses = 3;
  int galvo_voltages = 7;
  int scan_steps = 200;
};

struct CellWorkflowResult {
  double fx = 0, fy = 0, camera_rms_px = 0;
  Pose T_base_cam = Pose::Identity();
  double galvo_rms_mm = 0;
  int valid_points = 0;
  Eigen::Vector3d vertex_base = Eigen::Vector3d::Zero();
  Pose T_base_flange_planned = Pose::Identity();
  Pose T_base_flange_reached = Pose::Identity();  // as the controller reports it
  std::string timings;
};

// `set_board(mounted)` is the operator taking the board on or off the tool; `park_joints` is
// where the operator parks the robot out of view for the scan. The rig (truth) is used only to
// choose where to drive the robot.
CellWorkflowResult runCellWorkflow(const ops::CaptureDevices& devices, const sim::Rig& rig,
                                   const std::function<void(bool)>& set_board,
                                   const Eigen::VectorXd& park_joints,
                                   const std::filesystem::path& work,
                                   const CellWorkflowPlan& plan = {});

}  // namespace stria::test
