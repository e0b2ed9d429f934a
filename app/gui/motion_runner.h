#pragma once
// The GUI's handle on the one motion executor (core/ops/motion.h): sends a command on the GUI
// thread (a refusal is immediate and nothing moves), then waits for the arm to arrive and
// settle on a worker thread, never blocking the window. STOP cancels at once. Every robot
// motion of the workbench (robot panel, jog, teach, the wizards' pose plans) goes through one.
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <thread>

#include "core/ops/motion.h"

namespace stria::gui {

class MotionRunner : public QObject {
  Q_OBJECT
 public:
  explicit MotionRunner(QObject* parent = nullptr);
  ~MotionRunner() override;  // cancels a running motion (which stops the robot) and waits

  const ops::MotionOptions& options() const { return options_; }

  // Sends `command` to `robot`; false with `error` set when no robot is given, one is running,
  // or the robot refuses (nothing moved then). Then arrived() or failed() follows.
  bool start(devices::Robot* robot, const ops::MotionCommand& command, QString* error = nullptr);
  // Stops the robot now and ends the wait; emits nothing for that motion.
  void stop();
  bool busy() const { return robot_ != nullptr; }
  const ops::MotionResult& lastResult() const { return last_; }
  // Runs the event loop until no motion is running (tests, the screenshot tour).
  bool wait(int timeout_ms);

 signals:
  void arrived();  // standing still at the target, within the arrival tolerance
  void failed(const QString& error);

 private:
  void finished(const ops::MotionResult& result, uint64_t generation);
  void join();

  ops::MotionOptions options_;
  devices::Robot* robot_ = nullptr;
  std::thread worker_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  uint64_t generation_ = 0;
  ops::MotionResult last_;
};

}  // namespace stria::gui
