#include "core/devices/v4l2_camera.h"

#include "core/devices/host_clock.h"

#include <chrono>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace stria::devices {
namespace {

bool isIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

std::vector<CameraInfo> listV4l2Cameras() {
  std::vector<CameraInfo> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/dev", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("video", 0) != 0 || !isIndex(name.substr(5))) continue;
    cv::VideoCapture probe(entry.path().string(), cv::CAP_V4L2);
    if (!probe.isOpened()) continue;  // metadata nodes of the same camera do not open
    CameraInfo c;
    c.backend = "v4l2";
    c.id = "v4l2:" + entry.path().string();
    c.address = entry.path().string();
    c.protocol = "V4L2";
    out.push_back(std::move(c));
  }
  return out;
}

V4l2Camera::V4l2Camera(const std::string& device)
    : device_(device), capture_(std::make_unique<cv::VideoCapture>()) {
  const bool ok = isIndex(device) ? capture_->open(std::stoi(device), cv::CAP_V4L2)
                                  : capture_->open(device, cv::CAP_V4L2);
  if (!ok)
    throw DeviceError("V4L2 camera " + device +
                      ": cannot open (missing, busy, or not a capture device)");
  capture_->set(cv::CAP_PROP_BUFFERSIZE, 1);  // fewer stale frames to discard per grab
}

V4l2Camera::~V4l2Camera() = default;

std::string V4l2Camera::description() const {
  return "V4L2 camera " + device_ + " (" + capture_->getBackendName() + ")";
}

cv::Size V4l2Camera::size() const {
  return {static_cast<int>(capture_->get(cv::CAP_PROP_FRAME_WIDTH)),
          static_cast<int>(capture_->get(cv::CAP_PROP_FRAME_HEIGHT))};
}

// V4L2 exposure_absolute counts in 100 us units.
double V4l2Camera::exposureUs() const { return capture_->get(cv::CAP_PROP_EXPOSURE) * 100.0; }

void V4l2Camera::setExposureUs(double us) {
  const auto [lo, hi] = exposureRangeUs();
  if (!(us >= lo && us <= hi))
    throw DeviceError(description() + ": exposure " + std::to_string(us) + " us is out of range");
  capture_->set(cv::CAP_PROP_AUTO_EXPOSURE, 1);  // V4L2_EXPOSURE_MANUAL
  if (!capture_->set(cv::CAP_PROP_EXPOSURE, us / 100.0))
    throw DeviceError(description() + ": the driver refused exposure " + std::to_string(us) +
                      " us");
}

double V4l2Camera::gainDb() const { return capture_->get(cv::CAP_PROP_GAIN); }

void V4l2Camera::setGainDb(double db) {
  if (!capture_->set(cv::CAP_PROP_GAIN, db))
    throw DeviceError(description() + ": the driver refused gain " + std::to_string(db));
}

Frame V4l2Camera::grab(int timeout_ms) {
  const double called = hostSeconds();
  // Drop what the driver buffered before the call, then take the next frame.
  const int queued = std::max(1, static_cast<int>(capture_->get(cv::CAP_PROP_BUFFERSIZE)));
  for (int i = 0; i < queued; ++i) capture_->grab();
  cv::Mat image;
  if (!capture_->read(image) || image.empty())
    throw DeviceError(description() + ": no frame (device lost?)");
  if (hostSeconds() - called > timeout_ms / 1000.0)
    throw DeviceError(description() + ": no frame within " + std::to_string(timeout_ms) + " ms");
  Frame frame;
  if (image.channels() == 3)
    cv::cvtColor(image, frame.image, cv::COLOR_BGR2GRAY);
  else
    frame.image = image;
  frame.bit_depth = 8;
  frame.timestamp_s = hostSeconds();
  frame.id = ++frames_;
  frame.pixel_format = "Mono8";
  return frame;
}

}  // namespace stria::devices
