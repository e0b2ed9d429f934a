#pragma once
// Long work off the GUI thread: a Task runs one function on its own thread with a Progress that
// reports to the GUI and asks the work to stop when the user cancels. Signals arrive in the
// GUI thread; the window never freezes. One Task runs one job; create another for the next.
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <thread>

#include "core/geometry/progress.h"

namespace stria::gui {

class Task : public QObject {
  Q_OBJECT
 public:
  using Work = std::function<void(const Progress& progress)>;
  explicit Task(QObject* parent = nullptr);
  ~Task() override;  // cancels and waits for the work to end

  // Starts `work` on a worker thread. Exceptions end it: stria::Cancelled as cancelled, others
  // as failed with their message.
  void start(Work work);
  void cancel() { cancel_requested_ = true; }
  bool running() const { return running_; }
  // Runs the event loop until the task ends (tests, the screenshot tour); false on timeout.
  bool wait(int timeout_ms);

 signals:
  void progressed(double fraction, const QString& what);
  // ok: finished normally. Otherwise `error` says why (cancelled: "cancelled by the user").
  void finished(bool ok, bool cancelled, const QString& error);

 private:
  std::thread thread_;
  std::atomic<bool> cancel_requested_{false};
  std::atomic<bool> running_{false};
};

}  // namespace stria::gui
