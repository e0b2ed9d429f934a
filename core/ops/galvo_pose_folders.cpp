#include "core/ops/galvo_pose_folders.h"

#include <algorithm>
#include <stdexcept>

#include "core/io/laser_capture.h"

namespace stria::ops {
namespace fs = std::filesystem;

std::vector<GalvoPoseFolder> listGalvoPoses(const fs::path& session) {
  std::vector<GalvoPoseFolder> out;
  if (session.empty()) return out;
  for (const fs::path& dir : listIndexedFolders(session / kGalvoDir, kGalvoIndexFile)) {
    GalvoPoseFolder f;
    f.dir = dir;
    f.name = dir.filename().string();
    f.has_robot_pose = fs::exists(dir / "pose.yaml");
    try {
      const LaserCaptureIndex index = readLaserCaptureIndex(dir / kGalvoIndexFile);
      f.has_laser_off = !index.laser_off.empty();
      f.laser_images = static_cast<int>(index.files.size());
      if (!index.voltages.empty()) {
        const auto [lo, hi] = std::minmax_element(index.voltages.begin(), index.voltages.end());
        f.min_volts = *lo;
        f.max_volts = *hi;
      }
    } catch (const std::exception& e) {
      f.error = e.what();
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace stria::ops
