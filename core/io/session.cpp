#include "core/io/session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/geometry/rotation.h"
#include "core/io/atomic_write.h"
#include "core/io/session_trash.h"
#include "core/io/yaml_util.h"

namespace stria {
namespace fs = std::filesystem;

void writeSessionInfo(const fs::path& dir, const SessionInfo& info) {
  writeYamlAtomic(dir / session_files::kInfo, [&](cv::FileStorage& f) {
    f << "format_version" << info.format_version;
    writeYamlString(f, "software_version", info.software_version);
    writeYamlString(f, "created_at", info.created_at);
    writeYamlString(f, "source", info.source);
    writeYamlString(f, "board", info.board);
    f << "image_width" << info.image_width << "image_height" << info.image_height;
    f << "bit_depth" << info.bit_depth;
    writeYamlString(f, "robot_convention", info.robot_convention);
  });
}

SessionInfo readSessionInfo(const fs::path& dir) {
  const fs::path file = dir / session_files::kInfo;
  if (!fs::is_directory(dir))
    throw std::runtime_error("'" + dir.string() + "': no such session folder");
  cv::FileStorage fs = openYamlForRead(file);
  const YamlMap m(fs.root(), file);
  if (!m.has("format_version")) m.fail("format_version", "is missing: not a Stria session file");
  SessionInfo s;
  s.format_version = m.getInt("format_version");
  if (s.format_version > kSessionFormatVersion)
    m.fail("format_version", "is " + std::to_string(s.format_version) +
                                 ": written by a newer Stria (this one reads up to " +
                                 std::to_string(kSessionFormatVersion) + ")");
  s.software_version = m.getString("software_version", "");
  s.created_at = m.getString("created_at", "");
  s.source = m.getString("source", "");
  s.board = m.getString("board", "");
  s.image_width = m.has("image_width") ? m.getInt("image_width") : 0;
  s.image_height = m.has("image_height") ? m.getInt("image_height") : 0;
  s.bit_depth = m.has("bit_depth") ? m.getInt("bit_depth") : 8;
  s.robot_convention = m.getString("robot_convention", "");
  return s;
}

BoardSpec sessionBoard(const fs::path& dir) {
  const SessionInfo info = readSessionInfo(dir);
  try {
    return BoardSpec::parse(info.board);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("'" + (dir / session_files::kInfo).string() +
                             "': key 'board': " + e.what());
  }
}

void writeRobotPose(const fs::path& file, const RobotPoseRecord& pose) {
  const RotationConvention conv = parseRotationConvention(pose.convention);
  std::vector<double> values = valuesFromRotation(conv, pose.T_base_flange.linear());
  if (conventionUsesAngles(conv))
    for (double& v : values) v *= 180.0 / M_PI;
  const Eigen::Vector3d t = pose.T_base_flange.translation();
  const auto m = toRowMajor(pose.T_base_flange);
  writeYamlAtomic(file, [&](cv::FileStorage& f) {
    f << "format_version" << 1;
    writeYamlString(f, "convention", conventionName(conv));
    f << "xyz_mm" << std::vector<double>{t.x(), t.y(), t.z()};
    f << "rotation" << values;
    f << "T_base_flange" << std::vector<double>(m.begin(), m.end());
    if (!pose.joints_deg.empty()) f << "joints_deg" << pose.joints_deg;
    if (pose.T_base_flange_after) {
      const auto after = toRowMajor(*pose.T_base_flange_after);
      f << "T_base_flange_after" << std::vector<double>(after.begin(), after.end());
      f << "settle_s" << pose.settle_s;
      f << "retakes" << pose.retakes;
    }
  });
}

RobotPoseRecord readRobotPose(const fs::path& file) {
  cv::FileStorage fs = openYamlForRead(file);
  const YamlMap m(fs.root(), file);
  RobotPoseRecord r;
  r.convention = m.getString("convention");
  RotationConvention conv;
  try {
    conv = parseRotationConvention(r.convention);
  } catch (const std::invalid_argument& e) {
    m.fail("convention", e.what());
  }
  if (m.has("T_base_flange")) {
    r.T_base_flange = getRowMajorPose(m, "T_base_flange");
  } else {
    const auto t = m.getReals("xyz_mm", 3);
    auto values = m.getReals("rotation", static_cast<size_t>(valueCount(conv)));
    if (conventionUsesAngles(conv))
      for (double& v : values) v *= M_PI / 180.0;
    r.T_base_flange = poseFromXYZValues(conv, t[0], t[1], t[2], values);
  }
  if (m.has("joints_deg")) r.joints_deg = m.getReals("joints_deg");
  if (m.has("T_base_flange_after")) {
    r.T_base_flange_after = getRowMajorPose(m, "T_base_flange_after");
    if (m.has("settle_s")) r.settle_s = m.getReal("settle_s");
    if (m.has("retakes")) r.retakes = m.getInt("retakes");
  }
  return r;
}

std::vector<CaptureView> listCaptureViews(const fs::path& folder) {
  if (!fs::is_directory(folder))
    throw std::runtime_error("'" + folder.string() + "': no such capture folder");
  std::vector<CaptureView> views;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    if (!isImageFile(entry.path())) continue;
    CaptureView v;
    v.name = entry.path().stem().string();
    v.image = entry.path();
    const fs::path pose = folder / (v.name + ".yaml");
    if (fs::exists(pose)) v.flange = readRobotPose(pose);
    views.push_back(std::move(v));
  }
  std::sort(views.begin(), views.end(),
            [](const CaptureView& a, const CaptureView& b) { return a.name < b.name; });
  return views;
}

std::string viewName(const char* prefix, int index) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%03d", prefix, index);
  return buf;
}

}  // namespace stria
