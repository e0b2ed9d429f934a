#include "app/gui/live_feed.h"

#include <QMetaObject>
#include <QPointer>
#include <chrono>

namespace stria::gui {

LiveFeed::LiveFeed(QObject* parent) : QObject(parent) {}
LiveFeed::~LiveFeed() { stop(); }

void LiveFeed::start(devices::Camera* camera, double max_fps) {
  stop();
  if (!camera) return;
  running_ = true;
  QPointer<LiveFeed> self(this);
  thread_ = std::thread([this, self, camera, max_fps] {
    using clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration<double>(1.0 / max_fps);
    auto last = clock::now();
    while (running_) {
      const auto begin = clock::now();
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
              emit self->frameReady();
            },
            Qt::QueuedConnection);
      const auto spent = clock::now() - begin;
      if (spent < period) std::this_thread::sleep_for(period - spent);
    }
  });
}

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
