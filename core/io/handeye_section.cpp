#include "core/io/handeye_section.h"

#include <cmath>
#include <stdexcept>

namespace stria {

namespace {

void writeVector3(cv::FileStorage& fs, const char* key, const Eigen::Vector3d& v) {
  if (!v.allFinite())
    throw std::invalid_argument(std::string("calibration handeye section: ") + key +
                                " is not finite");
  fs << key << std::vector<double>{v.x(), v.y(), v.z()};
}

Eigen::Vector3d readVector3(const YamlMap& m, const char* key) {
  if (!m.has(key)) return Eigen::Vector3d::Zero();
  const auto v = m.getReals(key, 3);
  return {v[0], v[1], v[2]};
}

template <int N>
void writeMatrix(cv::FileStorage& fs, const char* key, const Eigen::Matrix<double, N, N>& m) {
  if (!m.allFinite())
    throw std::invalid_argument(std::string("calibration handeye section: ") + key +
                                " is not finite");
  std::vector<double> v;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) v.push_back(m(r, c));
  fs << key << v;
}

template <int N>
std::optional<Eigen::Matrix<double, N, N>> readMatrix(const YamlMap& m, const char* key) {
  if (!m.has(key)) return std::nullopt;
  const auto v = m.getReals(key, N * N);
  Eigen::Matrix<double, N, N> out;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) out(r, c) = v[r * N + c];
  return out;
}

}  // namespace

void writeHandEyeSection(cv::FileStorage& fs, const HandEyeSection& s) {
  if (s.setup != "eye-to-hand" && s.setup != "eye-in-hand")
    throw std::invalid_argument("calibration handeye section: setup '" + s.setup +
                                "' is not eye-to-hand or eye-in-hand");
  for (double v : {s.rms_rot_deg, s.rms_trans_mm, s.rms_reproj_px})
    if (!std::isfinite(v))
      throw std::invalid_argument("calibration handeye section: residual RMS is not finite");
  fs.startWriteStruct("handeye", cv::FileNode::MAP);
  writeYamlString(fs, "setup", s.setup);
  writeYamlString(fs, "method", s.method);
  writeRowMajorPose(fs, "X", s.X);
  writeRowMajorPose(fs, "Y", s.Y);
  fs << "rms_rot_deg" << s.rms_rot_deg;
  fs << "rms_trans_mm" << s.rms_trans_mm;
  fs << "rms_reproj_px" << s.rms_reproj_px;
  writeVector3(fs, "std_X_trans_mm", s.std_X_trans_mm);
  writeVector3(fs, "std_X_rot_deg", s.std_X_rot_deg);
  writeVector3(fs, "std_Y_trans_mm", s.std_Y_trans_mm);
  writeVector3(fs, "std_Y_rot_deg", s.std_Y_rot_deg);
  if (s.covariance) writeMatrix<12>(fs, "covariance", *s.covariance);
  fs << "noise_image_px" << s.noise_image_px;
  fs << "robot_sigma_rot_deg" << s.robot_sigma_rot_deg;
  fs << "robot_sigma_trans_mm" << s.robot_sigma_trans_mm;
  fs << "poses_used" << s.poses_used;
  fs.startWriteStruct("inconsistent_poses", cv::FileNode::SEQ);
  for (const auto& name : s.inconsistent_poses) cv::write(fs, name);
  fs.endWriteStruct();
  writeYamlString(fs, "solved_at", s.solved_at);
  writeProvenance(fs, s.provenance);
  fs.endWriteStruct();
}

HandEyeSection readHandEyeSection(const YamlMap& m) {
  HandEyeSection s;
  s.setup = m.getString("setup");
  if (s.setup != "eye-to-hand" && s.setup != "eye-in-hand")
    m.fail("setup", "must be eye-to-hand or eye-in-hand, got '" + s.setup + "'");
  s.method = m.getString("method", "");
  s.X = getRowMajorPose(m, "X");
  s.Y = getRowMajorPose(m, "Y");
  s.rms_rot_deg = m.has("rms_rot_deg") ? m.getReal("rms_rot_deg") : 0.0;
  s.rms_trans_mm = m.has("rms_trans_mm") ? m.getReal("rms_trans_mm") : 0.0;
  s.rms_reproj_px = m.has("rms_reproj_px") ? m.getReal("rms_reproj_px") : -1.0;
  s.std_X_trans_mm = readVector3(m, "std_X_trans_mm");
  s.std_X_rot_deg = readVector3(m, "std_X_rot_deg");
  s.std_Y_trans_mm = readVector3(m, "std_Y_trans_mm");
  s.std_Y_rot_deg = readVector3(m, "std_Y_rot_deg");
  s.covariance = readMatrix<12>(m, "covariance");
  s.noise_image_px = m.has("noise_image_px") ? m.getReal("noise_image_px") : 0.0;
  s.robot_sigma_rot_deg = m.has("robot_sigma_rot_deg") ? m.getReal("robot_sigma_rot_deg") : 0.0;
  s.robot_sigma_trans_mm = m.has("robot_sigma_trans_mm") ? m.getReal("robot_sigma_trans_mm") : 0.0;
  s.poses_used = m.has("poses_used") ? m.getInt("poses_used") : 0;
  const cv::FileNode names = m.raw("inconsistent_poses");
  if (!names.empty() && !names.isNone()) {
    if (!names.isSeq()) m.fail("inconsistent_poses", "must be a list of pose names");
    for (const auto& n : names) {
      if (!n.isString()) m.fail("inconsistent_poses", "must be a list of pose names");
      s.inconsistent_poses.push_back(static_cast<std::string>(n));
    }
  }
  s.solved_at = m.getString("solved_at", "");
  s.provenance = readProvenance(m);
  return s;
}

void writeToolSection(cv::FileStorage& fs, const ToolSection& s) {
  fs.startWriteStruct("tool", cv::FileNode::MAP);
  writeRowMajorPose(fs, "T_flange_tool", s.T_flange_tool);
  writeRowMajorPose(fs, "T_tool_board", s.T_tool_board);
  if (s.covariance) writeMatrix<6>(fs, "covariance", *s.covariance);
  writeYamlString(fs, "source", s.source);
  writeYamlString(fs, "solved_at", s.solved_at);
  writeProvenance(fs, s.provenance);
  fs.endWriteStruct();
}

ToolSection readToolSection(const YamlMap& m) {
  ToolSection s;
  s.T_flange_tool = getRowMajorPose(m, "T_flange_tool");
  s.T_tool_board = m.has("T_tool_board") ? getRowMajorPose(m, "T_tool_board") : Pose::Identity();
  s.covariance = readMatrix<6>(m, "covariance");
  s.source = m.getString("source", "");
  s.solved_at = m.getString("solved_at", "");
  s.provenance = readProvenance(m);
  return s;
}

}  // namespace stria
