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
  // The grab rate cap, changed while running too.
  void setMaxFps(double max_fps);
  double maxFps() const { return max_fps_; }
  // Frames grabbed per second, and frames handed to the GUI per second (the live view shows the
  // second: a frame replaced before the GUI took it was never seen).
  double fps() const { return fps_; }
  double shownFps() const { return shown_fps_; }
  // The rate the workbench asks for: STRIA_LIVE_FPS from the environment (tests keep it low on
  // small machines), else the remembered choice (QSettings view/live_fps), else 30.
  static double configuredMaxFps();
  static void rememberMaxFps(double max_fps);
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
  std::atomic<double> max_fps_{10};
  double shown_fps_ = 0;  // GUI thread only
  double last_shown_s_ = -1;
  mutable std::mutex mutex_;
  devices::Frame latest_;
};

}  // namespace stria::gui
