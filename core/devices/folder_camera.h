#pragma once
// Offline replay: a folder of images played back as a camera (sorted by file name), so every
// capture and scan path can be run again on recorded data. Exposure and gain are kept as
// settings but change nothing; each grab returns the next image.
#include <filesystem>
#include <string>
#include <vector>

#include "core/devices/camera.h"

namespace stria::devices {

class FolderCamera : public Camera {
 public:
  // Throws DeviceError naming the folder when it is missing or holds no image.
  explicit FolderCamera(const std::filesystem::path& folder, bool loop = false);

  std::string description() const override;
  cv::Size size() const override { return size_; }
  int bitDepth() const override { return bit_depth_; }
  double exposureUs() const override { return exposure_us_; }
  void setExposureUs(double us) override;
  std::pair<double, double> exposureRangeUs() const override { return {1, 1e7}; }
  double gainDb() const override { return gain_db_; }
  void setGainDb(double db) override { gain_db_ = db; }
  // The next image; at the end DeviceError("... no more images") unless looping.
  Frame grab(int timeout_ms = 2000) override;

  const std::vector<std::filesystem::path>& images() const { return images_; }
  size_t position() const { return next_; }

 private:
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> images_;
  bool loop_;
  size_t next_ = 0;
  uint64_t frames_ = 0;
  cv::Size size_;
  int bit_depth_ = 8;
  double exposure_us_ = 10000, gain_db_ = 0;
};

}  // namespace stria::devices
