#pragma once
// `stria locate`: the target in a scanned cloud, in the camera and the robot base frames.
// Targets: the vertex of a triangular prism (three fitted planes intersected, paper 4.1) or a
// picked point with its local surface normal.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>

#include "core/geometry/progress.h"
#include "core/target/picked_point.h"
#include "core/target/prism.h"

namespace stria::ops {

struct LocateOptions {
  std::filesystem::path calib;   // for the hand-eye (base frame); may lack it for a cam cloud
  std::filesystem::path cloud;   // PLY or PCD from `stria scan` (its frame is in the file)
  std::string target = "prism";  // prism | point
  PrismLocateOptions prism;
  std::optional<Eigen::Vector3d> point;  // target point: the picked point, in the cloud's frame
  double radius_mm = 5;                  // target point: neighbourhood of the local plane fit
  std::filesystem::path out;             // optional target file (io/target_file.h)
  void check() const;
};

struct LocateResult {
  std::string target, cloud_frame;
  Pose T_cam_target = Pose::Identity();
  std::optional<Pose> T_base_target;  // when the calibration has an eye-to-hand section
  std::optional<PrismLocation> prism;
  std::optional<PickedTarget> picked;
  std::vector<std::string> warnings;
  double seconds = 0;
};

LocateResult locateTarget(const LocateOptions& options, const Progress& progress = {});

}  // namespace stria::ops
