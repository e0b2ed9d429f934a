#pragma once
// A located target (written by `stria locate --out`, read by `stria move --target`):
//
//   format_version: 1
//   kind: prism | point
//   T_cam_target: [16 numbers, row-major]          target frame in the camera frame, mm
//   T_base_target: [16 numbers, row-major]         in the robot base (when hand-eye is known)
//   vertex_cam_mm: [x, y, z], vertex_base_mm: [x, y, z]
//
// The target frame's z axis is the outward surface normal (the prism: the outward bisector of
// its two slanted faces), so a tool that approaches along the target's -z touches it.
#include <filesystem>
#include <optional>
#include <string>

#include "core/geometry/transform.h"

namespace stria {

struct TargetRecord {
  std::string kind = "prism";
  Pose T_cam_target = Pose::Identity();
  std::optional<Pose> T_base_target;
};

void writeTarget(const std::filesystem::path& path, const TargetRecord& target);
// Throws std::runtime_error naming the file and the key.
TargetRecord readTarget(const std::filesystem::path& path);

}  // namespace stria
