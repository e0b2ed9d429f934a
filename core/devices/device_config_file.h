#pragma once
// A devices file: which camera, galvo/laser board and robot a capture uses, as the workbench's
// device settings name them, so a recalibration can be scripted (`stria capture --devices FILE`).
//   format_version: 1
//   camera: aravis:Basler-12345678     # or virtual, v4l2:/dev/video0, folder:DIR
//   galvo: tcp://192.168.1.20:5020      # or virtual, none, serial:///dev/ttyUSB0?baud=115200
//   robot: ur://192.168.1.10            # or virtual, none
//   robot_model: ur10e                  # optional (docs/robots.md)
//   max_linear_mm_s: 150                # optional, never above the reduced-speed limits
//   max_joint_deg_s: 20
//   robot_data_timeout_s: 1             # optional: no robot data this long = link lost
//   keep_out:                           # what the arm and what it carries must avoid (mm, base);
//     - {name: table, min: [0, -600, -100], max: [1500, 600, 0]}   # [] = nothing there
//   keep_out_clearance_mm: 10           # optional, default 10
// Without keep_out, the pose planners refuse to plan for a real robot (core/robot/keep_out.h).
#include <filesystem>

#include "core/devices/device_set.h"

namespace stria::devices {

inline constexpr int kDevicesFileFormatVersion = 1;

// Throws std::runtime_error naming the file and key.
DeviceConfig readDeviceConfig(const std::filesystem::path& file);
// Atomic write of what readDeviceConfig reads.
void writeDeviceConfig(const std::filesystem::path& file, const DeviceConfig& config);

}  // namespace stria::devices
