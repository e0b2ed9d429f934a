#pragma once
// USB (UVC) and frame-grabber cameras through Video4Linux2, via OpenCV's V4L2 backend. Free run
// only: grab() discards the frames the driver queued before the call, so the frame returned was
// exposed after it. Colour sensors are converted to grey.
#include <memory>
#include <string>
#include <vector>

#include "core/devices/camera.h"

namespace cv {
class VideoCapture;
}

namespace stria::devices {

// /dev/video* nodes that open as capture devices; ids are "v4l2:/dev/videoN".
std::vector<CameraInfo> listV4l2Cameras();

class V4l2Camera : public Camera {
 public:
  // `device`: /dev/videoN or the index N. Throws DeviceError naming it when it cannot be opened.
  explicit V4l2Camera(const std::string& device);
  ~V4l2Camera() override;

  std::string description() const override;
  cv::Size size() const override;
  int bitDepth() const override { return 8; }
  double exposureUs() const override;
  void setExposureUs(double us) override;
  std::pair<double, double> exposureRangeUs() const override { return {100, 1e7}; }
  double gainDb() const override;
  void setGainDb(double db) override;
  Frame grab(int timeout_ms = 2000) override;
  TriggerMode triggerMode() const override { return TriggerMode::FreeRun; }

 private:
  std::string device_;
  std::unique_ptr<cv::VideoCapture> capture_;
  uint64_t frames_ = 0;
};

}  // namespace stria::devices
