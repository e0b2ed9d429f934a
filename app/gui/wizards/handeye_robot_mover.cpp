#include "app/gui/wizards/handeye_robot_mover.h"

#include <cmath>

namespace stria::gui {
namespace {
constexpr double kArrivedRad = 0.5 * M_PI / 180;  // joints this close to the target count as there
constexpr double kStillRad = 1e-6;                // and must not change while settling
}  // namespace

HandEyeRobotMover::HandEyeRobotMover(QObject* parent) : QObject(parent) {
  timer_.setInterval(50);
  connect(&timer_, &QTimer::timeout, this, &HandEyeRobotMover::poll);
}

bool HandEyeRobotMover::moveJoints(devices::Robot* robot, const Eigen::VectorXd& q,
                                   double speed_deg_s, QString* error) {
  stop();
  if (!robot) {
    if (error) *error = tr("No robot connected.");
    return false;
  }
  try {
    robot->moveJoints(q, speed_deg_s);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  robot_ = robot;
  target_ = q;
  still_ = false;
  since_start_.start();
  timer_.start();
  return true;
}

void HandEyeRobotMover::stop() {
  timer_.stop();
  if (robot_) robot_->stop();
  robot_ = nullptr;
}

void HandEyeRobotMover::fail(const QString& error) {
  timer_.stop();
  robot_ = nullptr;
  emit failed(error);
}

void HandEyeRobotMover::poll() {
  if (!robot_) return;
  devices::RobotStatus st;
  try {
    st = robot_->status();
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  if (!st.connected) return fail(tr("The robot is disconnected."));
  if (st.moving) {
    still_ = false;
    if (since_start_.elapsed() > timeout_s_ * 1000) {
      robot_->stop();
      return fail(tr("The robot did not reach the pose within %1 s; stopped.").arg(timeout_s_));
    }
    return;
  }
  if (st.joints.size() != target_.size()) return fail(tr("The robot reports a wrong joint count."));
  const double off = (st.joints - target_).cwiseAbs().maxCoeff();
  if (off > kArrivedRad)
    return fail(tr("The robot stopped %1 deg away from the planned pose (%2).")
                    .arg(off * 180 / M_PI, 0, 'f', 2)
                    .arg(QString::fromStdString(st.error.empty() ? st.mode : st.error)));
  if (!still_ || (st.joints - last_joints_).cwiseAbs().maxCoeff() > kStillRad) {
    still_ = true;
    last_joints_ = st.joints;
    still_for_.start();
    return;
  }
  if (still_for_.elapsed() >= settle_ms_) {
    timer_.stop();
    robot_ = nullptr;
    emit arrived();
  }
}

}  // namespace stria::gui
