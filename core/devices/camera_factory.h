#pragma once
// One place that turns a camera id into a backend, for the CLI (`stria camera ...`) and the
// workbench's device settings:
//   aravis:<device id | IP | serial>   GigE Vision / USB3 Vision through Aravis
//   v4l2:/dev/videoN  (or v4l2:N)      USB / frame-grabber cameras
//   folder:<path>                      offline replay of an image folder
// A bare id without a scheme is tried as an Aravis camera.
#include <memory>
#include <string>
#include <vector>

#include "core/devices/aravis_camera.h"
#include "core/devices/camera.h"

namespace stria::devices {

// Every camera the Aravis and V4L2 backends see now.
std::vector<CameraInfo> listCameras();

struct CameraOpenOptions {
  AravisOptions aravis;
  bool folder_loop = false;
};
// Throws DeviceError naming the id when it cannot be opened, std::invalid_argument for an
// unknown scheme.
std::unique_ptr<Camera> openCamera(const std::string& id, const CameraOpenOptions& options = {});

}  // namespace stria::devices
