#pragma once
// The camera interface every backend implements: the virtual rig (in process), Aravis (GigE
// Vision / USB3 Vision), V4L2 through OpenCV, and an image-folder player. A frame is the image
// plus when and how it was taken; settings are applied before the next frame. grab() returns a
// frame exposed after the call (software trigger where the camera has one), so a frame taken
// after a galvo step always shows the new stripe.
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
  // Metadata as the camera reported it (0 / empty when the backend does not know).
  uint64_t device_timestamp_ns = 0;
  double exposure_us = 0;
  double gain_db = 0;
  std::string pixel_format;  // GenICam name: Mono8, Mono12, Mono16
};

// One camera a backend can open: `id` is what openCamera() takes ("aravis:Aravis-Fake-GV01").
struct CameraInfo {
  std::string id, backend, vendor, model, serial, address, protocol;
};

// How frames are started: software trigger (one exposure per grab, the default for captures)
// or free run (the camera streams at its frame rate; grab returns the complete frames in stream
// order, the ones queued since the last grab first, so a fast enough reader loses none).
enum class TriggerMode { Software, FreeRun };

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

  // Optional settings: the defaults describe a fixed full-frame mono camera and refuse changes
  // with a DeviceError naming the camera.
  virtual std::string pixelFormat() const { return bitDepth() > 8 ? "Mono16" : "Mono8"; }
  virtual void setPixelFormat(const std::string& format);
  virtual cv::Rect roi() const { return {0, 0, size().width, size().height}; }
  virtual void setRoi(const cv::Rect& roi);
  virtual TriggerMode triggerMode() const { return TriggerMode::Software; }
  virtual void setTriggerMode(TriggerMode mode);
  // Frames the camera sent that never arrived complete (lost packets, no free buffer).
  virtual uint64_t droppedFrames() const { return 0; }
};

}  // namespace stria::devices
