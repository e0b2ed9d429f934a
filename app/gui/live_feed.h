#pragma once
// Continuous acquisition for the live view: grabs frames from the camera on a worker thread and
// hands the newest to the GUI. Frames the GUI has not yet taken are replaced, never queued, so a
// slow consumer sees fresh images instead of a growing backlog.
#include <QObject>
#include <atomic>
#include <mutex>
#include <thread>

#include "core/devices/camera.h"

namespace stria::gui {

class LiveFeed : public QObject {
  Q_OBJECT
 public:
  explicit LiveFeed(QObject* parent = nullptr);
  ~LiveFeed() override;
  void start(devices::Camera* camera, double max_fps = 10);
  void stop();
  bool running() const { return running_; }
  double fps() const { return fps_; }
  // The newest frame (empty image before the first).
  devices::Frame latest() const;

 signals:
  void frameReady();  // latest() has a new frame
  void failed(const QString& error);

 private:
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> delivered_{true};
  std::atomic<double> fps_{0};
  mutable std::mutex mutex_;
  devices::Frame latest_;
};

}  // namespace stria::gui
