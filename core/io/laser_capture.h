#pragma once
// Index of a folder of laser images taken at known galvo voltages: one board pose of the galvo
// calibration set (galvo/pose_NNN/capture.yaml, with a laser-off image) or one scan sweep
// (scan/NAME/scan.yaml). Rewritten atomically after every image, so it always lists exactly the
// images that are on disk.
#include <filesystem>
#include <string>
#include <vector>

namespace stria {

inline constexpr const char* kGalvoDir = "galvo";
inline constexpr const char* kLaserDir = "laser";  // a fixed line laser's set (no galvo)
inline constexpr const char* kScanDir = "scan";
inline constexpr const char* kGalvoIndexFile = "capture.yaml";
inline constexpr const char* kScanIndexFile = "scan.yaml";

struct LaserCaptureIndex {
  int format_version = 1;
  double exposure = 1.0;            // relative exposure the images were taken with
  std::string laser_off;            // laser-off image file name (galvo poses), may be empty
  double laser_off_exposure = 1.0;  // relative exposure of the laser-off image
  std::vector<double> voltages;     // V, one per laser-on image
  std::vector<std::string> files;   // file names relative to the index's folder
};

void writeLaserCaptureIndex(const std::filesystem::path& file, const LaserCaptureIndex& index);
// Checks that counts match and that every listed image exists (error names the file).
LaserCaptureIndex readLaserCaptureIndex(const std::filesystem::path& file);

// "U_+1.2500.png": the voltage in the file name too, so a folder is readable by people.
std::string laserImageName(double voltage);

// Sub-folders of `dir` that hold `index_file`, sorted by name.
std::vector<std::filesystem::path> listIndexedFolders(const std::filesystem::path& dir,
                                                      const char* index_file);

}  // namespace stria
