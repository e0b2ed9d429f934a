#pragma once
// The `handeye` and `tool` sections of the rig calibration file.
//
//   handeye:
//     setup: eye-to-hand | eye-in-hand
//     method: linear | shah | li | refined          (the result stored)
//     X, Y: 16 numbers each, row-major 4x4, mm      (canonical X * A_i = B_i * Y)
//       eye-to-hand: X = T_base_cam,   Y = T_flange_board
//       eye-in-hand: X = T_flange_cam, Y = T_base_board
//     rms_rot_deg, rms_trans_mm, rms_reproj_px (-1 when solved from pose pairs only)
//     std_X_trans_mm, std_X_rot_deg, std_Y_trans_mm, std_Y_rot_deg: [3] each (0 when unknown)
//     covariance: [144], row-major 12x12 of (X rot rad, X trans mm, Y rot rad, Y trans mm) in
//       handeye/refined.h's perturbation (absent when unknown, e.g. older files)
//     noise_image_px, robot_sigma_rot_deg, robot_sigma_trans_mm: the noise the refinement
//       estimated from the data (0 when unknown)
//     poses_used, inconsistent_poses: [names], solved_at
//   tool:
//     T_flange_tool, T_tool_board: 16 numbers each, row-major; source (how T_tool_board was
//     given: a file name or "paper-form"), solved_at; covariance: [36], row-major 6x6 of the
//     tool's (rot rad, trans mm) in the flange frame (absent when unknown)
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/transform.h"
#include "core/io/provenance.h"
#include "core/io/yaml_util.h"

namespace stria {

struct HandEyeSection {
  std::string setup = "eye-to-hand";
  std::string method;
  Pose X = Pose::Identity(), Y = Pose::Identity();
  double rms_rot_deg = 0, rms_trans_mm = 0, rms_reproj_px = -1;
  Eigen::Vector3d std_X_trans_mm = Eigen::Vector3d::Zero(), std_X_rot_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d std_Y_trans_mm = Eigen::Vector3d::Zero(), std_Y_rot_deg = Eigen::Vector3d::Zero();
  std::optional<Eigen::Matrix<double, 12, 12>> covariance;  // see above; nullopt: unknown
  double noise_image_px = 0, robot_sigma_rot_deg = 0, robot_sigma_trans_mm = 0;
  int poses_used = 0;
  std::vector<std::string> inconsistent_poses;
  std::string solved_at;
  Provenance provenance;  // what it was computed from (provenance.h)

  bool eyeToHand() const { return setup == "eye-to-hand"; }
};

struct ToolSection {
  Pose T_flange_tool = Pose::Identity();
  Pose T_tool_board = Pose::Identity();
  std::optional<Eigen::Matrix<double, 6, 6>> covariance;  // nullopt: unknown
  std::string source;
  std::string solved_at;
  Provenance provenance;
};

void writeHandEyeSection(cv::FileStorage& fs, const HandEyeSection& section);
HandEyeSection readHandEyeSection(const YamlMap& map);
void writeToolSection(cv::FileStorage& fs, const ToolSection& section);
ToolSection readToolSection(const YamlMap& map);

}  // namespace stria
