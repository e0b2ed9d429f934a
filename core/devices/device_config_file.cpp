#include "core/devices/device_config_file.h"

#include <algorithm>
#include <stdexcept>

#include "core/io/atomic_write.h"
#include "core/io/yaml_util.h"

namespace stria::devices {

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
  });
}

}  // namespace stria::devices
