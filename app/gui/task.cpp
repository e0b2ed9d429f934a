#include "app/gui/task.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QMetaObject>
#include <QPointer>
#include <QThread>

namespace stria::gui {

Task::Task(QObject* parent) : QObject(parent) {}

Task::~Task() {
  cancel_requested_ = true;
  if (thread_.joinable()) thread_.join();
}

void Task::start(Work work) {
  if (running_) return;
  if (thread_.joinable()) thread_.join();
  cancel_requested_ = false;
  running_ = true;
  QPointer<Task> self(this);
  thread_ = std::thread([this, self, work = std::move(work)] {
    bool ok = false, cancelled = false;
    QString error;
    // Progress reports are throttled to ~30 per second: enough for a bar, cheap for the GUI.
    auto last = std::make_shared<QElapsedTimer>();
    last->start();
    const Progress progress = [this, self, last](double f, std::string_view what) {
      if (last->elapsed() > 30 || f >= 1.0) {
        last->restart();
        const QString text = QString::fromUtf8(what.data(), static_cast<int>(what.size()));
        QMetaObject::invokeMethod(
            this,
            [self, f, text] {
              if (self) emit self->progressed(f, text);
            },
            Qt::QueuedConnection);
      }
      return !cancel_requested_.load();
    };
    try {
      work(progress);
      ok = true;
    } catch (const Cancelled& e) {
      cancelled = true;
      error = QString::fromStdString(e.what());
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(
        this,
        [self, ok, cancelled, error] {
          if (!self) return;
          self->running_ = false;
          emit self->finished(ok, cancelled, error);
        },
        Qt::QueuedConnection);
  });
}

bool Task::wait(int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  while (running_) {
    if (timer.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(2);
  }
  QCoreApplication::processEvents();
  return true;
}

}  // namespace stria::gui
