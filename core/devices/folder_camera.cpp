#include "core/devices/folder_camera.h"

#include "core/devices/host_clock.h"

#include <algorithm>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

namespace stria::devices {
namespace {

bool isImageFile(const std::filesystem::path& p) {
  static const std::set<std::string> kExtensions = {".png", ".tif", ".tiff", ".bmp",
                                                    ".pgm", ".jpg", ".jpeg"};
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return kExtensions.count(ext) > 0;
}

// Mono image as a camera gives it: grey, 8 or 16 bits.
cv::Mat readMono(const std::filesystem::path& file) {
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty())
    throw DeviceError("image folder: cannot read " + file.string() + " (missing or corrupt)");
  if (image.channels() == 3)
    cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, image, cv::COLOR_BGRA2GRAY);
  if (image.depth() != CV_8U && image.depth() != CV_16U)
    throw DeviceError("image folder: " + file.string() + " is neither 8 nor 16 bit");
  return image;
}

}  // namespace

FolderCamera::FolderCamera(const std::filesystem::path& folder, bool loop)
    : folder_(folder), loop_(loop) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw DeviceError("image folder " + folder.string() + ": not a folder");
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (entry.is_regular_file() && isImageFile(entry.path())) images_.push_back(entry.path());
  std::sort(images_.begin(), images_.end());
  if (images_.empty())
    throw DeviceError("image folder " + folder.string() +
                      ": holds no image (png, tif, bmp, pgm, jpg)");
  const cv::Mat first = readMono(images_.front());
  size_ = first.size();
  bit_depth_ = first.depth() == CV_8U ? 8 : 16;
}

std::string FolderCamera::description() const { return "image folder " + folder_.string(); }

void FolderCamera::setExposureUs(double us) {
  const auto [lo, hi] = exposureRangeUs();
  if (!(us >= lo && us <= hi))
    throw DeviceError(description() + ": exposure " + std::to_string(us) + " us is out of range");
  exposure_us_ = us;
}

Frame FolderCamera::grab(int /*timeout_ms*/) {
  if (next_ >= images_.size()) {
    if (!loop_)
      throw DeviceError(description() + ": no more images (" + std::to_string(images_.size()) +
                        " played)");
    next_ = 0;
  }
  Frame frame;
  frame.image = readMono(images_[next_++]);
  if (frame.image.size() != size_)
    throw DeviceError(description() + ": " + images_[next_ - 1].filename().string() + " is " +
                      std::to_string(frame.image.cols) + "x" + std::to_string(frame.image.rows) +
                      ", the first image is " + std::to_string(size_.width) + "x" +
                      std::to_string(size_.height));
  frame.bit_depth = bit_depth_;
  frame.timestamp_s = hostSeconds();
  frame.id = ++frames_;
  frame.exposure_us = exposure_us_;
  frame.gain_db = gain_db_;
  frame.pixel_format = pixelFormat();
  return frame;
}

}  // namespace stria::devices
