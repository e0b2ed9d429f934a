#pragma once
// Hand-eye pose-pair files (YAML, or JSON when the text starts with '{'; read and written with
// cv::FileStorage):
//
//   format_version: 1          (optional when reading)
//   units: mm
//   setup: eye-to-hand | eye-in-hand
//   pairs:
//     - {name: pose_000, T_base_flange: [16 numbers], T_cam_board: [16 numbers]}
//
// Each pose is a row-major 4x4 rigid transform in mm; `name` is optional (pair_NNN by default).
// T_base_flange is the flange pose the controller reported, T_cam_board the board pose the
// camera measured at that robot pose.
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/transform.h"

namespace stria {

struct PosePairRecord {
  std::string name;
  Pose T_base_flange = Pose::Identity();
  Pose T_cam_board = Pose::Identity();
};

struct PosePairsFile {
  std::string setup = "eye-to-hand";
  std::vector<PosePairRecord> pairs;
};

// Atomic; JSON when `path` ends in .json, YAML otherwise.
void writePosePairs(const std::filesystem::path& path, const PosePairsFile& file);
// Throws std::runtime_error naming the file and the key (e.g. pairs[3].T_cam_board) for a
// missing or non-rigid pose, units other than mm, an unknown setup or an empty list.
PosePairsFile readPosePairs(const std::filesystem::path& path);

}  // namespace stria
