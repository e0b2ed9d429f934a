// `stria camera list`, `stria camera grab` and `stria bench acquisition`: real cameras from the
// command line, through the same backends and core/ops operations as the workbench.
#include <cmath>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "core/devices/camera_factory.h"
#include "core/ops/camera_acquire.h"

namespace stria::cli {
namespace {

devices::TriggerMode triggerOption(Args& args, devices::TriggerMode fallback) {
  const auto t = args.value("--trigger");
  if (!t) return fallback;
  if (*t == "software") return devices::TriggerMode::Software;
  if (*t == "free-run") return devices::TriggerMode::FreeRun;
  throw UsageError(args.command() + ": --trigger must be software or free-run");
}

}  // namespace

int runCameraList(Args& args) {
  const bool json = args.flag("--json");
  args.finish();
  const auto cameras = devices::listCameras();
  if (json) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& c : cameras)
      list.push_back({{"id", c.id},
                      {"backend", c.backend},
                      {"vendor", c.vendor},
                      {"model", c.model},
                      {"serial", c.serial},
                      {"address", c.address},
                      {"protocol", c.protocol}});
    printJson({{"cameras", list}, {"count", cameras.size()}});
    return 0;
  }
  if (cameras.empty()) {
    std::printf(
        "no camera found (GigE Vision: same subnet and no firewall on UDP 3956; USB3 Vision: "
        "udev rules; V4L2: /dev/video*)\n");
    return 0;
  }
  std::printf("%-32s %-8s %-12s %-16s %-12s %s\n", "id", "backend", "vendor", "model", "serial",
              "address");
  for (const auto& c : cameras)
    std::printf("%-32s %-8s %-12s %-16s %-12s %s\n", c.id.c_str(), c.backend.c_str(),
                c.vendor.c_str(), c.model.c_str(), c.serial.c_str(), c.address.c_str());
  return 0;
}

int runCameraGrab(Args& args) {
  const std::string device = args.required("--device");
  const long long count = args.integer("--count", 10);
  const std::string out = args.required("--out");
  const double exposure = args.number("--exposure-us", std::nan(""));
  const double gain = args.number("--gain-db", std::nan(""));
  const auto format = args.value("--pixel-format");
  devices::CameraOpenOptions open;
  open.aravis.trigger = triggerOption(args, devices::TriggerMode::FreeRun);
  if (format) open.aravis.pixel_format = *format;
  open.aravis.packet_size = static_cast<int>(args.integer("--packet-size", 0));
  const bool json = args.flag("--json");
  args.finish();
  if (count < 1 || count > 10'000'000) throw UsageError("camera grab: --count must be 1..10000000");
  auto camera = devices::openCamera(device, open);
  if (!std::isnan(exposure)) camera->setExposureUs(exposure);
  if (!std::isnan(gain)) camera->setGainDb(gain);
  const ops::GrabResult r =
      ops::grabToFolder(*camera, static_cast<int>(count), out, terminalProgress(json));
  if (json) {
    printJson({{"frames", r.frames},
               {"dropped", r.dropped},
               {"fps", r.fps},
               {"width", r.width},
               {"height", r.height},
               {"pixel_format", r.pixel_format},
               {"seconds", r.seconds},
               {"device", camera->description()},
               {"out", out}});
    return 0;
  }
  std::printf("%d frames (%dx%d %s) from %s in %.2f s: %.1f frames/s, %llu dropped\n", r.frames,
              r.width, r.height, r.pixel_format.c_str(), camera->description().c_str(), r.seconds,
              r.fps, static_cast<unsigned long long>(r.dropped));
  std::printf("written to %s (frame_NNNN.png, frames.yaml)\n", out.c_str());
  return 0;
}

int runBenchAcquisition(Args& args) {
  ops::AcquisitionBenchOptions o;
  o.device = args.required("--device");
  o.width = static_cast<int>(args.integer("--width", o.width));
  o.height = static_cast<int>(args.integer("--height", o.height));
  o.frame_rate_hz = args.number("--frame-rate", o.frame_rate_hz);
  o.seconds = args.number("--seconds", o.seconds);
  o.rounds = static_cast<int>(args.integer("--rounds", o.rounds));
  if (args.flag("--no-reference")) o.reference_program.clear();
  const bool json = args.flag("--json");
  args.finish();
  if (o.seconds <= 0 || o.frame_rate_hz <= 0 || o.rounds < 1)
    throw UsageError("bench acquisition: --seconds, --frame-rate and --rounds must be > 0");
  const ops::AcquisitionBenchResult r = ops::measureAcquisition(o);
  if (json) {
    printJson({{"fps", r.fps},
               {"reference_fps", r.reference_fps},
               {"fps_samples", r.fps_samples},
               {"reference_fps_samples", r.reference_fps_samples},
               {"rounds", o.rounds},
               {"ratio", r.ratio},
               {"requested_fps", r.requested_fps},
               {"frames", r.frames},
               {"dropped", r.dropped},
               {"stripe_points_per_frame", r.stripe_points_per_frame},
               {"width", r.width},
               {"height", r.height},
               {"reference_command", r.reference_command}});
    return 0;
  }
  std::printf("camera %s, %dx%d, %.0f frames/s asked\n", o.device.c_str(), r.width, r.height,
              r.requested_fps);
  auto samples = [](const std::vector<double>& v) {
    std::string t;
    for (double x : v) t += (t.empty() ? "" : ", ") + std::to_string(static_cast<int>(x + 0.5));
    return t;
  };
  std::printf(
      "  Stria acquisition + stripe extraction: %8.1f frames/s median of [%s] (%d frames, "
      "%llu dropped)\n",
      r.fps, samples(r.fps_samples).c_str(), r.frames, static_cast<unsigned long long>(r.dropped));
  if (!r.reference_command.empty())
    std::printf("  %s\n  %38s %8.1f frames/s median of [%s]  -> ratio %.2f\n",
                r.reference_command.c_str(), "", r.reference_fps,
                samples(r.reference_fps_samples).c_str(), r.ratio);
  return 0;
}

}  // namespace stria::cli
