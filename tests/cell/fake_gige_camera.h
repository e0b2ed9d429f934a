#pragma once
// Aravis's own GigE Vision simulator (arv-fake-gv-camera-0.8 -i lo), started and stopped by the
// test by its PID: a real camera on the wire as far as Stria's Aravis backend can tell.
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "core/devices/aravis_camera.h"
#include "support/child_process.h"

namespace stria::test {

inline constexpr const char* kFakeCameraId = "Aravis-Fake-GV01";

class FakeGigeCamera {
 public:
  explicit FakeGigeCamera(const std::filesystem::path& log) : log_(log) { start(); }
  void start() {
    process_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"arv-fake-gv-camera-0.8", "-i", "lo"}, log_);
    // Up when discovery finds it.
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < end) {
      for (const auto& c : devices::listAravisCameras())
        if (c.id == std::string("aravis:") + kFakeCameraId) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    throw std::runtime_error("arv-fake-gv-camera-0.8 did not appear: " + process_->output());
  }
  void stop() {
    if (process_) process_->stop();
    process_.reset();
  }
  bool running() { return process_ && process_->running(); }

 private:
  std::filesystem::path log_;
  std::unique_ptr<ChildProcess> process_;
};

}  // namespace stria::test
