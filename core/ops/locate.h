#pragma once
// `stria locate`: the target in a scanned cloud, in the camera and the robot base frames.
// Targets: the vertex of a triangular prism (three fitted planes intersected, paper 4.1) or a
// picked point with its local surface normal.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>

#include "core/geometry/progress.h"
#include "core/ops/predicted_error.h"
#include "core/scan/cloud.h"
#include "core/target/picked_point.h"
#include "core/target/prism.h"

namespace stria::ops {

// The operation on data: a cloud in memory, the camera's pose in base when there is an
// eye-to-hand calibration. The workbench calls this with the cloud on show; `stria locate`
// calls it through locateTarget(), which reads the files.
enum class LocateTargetKind { Prism, Point };
const char* locateTargetName(LocateTargetKind kind);  // "prism", "point"
// Throws std::invalid_argument listing the names for an unknown one.
LocateTargetKind parseLocateTarget(const std::string& name);

struct LocateParams {
  LocateTargetKind target = LocateTargetKind::Prism;
  PrismLocateOptions prism;
  std::optional<Eigen::Vector3d> point;  // target point: the picked point, in the cloud's frame
  double radius_mm = 5;                  // target point: neighbourhood of the local plane fit
  void check() const;                    // errors name the field
};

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
  // The target's expected error in base from the calibration's covariances (predicted_error.h);
  // the file adapter fills it (empty with the reason when no calibration or covariance is there).
  PredictedError predicted_error;
  double seconds = 0;
};

// Throws std::runtime_error when the cloud's frame is neither cam nor base, or is base without
// T_base_cam.
LocateResult locateInCloud(const OrganizedCloud& cloud, const std::optional<Pose>& T_base_cam,
                           const LocateParams& params, const Progress& progress = {});

// The file adapter: reads options.calib and options.cloud, writes options.out when set.
LocateResult locateTarget(const LocateOptions& options, const Progress& progress = {});

}  // namespace stria::ops
