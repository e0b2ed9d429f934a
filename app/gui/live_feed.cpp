#include "app/gui/live_feed.h"

#include <QMetaObject>
#include <QPointer>
#include <QSettings>
#include <algorithm>
#include <chrono>
#include <cstdlib>

namespace stria::gui {

LiveFeed::LiveFeed(QObject* parent) : QObject(parent) {}
LiveFeed::~LiveFeed() { stop(); }

void LiveFeed::start(devices::Camera* camera, double max_fps) {
  stop();
  if (!camera) return;
  running_ = true;
  setMaxFps(max_fps);
  fps_ = 0;
  shown_fps_ = 0;
  last_shown_s_ = -1;
  QPointer<LiveFeed> self(this);
  thread_ = std::thread([this, self, camera] {
    using clock = std::chrono::steady_clock;
    auto last = clock::now();
    while (running_) {
      const auto begin = clock::now();
      const auto period = std::chrono::duration<double>(1.0 / max_fps_);
      devices::Frame frame;
      try {
        frame = camera->grab(2000);
      } catch (const std::exception& e) {
        const QString error = QString::fromStdString(e.what());
        QMetaObject::invokeMethod(
            this,
            [self, error] {
              if (self) emit self->failed(error);
            },
            Qt::QueuedConnection);
        running_ = false;
        break;
      }
      const auto now = clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      if (dt > 0) fps_ = fps_ == 0 ? 1.0 / dt : 0.8 * fps_ + 0.2 / dt;
      {
        std::lock_guard lock(mutex_);
        latest_ = std::move(frame);
      }
      if (delivered_.exchange(false))
        QMetaObject::invokeMethod(
            this,
            [self] {
              if (!self) return;
              self->delivered_ = true;
              const double t =
                  std::chrono::duration<double>(clock::now().time_since_epoch()).count();
              if (self->last_shown_s_ >= 0 && t > self->last_shown_s_) {
                const double rate = 1.0 / (t - self->last_shown_s_);
                self->shown_fps_ =
                    self->shown_fps_ == 0 ? rate : 0.8 * self->shown_fps_ + 0.2 * rate;
              }
              self->last_shown_s_ = t;
              emit self->frameReady();
            },
            Qt::QueuedConnection);
      const auto spent = clock::now() - begin;
      if (spent < period) std::this_thread::sleep_for(period - spent);
    }
  });
}

void LiveFeed::setMaxFps(double max_fps) { max_fps_ = std::clamp(max_fps, 1.0, 200.0); }

double LiveFeed::configuredMaxFps() {
  if (const char* env = std::getenv("STRIA_LIVE_FPS")) {
    const double v = std::atof(env);
    if (v > 0) return std::clamp(v, 1.0, 200.0);
  }
  return std::clamp(QSettings().value("view/live_fps", 30.0).toDouble(), 1.0, 200.0);
}

void LiveFeed::rememberMaxFps(double max_fps) { QSettings().setValue("view/live_fps", max_fps); }

void LiveFeed::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
  delivered_ = true;
}

devices::Frame LiveFeed::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

}  // namespace stria::gui
