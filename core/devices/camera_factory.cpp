#include "core/devices/camera_factory.h"

#include <stdexcept>

#include "core/devices/folder_camera.h"
#include "core/devices/v4l2_camera.h"

namespace stria::devices {

std::vector<CameraInfo> listCameras() {
  std::vector<CameraInfo> all = listAravisCameras();
  for (auto& c : listV4l2Cameras()) all.push_back(std::move(c));
  return all;
}

std::unique_ptr<Camera> openCamera(const std::string& id, const CameraOpenOptions& options) {
  const auto colon = id.find(':');
  const std::string scheme = colon == std::string::npos ? "" : id.substr(0, colon);
  const std::string rest = colon == std::string::npos ? id : id.substr(colon + 1);
  if (scheme == "aravis" || scheme.empty())
    return std::make_unique<AravisCamera>(rest, options.aravis);
  if (scheme == "v4l2") return std::make_unique<V4l2Camera>(rest);
  if (scheme == "folder") return std::make_unique<FolderCamera>(rest, options.folder_loop);
  throw std::invalid_argument("camera id '" + id + "': unknown backend '" + scheme +
                              "' (use aravis:, v4l2: or folder:)");
}

}  // namespace stria::devices
