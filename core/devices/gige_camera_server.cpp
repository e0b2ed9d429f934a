#include "core/devices/gige_camera_server.h"

#include <arpa/inet.h>
#include <arv.h>
#include <ifaddrs.h>
#include <net/if.h>

#include <algorithm>
#include <cstring>
#include <mutex>

namespace stria::devices {

struct GigeCameraServer::Impl {
  Camera* source = nullptr;
  ArvGvFakeCamera* gv = nullptr;
  std::string serial, address;
  mutable std::mutex error_mutex;
  std::string error;
  double exposure_us = -1, gain_db = -1;  // as last applied to `source`
};

namespace {

// IPv4 address of `interface` (a name such as "lo", or already an address).
std::string interfaceAddress(const std::string& interface) {
  in_addr probe{};
  if (inet_pton(AF_INET, interface.c_str(), &probe) == 1) return interface;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return "";
  std::string found;
  for (ifaddrs* a = list; a; a = a->ifa_next)
    if (a->ifa_addr && a->ifa_addr->sa_family == AF_INET && interface == a->ifa_name) {
      char text[INET_ADDRSTRLEN] = {};
      inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, text, sizeof text);
      found = text;
      break;
    }
  freeifaddrs(list);
  return found;
}

}  // namespace

// Aravis calls this from the fake camera's thread for every frame it sends.
struct GigeFill {
  static void fill(ArvBuffer* buffer, void* data, guint32 exposure_us, guint32 gain,
                   ArvPixelFormat format) {
    auto* server = static_cast<GigeCameraServer*>(data);
    GigeCameraServer::Impl& s = *server->impl_;
    try {
      Camera& source = *s.source;
      const auto [lo, hi] = source.exposureRangeUs();
      const double exposure = std::clamp(static_cast<double>(exposure_us), lo, hi);
      if (exposure != s.exposure_us) source.setExposureUs(exposure);
      s.exposure_us = exposure;
      // The fake camera's GainRaw (0..10) is taken as dB.
      if (static_cast<double>(gain) != s.gain_db) source.setGainDb(gain);
      s.gain_db = gain;
      const Frame frame = source.grab(5000);
      const int w = static_cast<int>(arv_buffer_get_image_width(buffer));
      const int h = static_cast<int>(arv_buffer_get_image_height(buffer));
      size_t size = 0;
      auto* out = static_cast<uint8_t*>(const_cast<void*>(arv_buffer_get_data(buffer, &size)));
      // Before it is sent the buffer reports no received bytes: its capacity is the payload the
      // fake camera allocated it with.
      if (size == 0) size = arv_fake_camera_get_payload(arv_gv_fake_camera_get_fake_camera(s.gv));
      const bool wide = format == ARV_PIXEL_FORMAT_MONO_16;
      const size_t bytes = static_cast<size_t>(w) * h * (wide ? 2 : 1);
      if (!out || size < bytes)
        throw DeviceError("frame buffer of " + std::to_string(size) + " bytes is too small for " +
                          std::to_string(w) + "x" + std::to_string(h));
      cv::Mat image = frame.image;
      if (image.size() != cv::Size(w, h)) {
        // The client chose a region: serve the matching part of the sensor (offsets ignored).
        image = image(cv::Rect(0, 0, std::min(w, image.cols), std::min(h, image.rows)));
        cv::Mat padded = cv::Mat::zeros(h, w, image.type());
        image.copyTo(padded(cv::Rect(0, 0, image.cols, image.rows)));
        image = padded;
      }
      cv::Mat converted;
      if (wide) {
        // Mono16 is MSB-aligned: scale the source's significant bits to 16.
        image.convertTo(converted, CV_16U,
                        image.depth() == CV_8U ? 257.0 : 65535.0 / ((1 << frame.bit_depth) - 1));
      } else {
        image.convertTo(converted, CV_8U,
                        image.depth() == CV_8U ? 1.0 : 255.0 / ((1 << frame.bit_depth) - 1));
      }
      for (int y = 0; y < h; ++y)
        std::memcpy(out + static_cast<size_t>(y) * w * converted.elemSize(), converted.ptr(y),
                    w * converted.elemSize());
      ++server->frames_;
      std::lock_guard lock(s.error_mutex);
      s.error.clear();
    } catch (const std::exception& e) {
      std::lock_guard lock(s.error_mutex);
      s.error = e.what();
    }
  }
};

GigeCameraServer::GigeCameraServer(Camera& source, const std::string& interface,
                                   const std::string& serial)
    : impl_(std::make_unique<Impl>()) {
  impl_->source = &source;
  impl_->serial = serial;
  impl_->address = interfaceAddress(interface);
  if (impl_->address.empty())
    throw DeviceError("GigE camera server: no IPv4 interface '" + interface + "'");
  impl_->gv = arv_gv_fake_camera_new(interface.c_str(), serial.c_str());
  if (!impl_->gv || !arv_gv_fake_camera_is_running(impl_->gv)) {
    if (impl_->gv) g_clear_object(&impl_->gv);
    throw DeviceError("GigE camera server on " + interface +
                      ": cannot start (UDP port 3956 already used by another camera?)");
  }
  ArvFakeCamera* fake = arv_gv_fake_camera_get_fake_camera(impl_->gv);
  const cv::Size size = source.size();
  arv_fake_camera_write_register(fake, ARV_FAKE_CAMERA_REGISTER_SENSOR_WIDTH, size.width);
  arv_fake_camera_write_register(fake, ARV_FAKE_CAMERA_REGISTER_SENSOR_HEIGHT, size.height);
  arv_fake_camera_write_register(fake, ARV_FAKE_CAMERA_REGISTER_WIDTH, size.width);
  arv_fake_camera_write_register(fake, ARV_FAKE_CAMERA_REGISTER_HEIGHT, size.height);
  arv_fake_camera_write_register(
      fake, ARV_FAKE_CAMERA_REGISTER_PIXEL_FORMAT,
      source.bitDepth() > 8 ? ARV_PIXEL_FORMAT_MONO_16 : ARV_PIXEL_FORMAT_MONO_8);
  arv_fake_camera_write_register(fake, ARV_FAKE_CAMERA_REGISTER_EXPOSURE_TIME_US,
                                 static_cast<guint32>(source.exposureUs()));
  arv_fake_camera_set_fill_pattern(fake, &GigeFill::fill, this);
}

GigeCameraServer::~GigeCameraServer() {
  if (impl_->gv) {
    arv_fake_camera_set_fill_pattern(arv_gv_fake_camera_get_fake_camera(impl_->gv), nullptr,
                                     nullptr);
    g_clear_object(&impl_->gv);  // stops its thread and closes the sockets
  }
}

std::string GigeCameraServer::deviceId() const { return "Aravis-Fake-" + impl_->serial; }
std::string GigeCameraServer::address() const { return impl_->address; }
std::string GigeCameraServer::lastError() const {
  std::lock_guard lock(impl_->error_mutex);
  return impl_->error;
}

}  // namespace stria::devices
