#pragma once
// The devices a workbench or CLI session works with, opened from one configuration: each of
// camera, galvo + laser and robot is either the in-process virtual rig or a real backend
// (Aravis / V4L2 / image folder; the galvo/laser line protocol over TCP or serial; a Universal
// Robots controller). Real devices are opened with the same drivers whether the other end is
// hardware or `stria virtual-cell`.
#include <memory>
#include <string>

#include "core/devices/aravis_camera.h"
#include "core/devices/galvo_laser_controller.h"
#include "core/devices/ur_robot.h"
#include "core/devices/virtual_cell.h"
#include "core/sim/rig.h"

namespace stria::devices {

struct DeviceConfig {
  // "virtual" (the rig in process), or a camera id for openCamera(): aravis:..., v4l2:...,
  // folder:...
  std::string camera = "virtual";
  AravisOptions aravis;
  // "virtual", "none", or a galvo/laser board URL for openLineLink(): tcp://host:port,
  // serial:///dev/ttyUSB0?baud=115200
  std::string galvo = "virtual";
  GalvoLaserControllerOptions galvo_options;
  // "virtual", "none", or "ur://host" (optionally ur://host:rtde_port:secondary_port).
  std::string robot = "virtual";
  UrRobotOptions ur;

  bool usesVirtualRig() const {
    return camera == "virtual" || galvo == "virtual" || robot == "virtual";
  }
  void check() const;  // std::invalid_argument naming the bad entry
};

// Parses "ur://host[:rtde[:secondary]]" into host and ports (defaults 30004, 30002).
struct UrAddress {
  std::string host;
  int rtde_port = 30004, secondary_port = 30002;
};
UrAddress parseUrAddress(const std::string& url);

class DeviceSet {
 public:
  // Opens every device of `config`. `rig` gives the virtual rig (when one is used) and the
  // robot's nominal kinematics for a real robot. Throws (DeviceError, std::runtime_error or
  // std::invalid_argument) with a message naming the device, port or host that could not be
  // opened; nothing stays open then.
  DeviceSet(const DeviceConfig& config, const sim::Rig& rig,
            const VirtualCellOptions& virtual_options = {});
  ~DeviceSet();
  DeviceSet(const DeviceSet&) = delete;
  DeviceSet& operator=(const DeviceSet&) = delete;

  Camera* camera() const { return camera_; }
  Galvo* galvo() const { return galvo_; }
  Laser* laser() const { return laser_; }
  Robot* robot() const { return robot_; }
  // The in-process virtual rig when any device is virtual (operator actions, board mount).
  VirtualCell* virtualCell() const { return cell_.get(); }
  const DeviceConfig& config() const { return config_; }
  // "virtual rig 'paper'", or the real devices' descriptions.
  std::string summary() const;

 private:
  DeviceConfig config_;
  std::unique_ptr<VirtualCell> cell_;
  std::unique_ptr<Camera> real_camera_;
  std::unique_ptr<GalvoLaserController> real_galvo_;
  std::unique_ptr<UrRobot> real_robot_;
  Camera* camera_ = nullptr;
  Galvo* galvo_ = nullptr;
  Laser* laser_ = nullptr;
  Robot* robot_ = nullptr;
};

}  // namespace stria::devices
