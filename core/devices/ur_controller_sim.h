#pragma once
// A simulated Universal Robots controller on loopback: serves RTDE (port 30004 protocol) and the
// secondary client interface (port 30002 protocol) for a backend Robot, e.g. the virtual cell's
// robot, so UrRobot can be exercised over the real protocols (`stria virtual-cell`, tests).
// - RTDE: protocol version 1 and 2, GET_URCONTROL_VERSION, output recipes over the variables it
//   knows (NOT_FOUND for others), start/pause, data packages at the requested frequency (<= 500
//   Hz), text messages. Inputs are not simulated (every input variable is NOT_FOUND).
// - Secondary: the VERSION message on connect, robot-state packages (robot mode, joint and
//   cartesian data sub-packages; kinematics info and configuration data in the first) at 10 Hz,
//   URScript lines: movej, movel, stopj, stopl, and def/sec ... end programs holding one such
//   command. Anything else is answered with a runtime exception robot message, as the real
//   controller does for a script it cannot run.
// Motion is executed by calling the backend; what it reports is what is published.
#include <memory>
#include <string>
#include <vector>

#include "core/devices/robot.h"

namespace stria::devices {

struct UrControllerSimOptions {
  int rtde_port = 0;       // 0 = ephemeral
  int secondary_port = 0;  // 0 = ephemeral
  std::string bind_address = "127.0.0.1";
  int version_major = 5, version_minor = 11, version_bugfix = 0, version_build = 0;
  double max_frequency_hz = 500;  // e-Series; 125 for a CB3
  double state_period_s = 0.1;    // secondary robot-state packages
  // What the controller says about its arm, as a real one does in the first robot-state message
  // of each connection: the backend's kinematics as its calibrated table (KINEMATICS_INFO; off:
  // a controller before 3.6) and the robot type of `robot_model` (CONFIGURATION_DATA; empty or
  // not a UR: type 0, unknown).
  bool send_kinematics_info = true;
  std::string robot_model;
  // The pendant's active TCP in the flange frame: actual_TCP_pose and movel targets are this
  // TCP, the cartesian info carries the offset.
  Pose tcp_offset = Pose::Identity();
};

struct UrControllerSimPorts {
  int rtde = 0, secondary = 0;
};

class UrControllerSim {
 public:
  // Binds both ports and starts serving; throws std::runtime_error when a port cannot be bound
  // and std::invalid_argument when the backend does not have 6 joints.
  explicit UrControllerSim(Robot& backend, UrControllerSimOptions options = {});
  ~UrControllerSim();  // stop()
  UrControllerSim(const UrControllerSim&) = delete;
  UrControllerSim& operator=(const UrControllerSim&) = delete;

  UrControllerSimPorts ports() const;
  int rtdePort() const { return ports().rtde; }
  int secondaryPort() const { return ports().secondary; }

  // Closes every connection and the listening ports and joins all threads; idempotent.
  void stop();
  // Test hook: closes the open connections (a lost network), keeps listening.
  void dropConnections();
  int openConnections() const;

  // URScript received on the secondary port: the non-empty lines, in order.
  int scriptLinesReceived() const;
  std::vector<std::string> scriptLines() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stria::devices
