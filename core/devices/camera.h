#pragma once
// The camera interface every backend implements (virtual rig today; Aravis / V4L2 / image folder
// with the devices issue). A frame is the image plus when it was taken; settings are applied
// before the next frame.
#include <cstdint>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

namespace stria::devices {

// A device failed (timeout, lost connection, refused setting). The message names the device.
struct DeviceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Frame {
  cv::Mat image;           // CV_8U, or CV_16U for 12/16-bit sensors
  int bit_depth = 8;       // significant bits of each pixel
  double timestamp_s = 0;  // seconds on the host's steady clock
  uint64_t id = 0;         // frame counter of this camera
};

class Camera {
 public:
  virtual ~Camera() = default;
  virtual std::string description() const = 0;  // "virtual rig 'paper' camera", model + serial
  virtual cv::Size size() const = 0;
  virtual int bitDepth() const = 0;
  virtual double exposureUs() const = 0;
  virtual void setExposureUs(double us) = 0;  // throws DeviceError outside exposureRangeUs()
  virtual std::pair<double, double> exposureRangeUs() const = 0;
  virtual double gainDb() const = 0;
  virtual void setGainDb(double db) = 0;
  // The next frame; throws DeviceError when none arrives within `timeout_ms`.
  virtual Frame grab(int timeout_ms = 2000) = 0;
};

}  // namespace stria::devices
