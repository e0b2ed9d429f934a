#pragma once
// ground_truth.yaml: what the virtual rig really was when it rendered a session. Only tests and
// accuracy reports (stria demo) read it; estimation code never does.
#include <filesystem>
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/transform.h"

namespace stria::sim {

struct GroundTruthView {
  std::string name;
  Pose T_cam_board = Pose::Identity();
  Pose T_base_flange = Pose::Identity();  // true flange pose (not what the controller reported)
};

// One board pose of the galvo capture set, with the true mirror angle of every laser image.
struct GroundTruthGalvoPose {
  std::string name;
  Pose T_cam_board = Pose::Identity();
  std::vector<double> voltages;
  std::vector<double> mirror_angles_rad;  // including jitter
};

struct GroundTruthScan {
  std::string name;
  std::vector<double> voltages;
  std::vector<double> mirror_angles_rad;
  // A fixed-laser plate capture (scan/plate_NNN): the plain plate's pose; its face is the
  // plate frame's z = 0 plane.
  bool has_plate = false;
  Pose T_cam_plate = Pose::Identity();
};

struct GroundTruth {
  int format_version = 1;
  std::string rig;
  uint64_t seed = 0;
  CameraModel camera;
  Pose T_base_cam = Pose::Identity();
  Pose T_flange_board = Pose::Identity();
  Pose T_flange_tool = Pose::Identity();
  Pose T_tool_board = Pose::Identity();  // as on the mount drawing (without the mount error)
  Pose T_cam_galvo = Pose::Identity();
  std::vector<GroundTruthView> camera_views;
  std::vector<GroundTruthView> handeye_views;
  std::vector<GroundTruthGalvoPose> galvo_poses;
  std::vector<GroundTruthScan> scans;
  // A rig without galvo: its fixed laser's plane in the camera, n . x = d_mm, and the board poses
  // of its laser/ set (one laser image each, at 0 V).
  bool fixed_laser = false;
  Eigen::Vector3d laser_plane_normal = Eigen::Vector3d::UnitY();
  double laser_plane_d_mm = 0;
  std::vector<GroundTruthGalvoPose> laser_poses;
};

void writeGroundTruth(const std::filesystem::path& file, const GroundTruth& truth);
GroundTruth readGroundTruth(const std::filesystem::path& file);

}  // namespace stria::sim
