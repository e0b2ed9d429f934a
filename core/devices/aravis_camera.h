#pragma once
// GenICam cameras through Aravis: GigE Vision and USB3 Vision. Opens by device id, IP address or
// serial number; sets features by name (with the common aliases: ExposureTime/ExposureTimeAbs,
// Gain/GainRaw); streams into a pool of buffers with chunks off; and reconnects by itself once
// when the camera is lost (power cycle, cable), re-applying every setting made through this
// object.
#include <memory>
#include <string>
#include <vector>

#include "core/devices/camera.h"

namespace stria::devices {

struct AravisOptions {
  int buffers = 16;            // stream buffer pool
  int packet_size = 0;         // GigE packet size in bytes; 0: negotiated (auto)
  bool packet_resend = true;   // GigE: ask the camera to resend lost packets
  bool packet_socket = true;   // GigE: Aravis's raw packet socket when it may (root / CAP_NET_RAW)
  int packet_timeout_ms = 20;  // GigE: wait for a missing packet before asking again
  int frame_retention_ms = 200;
  TriggerMode trigger = TriggerMode::Software;  // FreeRun when the camera has no software trigger
  std::string pixel_format;                     // empty: keep the camera's
  bool reconnect = true;                        // reopen once when the camera is lost
};

// The GenICam cameras Aravis sees now (GigE discovery + USB3); ids are "aravis:<device id>".
std::vector<CameraInfo> listAravisCameras();

class AravisCamera : public Camera {
 public:
  // `device`: an Aravis device id ("Aravis-Fake-GV01"), an IP address, or a serial number.
  // Throws DeviceError naming `device` (and listing what was found) when it cannot be opened.
  explicit AravisCamera(const std::string& device, AravisOptions options = {});
  ~AravisCamera() override;
  AravisCamera(const AravisCamera&) = delete;
  AravisCamera& operator=(const AravisCamera&) = delete;

  std::string description() const override;
  cv::Size size() const override;
  int bitDepth() const override;
  double exposureUs() const override;
  void setExposureUs(double us) override;
  std::pair<double, double> exposureRangeUs() const override;
  double gainDb() const override;
  void setGainDb(double db) override;
  Frame grab(int timeout_ms = 2000) override;

  std::string pixelFormat() const override;
  void setPixelFormat(const std::string& format) override;
  cv::Rect roi() const override;
  void setRoi(const cv::Rect& roi) override;
  TriggerMode triggerMode() const override;
  void setTriggerMode(TriggerMode mode) override;
  uint64_t droppedFrames() const override;

  // GenICam features by name, for what the interface does not cover (alias-aware for the common
  // ones). Throw DeviceError naming the feature and the camera.
  void setFeature(const std::string& name, const std::string& value);
  std::string feature(const std::string& name) const;

  // Stream statistics since open: complete frames, failed (incomplete / lost) frames and
  // buffer underruns (frames the camera sent while no buffer was free).
  struct Statistics {
    uint64_t completed = 0, failures = 0, underruns = 0;
    int reconnects = 0;
  };
  Statistics statistics() const;
  // Closes and reopens the camera, re-applying the settings (what grab() does once by itself).
  void reconnect();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stria::devices
