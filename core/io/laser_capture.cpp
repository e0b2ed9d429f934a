#include "core/io/laser_capture.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "core/io/atomic_write.h"
#include "core/io/yaml_util.h"

namespace stria {
namespace fs = std::filesystem;

void writeLaserCaptureIndex(const fs::path& file, const LaserCaptureIndex& index) {
  if (index.voltages.size() != index.files.size())
    throw std::invalid_argument("laser capture index: voltages and files differ in count");
  writeYamlAtomic(file, [&](cv::FileStorage& f) {
    f << "format_version" << 1;
    f << "exposure" << index.exposure;
    writeYamlString(f, "laser_off", index.laser_off);
    f << "laser_off_exposure" << index.laser_off_exposure;
    f << "voltages" << index.voltages;
    f << "files"
      << "[";
    for (const auto& name : index.files) f << name;
    f << "]";
  });
}

LaserCaptureIndex readLaserCaptureIndex(const fs::path& file) {
  cv::FileStorage fs = openYamlForRead(file);
  const YamlMap m(fs.root(), file);
  LaserCaptureIndex idx;
  idx.format_version = m.getInt("format_version");
  if (idx.format_version > 1)
    m.fail("format_version", "is " + std::to_string(idx.format_version) +
                                 ": written by a newer Stria (this one reads 1)");
  idx.exposure = m.has("exposure") ? m.getReal("exposure") : 1.0;
  idx.laser_off = m.getString("laser_off", "");
  idx.laser_off_exposure =
      m.has("laser_off_exposure") ? m.getReal("laser_off_exposure") : idx.exposure;
  if (!(idx.exposure > 0) || !(idx.laser_off_exposure > 0))
    m.fail("exposure", "exposures must be positive");
  idx.voltages = m.has("voltages") ? m.getReals("voltages") : std::vector<double>{};
  const cv::FileNode files = m.raw("files");
  if (!files.empty() && !files.isSeq()) m.fail("files", "must be a sequence of file names");
  for (const auto& n : files) {
    if (!n.isString()) m.fail("files", "must hold file names");
    idx.files.push_back(static_cast<std::string>(n));
  }
  if (idx.files.size() != idx.voltages.size())
    m.fail("files", "lists " + std::to_string(idx.files.size()) + " images but voltages has " +
                        std::to_string(idx.voltages.size()) + " entries");
  const fs::path dir = file.parent_path();
  if (!idx.laser_off.empty() && !fs::exists(dir / idx.laser_off))
    m.fail("laser_off", "image '" + (dir / idx.laser_off).string() + "' is missing");
  for (const auto& name : idx.files)
    if (!fs::exists(dir / name))
      m.fail("files", "image '" + (dir / name).string() + "' is missing");
  return idx;
}

std::string laserImageName(double voltage) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "U_%+.4f.png", voltage);
  return buf;
}

std::vector<fs::path> listIndexedFolders(const fs::path& dir, const char* index_file) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::exists(e.path() / index_file)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace stria
