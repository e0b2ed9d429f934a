#include "core/devices/aravis_camera.h"

#include "core/devices/host_clock.h"

#include <arv.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <optional>
#include <sstream>
#include <utility>

namespace stria::devices {
namespace {

// Takes a GError, returns its message and frees it.
std::string takeError(GError*& error) {
  std::string m = error ? error->message : "unknown error";
  if (error) g_clear_error(&error);
  return m;
}

// Aravis keeps one process-wide device list, not locked against concurrent updates: every
// update and lookup (discovery, resolving, opening) goes through this mutex.
std::mutex& deviceListMutex() {
  static std::mutex m;
  return m;
}

bool isIpAddress(const std::string& s) {
  int a, b, c, d;
  char tail;
  return std::sscanf(s.c_str(), "%d.%d.%d.%d%c", &a, &b, &c, &d, &tail) == 4;
}

std::string seenCameras() {
  std::ostringstream m;
  const unsigned n = arv_get_n_devices();
  if (n == 0) return "Aravis sees no camera";
  m << "Aravis sees:";
  for (unsigned i = 0; i < n; ++i)
    m << (i ? "," : "") << " " << arv_get_device_id(i) << " (" << arv_get_device_address(i)
      << ", serial " << (arv_get_device_serial_nbr(i) ? arv_get_device_serial_nbr(i) : "?") << ")";
  return m.str();
}

// The id Aravis opens for `device`: a listed id, or the id of the camera with that serial or
// address; an IP address is opened directly (no discovery needed, e.g. across routers).
std::optional<std::string> resolveDevice(const std::string& device) {
  // The caller holds deviceListMutex().
  arv_update_device_list();
  const unsigned n = arv_get_n_devices();
  for (unsigned i = 0; i < n; ++i) {
    const char* id = arv_get_device_id(i);
    const char* serial = arv_get_device_serial_nbr(i);
    const char* address = arv_get_device_address(i);
    const char* physical = arv_get_device_physical_id(i);
    if ((id && device == id) || (serial && device == serial) || (address && device == address) ||
        (physical && device == physical))
      return std::string(id);
  }
  if (isIpAddress(device)) return device;
  return std::nullopt;
}

// Pixel formats Stria reads: unpacked mono, 8 or 16 bits per pixel in memory.
struct MonoFormat {
  int bit_depth = 0;
  int cv_type = 0;
};
std::optional<MonoFormat> monoFormat(ArvPixelFormat f) {
  switch (f) {
    case ARV_PIXEL_FORMAT_MONO_8:
      return MonoFormat{8, CV_8U};
    case ARV_PIXEL_FORMAT_MONO_10:
      return MonoFormat{10, CV_16U};
    case ARV_PIXEL_FORMAT_MONO_12:
      return MonoFormat{12, CV_16U};
    case ARV_PIXEL_FORMAT_MONO_14:
      return MonoFormat{14, CV_16U};
    case ARV_PIXEL_FORMAT_MONO_16:
      return MonoFormat{16, CV_16U};
    default:
      return std::nullopt;
  }
}

void onControlLost(ArvDevice*, gpointer flag) {
  static_cast<std::atomic<bool>*>(flag)->store(true);
}

}  // namespace

std::vector<CameraInfo> listAravisCameras() {
  std::lock_guard list_lock(deviceListMutex());
  arv_update_device_list();
  std::vector<CameraInfo> out;
  const unsigned n = arv_get_n_devices();
  auto str = [](const char* s) { return std::string(s ? s : ""); };
  for (unsigned i = 0; i < n; ++i) {
    CameraInfo c;
    c.backend = "aravis";
    c.id = "aravis:" + str(arv_get_device_id(i));
    c.vendor = str(arv_get_device_vendor(i));
    c.model = str(arv_get_device_model(i));
    c.serial = str(arv_get_device_serial_nbr(i));
    c.address = str(arv_get_device_address(i));
    c.protocol = str(arv_get_device_protocol(i));
    out.push_back(std::move(c));
  }
  return out;
}

struct AravisCamera::Impl {
  std::string device;  // as the user named it
  AravisOptions options;
  std::string id, name;  // resolved Aravis id; "vendor model (serial)"
  ArvCamera* camera = nullptr;
  ArvStream* stream = nullptr;
  std::atomic<bool> control_lost{false};
  mutable std::mutex mutex;
  bool software_trigger = false;  // the mode in use now
  // Frame metadata as of the stream start or the last change through this object.
  std::string stream_format;
  double stream_exposure_us = 0, stream_gain = 0;
  uint64_t frames = 0;
  Statistics past;  // of the streams closed by reconnects
  // Settings made through this object, re-applied after a reconnect, in order.
  std::optional<double> exposure_us, gain;
  std::optional<cv::Rect> roi;
  std::vector<std::pair<std::string, std::string>> features;

  std::string who() const { return "camera '" + (name.empty() ? device : name) + "'"; }
  [[noreturn]] void fail(const std::string& what, GError*& error) const {
    throw DeviceError(who() + ": " + what + ": " + takeError(error));
  }

  void open() {
    {
      std::lock_guard list_lock(deviceListMutex());
      const auto resolved = resolveDevice(device);
      if (!resolved)
        throw DeviceError("camera '" + device + "': not found; " + seenCameras() +
                          " (open by device id, IP address or serial number)");
      id = *resolved;
      GError* error = nullptr;
      camera = arv_camera_new(id.c_str(), &error);
      if (!camera) throw DeviceError("camera '" + device + "': cannot open: " + takeError(error));
    }
    control_lost = false;
    g_signal_connect(arv_camera_get_device(camera), "control-lost", G_CALLBACK(onControlLost),
                     &control_lost);
    const char* vendor = arv_camera_get_vendor_name(camera, nullptr);
    const char* model = arv_camera_get_model_name(camera, nullptr);
    const char* serial = arv_camera_get_device_serial_number(camera, nullptr);
    name = std::string(vendor ? vendor : "?") + " " + (model ? model : "?") + " (" +
           (serial ? serial : id) + ")";
    configureTransport();
    applySettings();
    startStream();
  }

  void configureTransport() {
    GError* error = nullptr;
    if (arv_camera_is_gv_device(camera)) {
      if (options.packet_size > 0)
        arv_camera_gv_set_packet_size(camera, options.packet_size, &error);
      else
        arv_camera_gv_auto_packet_size(camera, &error);
      if (error) fail("cannot set the GigE packet size", error);
    }
    // Chunk data (per-frame metadata blocks) off: Stria reads plain images.
    if (arv_camera_are_chunks_available(camera, nullptr)) {
      arv_camera_set_chunk_mode(camera, FALSE, &error);
      if (error) g_clear_error(&error);  // some cameras lock chunk mode; frames still work
    }
  }

  void applySettings() {
    GError* error = nullptr;
    if (!options.pixel_format.empty()) {
      arv_camera_set_pixel_format_from_string(camera, options.pixel_format.c_str(), &error);
      if (error) fail("cannot set pixel format " + options.pixel_format, error);
    }
    if (roi) {
      arv_camera_set_region(camera, roi->x, roi->y, roi->width, roi->height, &error);
      if (error) fail("cannot set the region of interest", error);
    }
    if (exposure_us) {
      arv_camera_set_exposure_time(camera, *exposure_us, &error);
      if (error) fail("cannot set the exposure time", error);
    }
    if (gain) {
      arv_camera_set_gain(camera, *gain, &error);
      if (error) fail("cannot set the gain", error);
    }
    for (const auto& [feature, value] : features) setFeatureNow(feature, value);
    applyTrigger();
  }

  void applyTrigger() {
    GError* error = nullptr;
    const bool can_trigger = arv_camera_is_software_trigger_supported(camera, nullptr);
    software_trigger = options.trigger == TriggerMode::Software && can_trigger;
    if (software_trigger)
      arv_camera_set_trigger(camera, "Software", &error);
    else
      arv_camera_clear_triggers(camera, &error);
    if (error) fail("cannot set the trigger mode", error);
  }

  // The node for `feature`, trying the common alias when the camera names it differently
  // (SFNC ExposureTime vs the older ExposureTimeAbs, Gain vs GainRaw, ...).
  ArvGcNode* featureNode(const std::string& feature) const {
    static const std::pair<const char*, const char*> kAliases[] = {
        {"ExposureTime", "ExposureTimeAbs"},
        {"Gain", "GainRaw"},
        {"AcquisitionFrameRate", "AcquisitionFrameRateAbs"},
        {"BlackLevel", "BlackLevelRaw"},
    };
    ArvDevice* dev = arv_camera_get_device(camera);
    if (ArvGcNode* node = arv_device_get_feature(dev, feature.c_str())) return node;
    for (const auto& [a, b] : kAliases) {
      if (feature == a) return arv_device_get_feature(dev, b);
      if (feature == b) return arv_device_get_feature(dev, a);
    }
    return nullptr;
  }

  void setFeatureNow(const std::string& feature, const std::string& value) {
    GError* error = nullptr;
    ArvGcNode* node = featureNode(feature);
    if (!node) throw DeviceError(who() + ": the camera has no GenICam feature '" + feature + "'");
    if (ARV_IS_GC_COMMAND(node))
      arv_gc_command_execute(ARV_GC_COMMAND(node), &error);
    else if (ARV_IS_GC_FEATURE_NODE(node))
      arv_gc_feature_node_set_value_from_string(ARV_GC_FEATURE_NODE(node), value.c_str(), &error);
    else
      throw DeviceError(who() + ": '" + feature + "' is not a settable feature");
    if (error) fail("cannot set " + feature + " = " + value, error);
  }

  std::string featureNow(const std::string& feature) const {
    GError* error = nullptr;
    ArvGcNode* node = featureNode(feature);
    if (!node || !ARV_IS_GC_FEATURE_NODE(node))
      throw DeviceError(who() + ": the camera has no GenICam feature '" + feature + "'");
    const char* v = arv_gc_feature_node_get_value_as_string(ARV_GC_FEATURE_NODE(node), &error);
    if (error) fail("cannot read " + feature, error);
    return v ? v : "";
  }

  void startStream() {
    GError* error = nullptr;
    if (arv_camera_is_gv_device(camera))
      arv_gv_device_set_stream_options(ARV_GV_DEVICE(arv_camera_get_device(camera)),
                                       options.packet_socket
                                           ? ARV_GV_STREAM_OPTION_NONE
                                           : ARV_GV_STREAM_OPTION_PACKET_SOCKET_DISABLED);
    stream = arv_camera_create_stream(camera, nullptr, nullptr, &error);
    if (!stream) fail("cannot open the stream", error);
    if (ARV_IS_GV_STREAM(stream))
      g_object_set(stream, "packet-resend",
                   options.packet_resend ? ARV_GV_STREAM_PACKET_RESEND_ALWAYS
                                         : ARV_GV_STREAM_PACKET_RESEND_NEVER,
                   "packet-timeout", static_cast<unsigned>(options.packet_timeout_ms * 1000),
                   "frame-retention", static_cast<unsigned>(options.frame_retention_ms * 1000),
                   // A kernel socket buffer sized to the frame, so a burst of packets is not
                   // dropped before the stream thread reads it (plain UDP sockets).
                   "socket-buffer", ARV_GV_STREAM_SOCKET_BUFFER_AUTO, nullptr);
    const char* format = arv_camera_get_pixel_format_as_string(camera, nullptr);
    stream_format = format ? format : "";
    stream_exposure_us = arv_camera_get_exposure_time(camera, nullptr);
    stream_gain = arv_camera_get_gain(camera, nullptr);
    const unsigned payload = arv_camera_get_payload(camera, &error);
    if (error) fail("cannot read the payload size", error);
    for (int i = 0; i < std::max(2, options.buffers); ++i)
      arv_stream_push_buffer(stream, arv_buffer_new(payload, nullptr));
    arv_camera_set_acquisition_mode(camera, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
    if (error) fail("cannot set continuous acquisition", error);
    arv_camera_start_acquisition(camera, &error);
    if (error) fail("cannot start the acquisition", error);
  }

  void stopStream() {
    if (!stream) return;
    guint64 completed = 0, failures = 0, underruns = 0;
    arv_stream_get_statistics(stream, &completed, &failures, &underruns);
    past.completed += completed;
    past.failures += failures;
    past.underruns += underruns;
    if (camera && !control_lost) arv_camera_stop_acquisition(camera, nullptr);
    g_clear_object(&stream);
  }

  void close() {
    stopStream();
    g_clear_object(&camera);
  }

  // A setting that changes the payload (format, region) needs the stream rebuilt.
  // If the change is refused the stream is restarted as it was, so the camera keeps working.
  template <class Change>
  void withStreamStopped(Change change) {
    stopStream();
    try {
      change();
    } catch (...) {
      startStream();
      throw;
    }
    startStream();
  }

  void reconnect() {
    close();
    ++past.reconnects;
    open();
  }

  // Before any use: a camera lost earlier is reopened (once per call), or a DeviceError says so.
  void ensureOpen() {
    if (camera && !control_lost) return;
    if (!options.reconnect) throw DeviceError(who() + ": disconnected");
    try {
      reconnect();
    } catch (const DeviceError& e) {
      close();
      throw DeviceError(who() + ": disconnected, and reconnecting failed: " + e.what());
    }
  }

  // True when the camera still answers on its control channel.
  bool answers() {
    if (control_lost || !camera) return false;
    GError* error = nullptr;
    arv_camera_get_exposure_time(camera, &error);
    if (!error) return true;
    g_clear_error(&error);
    return false;
  }

  // Returns stale buffers (frames exposed before this grab) to the pool.
  void drain() {
    while (ArvBuffer* b = arv_stream_try_pop_buffer(stream)) arv_stream_push_buffer(stream, b);
  }

  std::optional<Frame> tryGrab(int timeout_ms) {
    GError* error = nullptr;
    // Software trigger: frames queued before this call are stale, so they go back to the pool.
    // Free run: they are the stream itself (grab returns them in order, none skipped).
    if (software_trigger) drain();
    if (software_trigger) {
      arv_camera_software_trigger(camera, &error);
      if (error) {
        g_clear_error(&error);
        return std::nullopt;
      }
    }
    const double deadline = hostSeconds() + timeout_ms / 1000.0;
    while (true) {
      const double left = deadline - hostSeconds();
      if (left <= 0) return std::nullopt;
      ArvBuffer* buffer = arv_stream_timeout_pop_buffer(stream, static_cast<guint64>(left * 1e6));
      if (!buffer) return std::nullopt;
      if (arv_buffer_get_status(buffer) != ARV_BUFFER_STATUS_SUCCESS) {
        arv_stream_push_buffer(stream, buffer);  // incomplete: counted in the statistics
        continue;
      }
      Frame frame = toFrame(buffer);
      arv_stream_push_buffer(stream, buffer);
      return frame;
    }
  }

  Frame toFrame(ArvBuffer* buffer) {
    const ArvPixelFormat format = arv_buffer_get_image_pixel_format(buffer);
    const auto mono = monoFormat(format);
    if (!mono) {
      arv_stream_push_buffer(stream, buffer);
      throw DeviceError(who() + ": pixel format 0x" + [&] {
        std::ostringstream h;
        h << std::hex << format;
        return h.str();
      }() + " is not supported; choose Mono8, Mono10, Mono12, Mono14 or Mono16 (unpacked)");
    }
    const int w = arv_buffer_get_image_width(buffer), h = arv_buffer_get_image_height(buffer);
    size_t size = 0;
    const void* data = arv_buffer_get_image_data(buffer, &size);
    gint x_padding = 0, y_padding = 0;
    arv_buffer_get_image_padding(buffer, &x_padding, &y_padding);
    const size_t bytes_per_pixel = mono->cv_type == CV_8U ? 1 : 2;
    const size_t stride = static_cast<size_t>(w) * bytes_per_pixel + x_padding;
    if (size < stride * (h - 1) + w * bytes_per_pixel) {
      arv_stream_push_buffer(stream, buffer);
      throw DeviceError(who() + ": frame of " + std::to_string(size) + " bytes is too small for " +
                        std::to_string(w) + "x" + std::to_string(h));
    }
    Frame frame;
    frame.image = cv::Mat(h, w, mono->cv_type, const_cast<void*>(data), stride).clone();
    frame.bit_depth = mono->bit_depth;
    // The host received the frame at its system (wall clock) timestamp: map that to the
    // steady clock the rest of Stria uses.
    const double age_s = (static_cast<double>(g_get_real_time()) * 1e3 -
                          static_cast<double>(arv_buffer_get_system_timestamp(buffer))) /
                         1e9;
    frame.timestamp_s = hostSeconds() - std::max(0.0, age_s);
    frame.device_timestamp_ns = arv_buffer_get_timestamp(buffer);
    frame.id = ++frames;
    // Read once per stream, not per frame: each read is a network round trip.
    frame.pixel_format = stream_format;
    frame.exposure_us = stream_exposure_us;
    frame.gain_db = stream_gain;
    return frame;
  }
};

AravisCamera::AravisCamera(const std::string& device, AravisOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->device = device;
  impl_->options = std::move(options);
  try {
    impl_->open();
  } catch (...) {
    impl_->close();
    throw;
  }
}

AravisCamera::~AravisCamera() { impl_->close(); }

std::string AravisCamera::description() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->name;
}

cv::Size AravisCamera::size() const {
  const cv::Rect r = roi();
  return r.size();
}

int AravisCamera::bitDepth() const {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  if (!impl_->camera) return 8;
  const auto mono = monoFormat(arv_camera_get_pixel_format(impl_->camera, nullptr));
  return mono ? mono->bit_depth : 8;
}

double AravisCamera::exposureUs() const {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  GError* error = nullptr;
  const double us = arv_camera_get_exposure_time(impl_->camera, &error);
  if (error) impl_->fail("cannot read the exposure time", error);
  return us;
}

std::pair<double, double> AravisCamera::exposureRangeUs() const {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  GError* error = nullptr;
  double lo = 0, hi = 0;
  arv_camera_get_exposure_time_bounds(impl_->camera, &lo, &hi, &error);
  if (error) impl_->fail("cannot read the exposure range", error);
  return {lo, hi};
}

void AravisCamera::setExposureUs(double us) {
  const auto [lo, hi] = exposureRangeUs();
  if (!(us >= lo && us <= hi)) {
    std::ostringstream m;
    m << description() << ": exposure " << us << " us is outside [" << lo << ", " << hi << "] us";
    throw DeviceError(m.str());
  }
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  GError* error = nullptr;
  arv_camera_set_exposure_time(impl_->camera, us, &error);
  if (error) impl_->fail("cannot set the exposure time", error);
  impl_->exposure_us = us;
  impl_->stream_exposure_us = arv_camera_get_exposure_time(impl_->camera, nullptr);
}

double AravisCamera::gainDb() const {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  GError* error = nullptr;
  const double g = arv_camera_get_gain(impl_->camera, &error);
  if (error) impl_->fail("cannot read the gain", error);
  return g;
}

void AravisCamera::setGainDb(double db) {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  GError* error = nullptr;
  double lo = 0, hi = 0;
  arv_camera_get_gain_bounds(impl_->camera, &lo, &hi, &error);
  if (error) impl_->fail("cannot read the gain range", error);
  if (!(db >= lo && db <= hi)) {
    std::ostringstream m;
    m << impl_->who() << ": gain " << db << " is outside [" << lo << ", " << hi << "]";
    throw DeviceError(m.str());
  }
  arv_camera_set_gain(impl_->camera, db, &error);
  if (error) impl_->fail("cannot set the gain", error);
  impl_->gain = db;
  impl_->stream_gain = arv_camera_get_gain(impl_->camera, nullptr);
}

Frame AravisCamera::grab(int timeout_ms) {
  std::lock_guard lock(impl_->mutex);
  Impl& s = *impl_;
  std::string first_failure;
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (s.camera && !s.control_lost) {
      if (auto frame = s.tryGrab(timeout_ms)) return std::move(*frame);
      if (s.answers())
        throw DeviceError(s.who() + ": no frame within " + std::to_string(timeout_ms) +
                          " ms (trigger " + (s.software_trigger ? "software" : "free run") + ")");
    }
    if (!s.options.reconnect || attempt == 1) break;
    first_failure = "lost (no reply on its control channel)";
    try {
      s.reconnect();
    } catch (const DeviceError& e) {
      s.close();
      throw DeviceError(s.who() + ": lost, and reconnecting failed: " + e.what());
    }
  }
  throw DeviceError(s.who() + ": " + (first_failure.empty() ? "lost" : first_failure) +
                    "; no frame within " + std::to_string(timeout_ms) + " ms");
}

std::string AravisCamera::pixelFormat() const {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  const char* f = arv_camera_get_pixel_format_as_string(impl_->camera, nullptr);
  return f ? f : "";
}

void AravisCamera::setPixelFormat(const std::string& format) {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  Impl& s = *impl_;
  s.withStreamStopped([&] {
    GError* error = nullptr;
    arv_camera_set_pixel_format_from_string(s.camera, format.c_str(), &error);
    if (error) s.fail("cannot set pixel format " + format, error);
    if (!monoFormat(arv_camera_get_pixel_format(s.camera, nullptr)))
      throw DeviceError(s.who() + ": pixel format " + format +
                        " is not supported; choose Mono8, Mono10, Mono12, Mono14 or Mono16");
  });
  s.options.pixel_format = format;
}

cv::Rect AravisCamera::roi() const {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  gint x = 0, y = 0, w = 0, h = 0;
  GError* error = nullptr;
  arv_camera_get_region(impl_->camera, &x, &y, &w, &h, &error);
  if (error) impl_->fail("cannot read the region of interest", error);
  return {x, y, w, h};
}

void AravisCamera::setRoi(const cv::Rect& r) {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  Impl& s = *impl_;
  s.withStreamStopped([&] {
    GError* error = nullptr;
    arv_camera_set_region(s.camera, r.x, r.y, r.width, r.height, &error);
    if (error) s.fail("cannot set the region of interest", error);
  });
  s.roi = r;
}

TriggerMode AravisCamera::triggerMode() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->software_trigger ? TriggerMode::Software : TriggerMode::FreeRun;
}

void AravisCamera::setTriggerMode(TriggerMode mode) {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  Impl& s = *impl_;
  s.options.trigger = mode;
  s.withStreamStopped([&] { s.applyTrigger(); });
  if (mode == TriggerMode::Software && !s.software_trigger)
    throw DeviceError(s.who() + ": has no software trigger; it runs free");
}

void AravisCamera::setFeature(const std::string& name, const std::string& value) {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  impl_->setFeatureNow(name, value);
  // Any feature may change what frames report (ExposureTime, Gain, ...).
  impl_->stream_exposure_us = arv_camera_get_exposure_time(impl_->camera, nullptr);
  impl_->stream_gain = arv_camera_get_gain(impl_->camera, nullptr);
  impl_->features.emplace_back(name, value);
}

std::string AravisCamera::feature(const std::string& name) const {
  std::lock_guard lock(impl_->mutex);
  impl_->ensureOpen();
  return impl_->featureNow(name);
}

AravisCamera::Statistics AravisCamera::statistics() const {
  std::lock_guard lock(impl_->mutex);
  Statistics s = impl_->past;
  if (impl_->stream) {
    guint64 completed = 0, failures = 0, underruns = 0;
    arv_stream_get_statistics(impl_->stream, &completed, &failures, &underruns);
    s.completed += completed;
    s.failures += failures;
    s.underruns += underruns;
  }
  return s;
}

uint64_t AravisCamera::droppedFrames() const {
  const Statistics s = statistics();
  return s.failures + s.underruns;
}

void AravisCamera::reconnect() {
  std::lock_guard lock(impl_->mutex);
  impl_->reconnect();
}

}  // namespace stria::devices
