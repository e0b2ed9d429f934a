#include "app/gui/wizards/camera_plan_runner.h"

#include "core/ops/coverage.h"

namespace stria::gui {
namespace {
constexpr double kProbeSpeedMmS = 50;
constexpr double kJointSpeedDegS = 30;
}  // namespace

CameraPlanRunner::CameraPlanRunner(QObject* parent) : QObject(parent) {
  timer_.setInterval(100);
  connect(&timer_, &QTimer::timeout, this, &CameraPlanRunner::poll);
  connect(&motion_, &MotionRunner::arrived, this, &CameraPlanRunner::onArrived);
  connect(&motion_, &MotionRunner::failed, this, &CameraPlanRunner::onMoveFailed);
}

void CameraPlanRunner::setBoard(const BoardSpec& board, cv::Size image_size) {
  if (board != board_ || image_size != image_size_) {
    model_.reset();
    plan_.clear();
  }
  board_ = board;
  image_size_ = image_size;
}

void CameraPlanRunner::moveJoints(const Eigen::VectorXd& joints, double speed_deg_s) {
  if (busy() || !robot_) return;
  mode_ = Mode::Moving;
  startMove(ops::MotionCommand::toJoints(joints, speed_deg_s), tr("Moving the robot"));
}

void CameraPlanRunner::generate(const ops::ViewPlanOptions& options) {
  if (busy()) return;
  if (!robot_) return fail(tr("No robot connected: a view plan needs one."));
  try {  // before the probes move anything
    requireKeepOutDeclared(robot_->workspace().keep_out, "robot view plan");
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  options_ = options;
  const devices::RobotStatus st = robot_->status();
  probe_start_ = st.T_base_flange;
  probe_start_joints_ = st.joints;
  probe_poses_ = ops::probePoses(probe_start_, probe_moves_);
  probe_corners_.clear();
  start_corners_.clear();
  model_.reset();
  plan_.clear();
  mode_ = Mode::Probing;
  probe_ = -1;
  // The start pose first: wait for a settled detection where the robot is now.
  step_ = Step::Settling;
  settle_clock_.start();
  stop_frame_id_ = last_frame_id_;
  previous_.clear();
  timer_.start();
  emit statusChanged(tr("Probing: looking at the board where it is now"));
}

void CameraPlanRunner::run() {
  if (busy()) return;
  if (!robot_) return fail(tr("No robot connected."));
  if (plan_.empty()) return fail(tr("No views planned: generate views first."));
  mode_ = Mode::Running;
  station_ = -1;
  captured_ = skipped_ = 0;
  nextStation();
}

void CameraPlanRunner::stop() {
  const bool was_busy = busy();
  motion_.stop();
  if (robot_) robot_->stop();
  if (was_busy) end(tr("Stopped by the user"));
}

void CameraPlanRunner::captureDone(bool ok) {
  if (mode_ != Mode::Running || step_ != Step::Capturing) return;
  ok ? ++captured_ : ++skipped_;
  nextStation();
}

void CameraPlanRunner::onFrame(uint64_t frame_id) {
  last_frame_id_ = std::max(last_frame_id_, frame_id);
}

void CameraPlanRunner::onLiveDetection(const LiveDetection& d) {
  last_frame_id_ = std::max(last_frame_id_, d.frame_id);
  if (step_ != Step::Settling || d.frame_id <= stop_frame_id_) return;
  if (!d.detection.found) {
    previous_.clear();
    return;
  }
  const std::vector<cv::Point2f>& corners = d.detection.points;
  if (ops::cornerMotion(previous_, corners) < kStillPx) {
    settled(corners);
    return;
  }
  previous_ = corners;
}

void CameraPlanRunner::startMove(const ops::MotionCommand& command, const QString& what) {
  QString error;
  if (!motion_.start(robot_, command, &error)) {
    if (mode_ == Mode::Running) {  // one unreachable view does not end the run
      ++skipped_;
      emit statusChanged(tr("View %1 skipped: %2").arg(station_ + 1).arg(error));
      QTimer::singleShot(0, this, [this] {
        if (mode_ == Mode::Running) nextStation();
      });
      return;
    }
    return fail(error);
  }
  step_ = Step::Moving;
  emit statusChanged(what);
  timer_.start();
}

void CameraPlanRunner::onArrived() {
  if (mode_ == Mode::Idle || step_ != Step::Moving) return;
  if (mode_ == Mode::Moving) return end(tr("The robot reached its target"));
  // The executor waited for the arm to stand still; frames already started may still show it
  // moving: only later ones count.
  stop_frame_id_ = last_frame_id_ + 1;
  previous_.clear();
  step_ = Step::Settling;
  settle_clock_.start();
}

void CameraPlanRunner::onMoveFailed(const QString& error) {
  if (mode_ == Mode::Idle || step_ != Step::Moving) return;
  fail(tr("The robot did not reach its target: %1").arg(error));
}

void CameraPlanRunner::poll() {
  if (!robot_ || mode_ == Mode::Idle) {
    timer_.stop();
    return;
  }
  if (step_ == Step::Settling && settle_clock_.elapsed() > kSettleTimeoutMs) {
    if (mode_ == Mode::Running) {
      ++skipped_;
      emit statusChanged(tr("View %1 skipped: the board was not detected").arg(station_ + 1));
      return nextStation();
    }
    return fail(tr("Probing: the board was not detected (it must stay fully in view)"));
  }
}

void CameraPlanRunner::settled(const std::vector<cv::Point2f>& corners) {
  if (mode_ == Mode::Probing) {
    if (probe_ < 0)
      start_corners_ = corners;
    else if (probe_ < static_cast<int>(probe_poses_.size()))
      probe_corners_.push_back(corners);
    nextProbe();
    return;
  }
  if (mode_ == Mode::Running) {
    step_ = Step::Capturing;
    emit statusChanged(tr("View %1 of %2: capturing").arg(station_ + 1).arg(plan_.size()));
    emit captureRequested(station_);
  }
}

void CameraPlanRunner::nextProbe() {
  ++probe_;
  const int n = static_cast<int>(probe_poses_.size());
  if (probe_ < n) {
    startMove(ops::MotionCommand::toPose(probe_poses_[probe_], kProbeSpeedMmS),
              tr("Probing: small move %1 of %2").arg(probe_ + 1).arg(n));
    return;
  }
  if (probe_ == n) {  // back to where the user left the robot
    startMove(ops::MotionCommand::toJoints(probe_start_joints_, kJointSpeedDegS),
              tr("Probing: back to the start pose"));
    return;
  }
  ops::ViewPlanRefusals refusals;
  try {
    model_ = ops::fitBoardImageModel(board_, image_size_, probe_start_, start_corners_,
                                     probe_moves_, probe_corners_);
    plan_ = ops::planCameraViews(*model_, robot_->kinematics(), robot_->workspace(),
                                 probe_start_joints_, options_, &refusals);
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  const int views = static_cast<int>(plan_.size());
  QString text = tr("%n view(s) planned (board about %1 mm from the camera)", "", views)
                     .arg(qRound(model_->distance_mm));
  if (refusals.keep_out > 0)
    text += "; " +
            tr("%n candidate(s) refused near a keep-out volume (last: %1)", "", refusals.keep_out)
                .arg(QString::fromStdString(refusals.last_keep_out));
  end(text);
  emit planReady(views);
}

void CameraPlanRunner::nextStation() {
  ++station_;
  if (station_ >= static_cast<int>(plan_.size())) {
    return end(tr("Plan done: %1 view(s) captured, %2 skipped").arg(captured_).arg(skipped_));
  }
  const ops::PlannedView v = plan_[station_];
  startMove(ops::MotionCommand::toJoints(v.joints, kJointSpeedDegS),
            tr("View %1 of %2: moving (tilt %3°)")
                .arg(station_ + 1)
                .arg(plan_.size())
                .arg(v.tilt_deg, 0, 'f', 0));
}

void CameraPlanRunner::end(const QString& summary) {
  mode_ = Mode::Idle;
  step_ = Step::None;
  timer_.stop();
  emit statusChanged(summary);
  emit finished(summary);
}

void CameraPlanRunner::fail(const QString& error) {
  if (motion_.busy()) motion_.stop();
  mode_ = Mode::Idle;
  step_ = Step::None;
  timer_.stop();
  emit statusChanged(error);
  emit failed(error);
  emit finished(error);
}

}  // namespace stria::gui
