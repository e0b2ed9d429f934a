#include "core/devices/device_config_file.h"

#include <algorithm>
#include <stdexcept>

#include "core/io/atomic_write.h"
#include "core/io/yaml_util.h"

namespace stria::devices {

namespace {

// keep_out: a sequence of {name, min: [x, y, z], max: [x, y, z]} (mm, robot base); [] declares
// that nothing is to be avoided.
KeepOut readKeepOut(const YamlMap& m) {
  const cv::FileNode list = m.raw("keep_out");
  if (!list.isSeq()) m.fail("keep_out", "must be a sequence of {name, min: [x,y,z], max: [x,y,z]}");
  KeepOut k;
  k.declared = true;
  for (int i = 0; i < static_cast<int>(list.size()); ++i) {
    const std::string where = "keep_out[" + std::to_string(i) + "]";
    if (!list[i].isMap()) m.fail(where, "must be a map {name, min: [x,y,z], max: [x,y,z]}");
    const YamlMap e(list[i], m.file(), where);
    KeepOutBox box;
    box.name = e.getString("name");
    const std::vector<double> lo = e.getReals("min", 3), hi = e.getReals("max", 3);
    box.min = Eigen::Vector3d(lo[0], lo[1], lo[2]);
    box.max = Eigen::Vector3d(hi[0], hi[1], hi[2]);
    if ((box.min.array() > box.max.array()).any()) e.fail("min", "must be <= max on every axis");
    k.boxes.push_back(box);
  }
  return k;
}

}  // namespace

DeviceConfig readDeviceConfig(const std::filesystem::path& file) {
  cv::FileStorage fs;
  try {
    fs.open(file.string(), cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(file.string() + ": not a valid YAML devices file (" + e.err + ")");
  }
  if (!fs.isOpened() || fs.root().empty() || !fs.root().isMap())
    throw std::runtime_error(file.string() + ": missing, empty or not a YAML map");
  const YamlMap m(fs.root(), file);
  if (!m.has("format_version")) m.fail("format_version", "missing: not a Stria devices file");
  if (m.getInt("format_version") > kDevicesFileFormatVersion)
    m.fail("format_version", "written by a newer Stria");
  DeviceConfig c;
  c.camera = m.getString("camera", c.camera);
  c.galvo = m.getString("galvo", c.galvo);
  c.robot = m.getString("robot", c.robot);
  c.robot_model = m.getString("robot_model", c.robot_model);
  const SpeedLimits cap;
  if (m.has("max_linear_mm_s"))
    c.ur.speed_limits.max_linear_mm_s = std::min(cap.max_linear_mm_s, m.getReal("max_linear_mm_s"));
  if (m.has("max_joint_deg_s"))
    c.ur.speed_limits.max_joint_deg_s = std::min(cap.max_joint_deg_s, m.getReal("max_joint_deg_s"));
  if (m.has("robot_data_timeout_s")) {
    c.ur.data_timeout_s = m.getReal("robot_data_timeout_s");
    if (!(c.ur.data_timeout_s > 0) || c.ur.data_timeout_s > 60)
      m.fail("robot_data_timeout_s", "must be in (0, 60] seconds");
  }
  if (m.has("keep_out")) c.ur.workspace.keep_out = readKeepOut(m);
  if (m.has("keep_out_clearance_mm")) {
    c.ur.workspace.keep_out.clearance_mm = m.getReal("keep_out_clearance_mm");
    if (!(c.ur.workspace.keep_out.clearance_mm >= 0) || c.ur.workspace.keep_out.clearance_mm > 500)
      m.fail("keep_out_clearance_mm", "must be in [0, 500] mm");
  }
  try {
    c.check();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  return c;
}

void writeDeviceConfig(const std::filesystem::path& file, const DeviceConfig& c) {
  c.check();
  writeYamlAtomic(file, [&](cv::FileStorage& f) {
    f << "format_version" << kDevicesFileFormatVersion;
    writeYamlString(f, "camera", c.camera);
    writeYamlString(f, "galvo", c.galvo);
    writeYamlString(f, "robot", c.robot);
    if (!c.robot_model.empty()) writeYamlString(f, "robot_model", c.robot_model);
    f << "max_linear_mm_s" << c.ur.speed_limits.max_linear_mm_s;
    f << "max_joint_deg_s" << c.ur.speed_limits.max_joint_deg_s;
    f << "robot_data_timeout_s" << c.ur.data_timeout_s;
    const KeepOut& k = c.ur.workspace.keep_out;
    if (k.declared) {
      f << "keep_out"
        << "[";
      for (const KeepOutBox& box : k.boxes) {
        f << "{";
        writeYamlString(f, "name", box.name);
        f << "min" << std::vector<double>{box.min.x(), box.min.y(), box.min.z()};
        f << "max" << std::vector<double>{box.max.x(), box.max.y(), box.max.z()};
        f << "}";
      }
      f << "]";
      f << "keep_out_clearance_mm" << k.clearance_mm;
    }
  });
}

}  // namespace stria::devices
