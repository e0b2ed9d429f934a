#pragma once
// One robot move at a time for the hand-eye wizard: starts an asynchronous joint move and polls
// the robot with a QTimer (never blocking the GUI thread) until it stands still at the target,
// then waits a settling time so the image and the reported pose belong together.
#include <Eigen/Core>
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include "core/devices/robot.h"

namespace stria::gui {

class HandEyeRobotMover : public QObject {
  Q_OBJECT
 public:
  explicit HandEyeRobotMover(QObject* parent = nullptr);
  void setSettleMs(int ms) { settle_ms_ = ms; }
  void setTimeoutS(double s) { timeout_s_ = s; }

  // Starts the move; false with `error` set when the robot refuses it (nothing moves then).
  bool moveJoints(devices::Robot* robot, const Eigen::VectorXd& q, double speed_deg_s,
                  QString* error);
  // Stops the robot (when a move of ours is under way) and the polling; emits nothing.
  void stop();
  bool busy() const { return robot_ != nullptr; }

 signals:
  void arrived();  // standing still at the target for the settling time
  void failed(const QString& error);

 private:
  void poll();
  void fail(const QString& error);

  QTimer timer_;
  QElapsedTimer since_start_, still_for_;
  devices::Robot* robot_ = nullptr;
  Eigen::VectorXd target_, last_joints_;
  bool still_ = false;
  int settle_ms_ = 300;
  double timeout_s_ = 120;
};

}  // namespace stria::gui
