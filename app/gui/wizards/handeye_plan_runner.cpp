#include "app/gui/wizards/handeye_plan_runner.h"

#include <QTimer>
#include <algorithm>

namespace stria::gui {
namespace {
constexpr int kMaxFailuresInRow = 3;
}

HandEyePlanRunner::HandEyePlanRunner(QObject* parent) : QObject(parent) {
  connect(&mover_, &MotionRunner::arrived, this, &HandEyePlanRunner::onArrived);
  connect(&mover_, &MotionRunner::failed, this, &HandEyePlanRunner::onMoveFailed);
}

QString HandEyePlanRunner::generate(const ops::HandEyePlanInput& input,
                                    const ops::HandEyePlanOptions& options) {
  const ops::HandEyePlan plan = ops::planHandEyePoses(input, options);
  input_ = input;
  options_ = options;
  rows_.clear();
  for (const auto& p : plan.poses) rows_.push_back({p, Status::Planned, {}});
  deferred_ = plan.deferred;
  current_ = -1;
  QString note =
      tr("%n pose(s) planned around the robot's current pose", "", static_cast<int>(rows_.size()));
  if (plan.unreachable + plan.out_of_view + plan.keep_out > 0)
    note += tr(" (refused while planning: %1 unreachable, %2 with the board out of view, %3 "
               "entering a keep-out volume)")
                .arg(plan.unreachable)
                .arg(plan.out_of_view)
                .arg(plan.keep_out);
  note += ".";
  if (deferred_ > 0)
    note += " " + tr("Where the board sits on the flange is not known yet, so the plan starts "
                     "with small probing turns; the other %n pose(s) are planned from those "
                     "captures when they are done.",
                     "", deferred_);
  emit changed();
  return note;
}

bool HandEyePlanRunner::hasPending() const {
  return deferred_ > 0 || std::any_of(rows_.begin(), rows_.end(),
                                      [](const Row& r) { return r.status == Status::Planned; });
}

bool HandEyePlanRunner::fromPlan(const QString& capture_name) const {
  return std::any_of(rows_.begin(), rows_.end(),
                     [&](const Row& r) { return r.note.startsWith(capture_name); });
}

bool HandEyePlanRunner::start(devices::Robot* robot) {
  if (running_ || !robot || !hasPending()) return false;
  robot_ = robot;
  running_ = true;
  failures_in_row_ = 0;
  next();
  return true;
}

bool HandEyePlanRunner::moveOnce(devices::Robot* robot, const Eigen::VectorXd& q, QString* error) {
  if (running_ || mover_.busy()) return false;
  if (!mover_.start(
          robot, ops::MotionCommand::toJoints(q, robot ? robot->speedLimits().max_joint_deg_s : 0),
          error))
    return false;
  single_move_ = true;
  emit changed();
  return true;
}

void HandEyePlanRunner::next() {
  if (!running_) return;
  auto pending = [this] {
    return std::find_if(rows_.begin(), rows_.end(),
                        [](const Row& r) { return r.status == Status::Planned; });
  };
  auto row = pending();
  if (row == rows_.end() && deferred_ > 0) {
    if (hooks_.analysis_busy && hooks_.analysis_busy()) {  // the rest needs the probes' poses
      waiting_for_analysis_ = true;
      emit status(tr("Measuring the board in the probe captures..."), false);
      return;
    }
    if (!planRest()) return;
    row = pending();
  }
  if (row == rows_.end()) {
    const auto captured = std::count_if(rows_.begin(), rows_.end(),
                                        [](const Row& r) { return r.status == Status::Captured; });
    finish(tr("Plan done: %1 of %2 poses captured.").arg(captured).arg(rows_.size()));
    return;
  }
  current_ = static_cast<int>(row - rows_.begin());
  QString error;
  if (!mover_.start(
          robot_,
          ops::MotionCommand::toJoints(row->pose.joints, robot_->speedLimits().max_joint_deg_s),
          &error)) {
    onMoveFailed(error);
    return;
  }
  row->status = Status::Moving;
  emit status(tr("Moving to pose %1 of %2...").arg(current_ + 1).arg(rows_.size() + deferred_),
              false);
  emit changed();
}

bool HandEyePlanRunner::planRest() {
  QString why;
  const std::optional<ops::HandEyeEstimate> estimate =
      hooks_.estimate ? hooks_.estimate(&why) : std::nullopt;
  if (!estimate) {
    finish(tr("Cannot plan the remaining %1 poses: %2").arg(deferred_).arg(why));
    return false;
  }
  input_.estimate = estimate;
  ops::HandEyePlanOptions options = options_;
  options.poses = std::max(3, deferred_);
  ops::HandEyePlan rest;
  try {
    rest = ops::planHandEyePoses(input_, options);
  } catch (const std::exception& e) {
    finish(tr("Cannot plan the remaining poses: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  const int add = std::min(deferred_, static_cast<int>(rest.poses.size()));
  for (int i = 0; i < add; ++i) rows_.push_back({rest.poses[i], Status::Planned, {}});
  deferred_ = 0;
  emit noteChanged(tr("%1 poses planned from the probes' estimate of the board on the flange "
                      "(refused: %2 unreachable, %3 with the board out of view, %4 entering a "
                      "keep-out volume).")
                       .arg(add)
                       .arg(rest.unreachable)
                       .arg(rest.out_of_view)
                       .arg(rest.keep_out));
  emit changed();
  if (add == 0) {
    finish(tr("No further pose keeps the board in view and is reachable from here."));
    return false;
  }
  return true;
}

void HandEyePlanRunner::finish(const QString& message) {
  running_ = false;
  waiting_for_analysis_ = false;
  current_ = -1;
  emit changed();
  emit finished(message);
}

void HandEyePlanRunner::failCurrent(const QString& error) {
  if (current_ >= 0) {
    rows_[current_].status = Status::Failed;
    rows_[current_].note = error;
  }
  emit changed();
  if (++failures_in_row_ >= kMaxFailuresInRow) {
    finish(tr("Stopped after three failed poses in a row: %1").arg(error));
    return;
  }
  QTimer::singleShot(0, this, &HandEyePlanRunner::next);
}

void HandEyePlanRunner::onArrived() {
  if (single_move_) {
    single_move_ = false;
    emit changed();
    emit moveArrived();
  } else if (running_) {
    emit captureRequested();
  }
}

void HandEyePlanRunner::onMoveFailed(const QString& error) {
  if (single_move_ || !running_) {
    single_move_ = false;
    emit changed();
    emit moveFailed(error);
    return;
  }
  failCurrent(error);
}

void HandEyePlanRunner::captureTaken(const QString& name) {
  if (!running_ || current_ < 0) return;
  rows_[current_].status = Status::Captured;
  rows_[current_].note = name;
  failures_in_row_ = 0;
  emit changed();
  QTimer::singleShot(0, this, &HandEyePlanRunner::next);
}

void HandEyePlanRunner::captureFailed(const QString& error) {
  if (running_ && current_ >= 0) failCurrent(error);
}

void HandEyePlanRunner::markFailed(const QString& capture_name, const QString& why) {
  for (auto& row : rows_)
    if (row.status == Status::Captured && row.note == capture_name) {
      row.status = Status::Failed;
      row.note = capture_name + ": " + why;
    }
  emit changed();
}

void HandEyePlanRunner::analysisIdle() {
  if (!waiting_for_analysis_) return;
  waiting_for_analysis_ = false;
  next();
}

void HandEyePlanRunner::stop() {
  const bool was_active = running_ || mover_.busy();
  mover_.stop();
  single_move_ = false;
  if (current_ >= 0 && rows_[current_].status == Status::Moving)
    rows_[current_].status = Status::Planned;
  if (running_)
    finish(tr("Stopped."));
  else if (was_active)
    emit status(tr("Stopped."), false);
  emit changed();
}

}  // namespace stria::gui
