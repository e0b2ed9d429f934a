#include "core/devices/device_set.h"

#include <sstream>
#include <stdexcept>

#include "core/devices/camera_factory.h"
#include "core/io/robot_model_file.h"

namespace stria::devices {

void DeviceConfig::check() const {
  if (camera.empty()) throw std::invalid_argument("devices: camera is empty (use \"virtual\")");
  if (galvo.empty()) throw std::invalid_argument("devices: galvo is empty (use \"virtual\")");
  if (robot.empty()) throw std::invalid_argument("devices: robot is empty (use \"virtual\")");
  if (robot != "virtual" && robot != "none") parseUrAddress(robot);
  galvo_options.check();
  ur.check();
}

UrAddress parseUrAddress(const std::string& url) {
  const std::string prefix = "ur://";
  if (url.rfind(prefix, 0) != 0)
    throw std::invalid_argument("robot '" + url +
                                "': expected ur://host[:rtde_port[:secondary_port]]");
  UrAddress a;
  std::string rest = url.substr(prefix.size());
  std::vector<std::string> parts;
  std::stringstream in(rest);
  for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
  if (parts.empty() || parts[0].empty() || parts.size() > 3)
    throw std::invalid_argument("robot '" + url +
                                "': expected ur://host[:rtde_port[:secondary_port]]");
  a.host = parts[0];
  auto port = [&](const std::string& text) {
    try {
      size_t used = 0;
      const int p = std::stoi(text, &used);
      if (used == text.size() && p > 0 && p < 65536) return p;
    } catch (const std::exception&) {
    }
    throw std::invalid_argument("robot '" + url + "': '" + text + "' is not a port");
  };
  if (parts.size() > 1) a.rtde_port = port(parts[1]);
  if (parts.size() > 2) a.secondary_port = port(parts[2]);
  return a;
}

DeviceSet::DeviceSet(const DeviceConfig& config, const VirtualDevicesFactory& make_virtual)
    : config_(config) {
  config.check();
  if (config.usesVirtualRig()) {
    if (!make_virtual)
      throw std::invalid_argument("devices: a device is \"virtual\" but no virtual rig was given");
    cell_ = make_virtual();
  }
  if (config.camera == "virtual") {
    camera_ = &cell_->camera();
  } else {
    CameraOpenOptions open;
    open.aravis = config.aravis;
    real_camera_ = openCamera(config.camera, open);
    camera_ = real_camera_.get();
  }
  if (config.galvo == "virtual") {
    galvo_ = &cell_->galvo();
    laser_ = &cell_->laser();
  } else if (config.galvo != "none") {
    real_galvo_ = std::make_unique<GalvoLaserController>(
        openLineLink(config.galvo, config.galvo_options.timeout_ms * 4), config.galvo_options);
    galvo_ = &real_galvo_->galvo();
    laser_ = &real_galvo_->laser();
  }
  if (config.robot == "virtual") {
    robot_ = &cell_->robot();
    // Keep-out volumes declared in the devices file replace the virtual cell's own.
    if (config.ur.workspace.keep_out.declared) {
      WorkspaceBox box = robot_->workspace();
      box.keep_out = config.ur.workspace.keep_out;
      robot_->setWorkspace(box);
    }
  } else if (config.robot != "none") {
    const UrAddress a = parseUrAddress(config.robot);
    UrRobotOptions ur = config.ur;
    ur.rtde_port = a.rtde_port;
    ur.secondary_port = a.secondary_port;
    if (!config.robot_model.empty()) ur.model = loadRobotModel(config.robot_model);
    real_robot_ = std::make_unique<UrRobot>(a.host, ur);
    real_robot_->connect();
    robot_ = real_robot_.get();
  }
}

DeviceSet::~DeviceSet() = default;

std::string DeviceSet::summary() const {
  std::ostringstream m;
  if (camera_) m << "camera: " << camera_->description();
  if (galvo_) m << "; galvo: " << galvo_->description();
  if (robot_) m << "; robot: " << robot_->description();
  return m.str();
}

}  // namespace stria::devices
