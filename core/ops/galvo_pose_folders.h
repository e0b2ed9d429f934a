#pragma once
// The galvo capture set on disk (SESSION/galvo/pose_NNN/ with capture.yaml): what the capture
// page lists, so a session captured earlier (or by `stria simulate`) is resumed as it is.
#include <filesystem>
#include <string>
#include <vector>

namespace stria::ops {

struct GalvoPoseFolder {
  std::filesystem::path dir;
  std::string name;  // pose_003
  bool has_laser_off = false;
  int laser_images = 0;
  double min_volts = 0, max_volts = 0;
  bool has_robot_pose = false;
  std::string error;  // the index could not be read (the folder is listed anyway)
};

// Pose folders of `session` in name order.
std::vector<GalvoPoseFolder> listGalvoPoses(const std::filesystem::path& session);

}  // namespace stria::ops
