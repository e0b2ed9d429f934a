#include "app/gui/wizards/handeye_capture_page.h"

#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "app/gui/task.h"
#include "app/gui/wizards/handeye_capture_list.h"
#include "app/gui/wizards/handeye_checks_panel.h"
#include "app/gui/wizards/handeye_live_panel.h"
#include "app/gui/workbench.h"
#include "core/ops/capture.h"

namespace stria::gui {
namespace fs = std::filesystem;

HandEyeCapturePage::HandEyeCapturePage(Workbench& workbench, HandEyeWizardState& state,
                                       QWidget* parent)
    : QWizardPage(parent), workbench_(workbench), state_(state) {
  setTitle(tr("Hand-eye and tool: poses"));
  setSubTitle(
      tr("Turn the board in front of the camera about varied axes. Every capture (image "
         "and robot pose) is written to the session at once."));
  auto* layout = new QVBoxLayout(this);
  auto* split = new QSplitter(Qt::Horizontal, this);
  // Left: what the camera sees and the checks on it; right: the plan and the captures.
  auto* left = new QWidget(split);
  auto* left_column = new QVBoxLayout(left);
  left_column->setContentsMargins(0, 0, 0, 0);
  live_ = new HandEyeLivePanel(left);
  left_column->addWidget(live_, 1);
  left_column->addWidget(buildCaptureBox(), 0);
  auto* right = new QWidget(split);
  auto* column = new QVBoxLayout(right);
  column->setContentsMargins(0, 0, 0, 0);
  column->addWidget(buildPlanBox(), 1);
  auto* list_box = new QGroupBox(tr("Captured poses"), right);
  auto* list_layout = new QVBoxLayout(list_box);
  list_ = new HandEyeCaptureList(list_box);
  list_layout->addWidget(list_);
  column->addWidget(list_box, 1);
  split->addWidget(left);
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  layout->addWidget(split, 1);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);

  connect(&mover_, &HandEyeRobotMover::arrived, this, &HandEyeCapturePage::onArrived);
  connect(&mover_, &HandEyeRobotMover::failed, this, &HandEyeCapturePage::onMoveFailed);
  connect(list_, &HandEyeCaptureList::deleteRequested, this, &HandEyeCapturePage::deleteCapture);
  connect(&analysis_, &HandEyeAnalysisQueue::analysed, this, &HandEyeCapturePage::onAnalysed);
  connect(&analysis_, &HandEyeAnalysisQueue::failed, this,
          [this](const QString& name, const QString& error) {
            setStatus(tr("Cannot analyse %1: %2").arg(name, error), true);
            markPlanRowFailed(name, error);
            updateButtons();
          });
  connect(live_, &HandEyeLivePanel::liveBoard, this,
          [this](bool found, const std::optional<BoardPose>& pose) {
            checks_panel_->setLiveBoard(found, pose);
            if (pose) live_pose_ = pose;
          });
}

HandEyeCapturePage::~HandEyeCapturePage() { stopAll(); }

QWidget* HandEyeCapturePage::buildPlanBox() {
  auto* box = new QGroupBox(tr("Pose plan"), this);
  auto* v = new QVBoxLayout(box);
  auto* params = new QHBoxLayout;
  poses_ = new QSpinBox(box);
  poses_->setRange(3, 60);
  poses_->setValue(15);
  min_deg_ = new QDoubleSpinBox(box);
  max_deg_ = new QDoubleSpinBox(box);
  for (QDoubleSpinBox* s : {min_deg_, max_deg_}) {
    s->setRange(1, 60);
    s->setDecimals(1);
    s->setSuffix(tr(" deg"));
  }
  min_deg_->setValue(8);
  max_deg_->setValue(30);
  params->addWidget(new QLabel(tr("Poses:"), box));
  params->addWidget(poses_);
  params->addWidget(new QLabel(tr("Turns:"), box));
  params->addWidget(min_deg_);
  params->addWidget(new QLabel(tr("to"), box));
  params->addWidget(max_deg_);
  params->addStretch();
  v->addLayout(params);
  auto* buttons = new QHBoxLayout;
  present_ = new QPushButton(tr("Present board (virtual rig)"), box);
  present_->setToolTip(
      tr("Virtual rig only: moves the robot so the board faces the camera, "
         "the plan's starting pose (with a real cell, jog it there)"));
  generate_ = new QPushButton(tr("Generate plan"), box);
  generate_->setToolTip(tr("Plans poses around the robot's current pose"));
  run_ = new QPushButton(tr("Run plan"), box);
  stop_ = new QPushButton(tr("Stop"), box);
  stop_->setShortcut(QKeySequence(Qt::Key_Escape));
  stop_->setStyleSheet("QPushButton:enabled { font-weight: bold; color: #b00020; }");
  for (QPushButton* b : {present_, generate_, run_, stop_}) buttons->addWidget(b);
  v->addLayout(buttons);
  plan_table_ = new QTableWidget(0, 4, box);
  plan_table_->setHorizontalHeaderLabels(
      {tr("#"), tr("Turn [deg]"), tr("Axis (base)"), tr("Status")});
  plan_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  plan_table_->horizontalHeader()->setStretchLastSection(true);
  plan_table_->verticalHeader()->hide();
  plan_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  plan_table_->setSelectionMode(QAbstractItemView::NoSelection);
  v->addWidget(plan_table_, 1);
  plan_note_ = new QLabel(box);
  plan_note_->setWordWrap(true);
  v->addWidget(plan_note_);
  connect(present_, &QPushButton::clicked, this, &HandEyeCapturePage::presentBoard);
  connect(generate_, &QPushButton::clicked, this, &HandEyeCapturePage::generatePlan);
  connect(run_, &QPushButton::clicked, this, &HandEyeCapturePage::runPlan);
  connect(stop_, &QPushButton::clicked, this, &HandEyeCapturePage::stopPlan);
  return box;
}

QWidget* HandEyeCapturePage::buildCaptureBox() {
  auto* box = new QGroupBox(tr("Capture and checks"), this);
  auto* v = new QVBoxLayout(box);
  auto* h = new QHBoxLayout;
  auto* hint = new QLabel(tr("Manual: jog the robot (robot panel), then"), box);
  capture_ = new QPushButton(tr("Capture"), box);
  capture_->setToolTip(tr("Stores the image and the robot pose now (the robot must stand still)"));
  h->addWidget(hint, 1);
  h->addWidget(capture_);
  v->addLayout(h);
  checks_panel_ = new HandEyeChecksPanel(box);
  v->addWidget(checks_panel_);
  connect(capture_, &QPushButton::clicked, this, &HandEyeCapturePage::captureNow);
  return box;
}

devices::Robot* HandEyeCapturePage::robot() const { return workbench_.devices().robot; }

void HandEyeCapturePage::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? "color: #b00020;" : "");
  if (error) workbench_.log(LogLevel::Error, text);
}

QString HandEyeCapturePage::statusText() const { return status_->text(); }

void HandEyeCapturePage::setPlanSize(int poses) { poses_->setValue(poses); }
void HandEyeCapturePage::setLiveEnabled(bool on) { live_->setLiveEnabled(on); }

bool HandEyeCapturePage::isBusy() const {
  return (load_task_ && load_task_->running()) || (capture_task_ && capture_task_->running()) ||
         analysis_.busy() || mover_.busy() || running_;
}

bool HandEyeCapturePage::isComplete() const { return !isBusy() && checks_.usable >= 3; }

void HandEyeCapturePage::initializePage() {
  try {
    board_ = sessionBoard(state_.session);
  } catch (const std::exception& e) {
    board_ = BoardSpec::parse(workbench_.boardSpec());
  }
  camera_.reset();
  if (workbench_.calibration() && workbench_.calibration()->camera)
    camera_ = workbench_.calibration()->camera->model;
  plan_.clear();
  deferred_ = 0;
  updatePlanTable();
  plan_note_->clear();
  analysis_.setBoard(board_, camera_);
  initialized_ = true;
  live_->start(workbench_.devices().camera, board_, camera_);
  loadCaptures();
}

void HandEyeCapturePage::cleanupPage() {
  stopAll();
  live_->stop();
}

bool HandEyeCapturePage::validatePage() {
  stopAll();
  return isComplete();
}

void HandEyeCapturePage::showEvent(QShowEvent* event) {
  QWizardPage::showEvent(event);
  if (initialized_) live_->start(workbench_.devices().camera, board_, camera_);
}

void HandEyeCapturePage::hideEvent(QHideEvent* event) {
  live_->stop();
  QWizardPage::hideEvent(event);
}

void HandEyeCapturePage::loadCaptures() {
  state_.captures.clear();
  updateChecks();
  load_task_ = std::make_unique<Task>();
  auto out = std::make_shared<std::vector<HandEyeCapture>>();
  const fs::path session = state_.session;
  const BoardSpec board = board_;
  const std::optional<CameraModel> camera = camera_;
  connect(
      load_task_.get(), &Task::finished, this, [this, out](bool ok, bool, const QString& error) {
        if (!ok) {
          setStatus(tr("Cannot read the session's hand-eye captures: %1").arg(error), true);
        } else {
          state_.captures = *out;
          if (!out->empty())
            setStatus(tr("%n pose(s) already in the session are listed and used.", "",
                         static_cast<int>(out->size())));
        }
        checks_panel_->setLastCapture(state_.captures.empty() ? nullptr : &state_.captures.back());
        updateChecks();
      });
  setStatus(tr("Reading the session's hand-eye captures..."));
  load_task_->start([out, session, board, camera](const Progress&) {
    *out = loadHandEyeCaptures(session, board, camera ? &*camera : nullptr);
  });
  updateButtons();
}

void HandEyeCapturePage::updateChecks() {
  try {
    checks_ = checkHandEyeCaptures(state_.captures, state_.setup);
  } catch (const std::exception& e) {
    checks_ = {};
    setStatus(tr("Checks failed: %1").arg(QString::fromStdString(e.what())), true);
  }
  list_->setCaptures(state_.captures, checks_);
  checks_panel_->setChecks(checks_);
  updateButtons();
}

void HandEyeCapturePage::updateButtons() {
  const bool busy = isBusy();
  const bool has_robot = robot() != nullptr;
  present_->setEnabled(!busy && workbench_.virtualCell() != nullptr);
  generate_->setEnabled(!busy && has_robot && camera_.has_value());
  bool pending = deferred_ > 0;
  for (const auto& r : plan_) pending |= r.status == PlanStatus::Planned;
  run_->setEnabled(!busy && has_robot && pending);
  stop_->setEnabled(mover_.busy() || running_);
  capture_->setEnabled(!busy && has_robot);
  list_->setDeleteEnabled(!busy);
  emit completeChanged();
}

void HandEyeCapturePage::updatePlanTable() {
  plan_table_->setRowCount(static_cast<int>(plan_.size()));
  for (int i = 0; i < static_cast<int>(plan_.size()); ++i) {
    const PlanRow& r = plan_[i];
    const Eigen::Vector3d& a = r.pose.axis_base;
    QString status;
    switch (r.status) {
      case PlanStatus::Planned:
        status = r.pose.probe ? tr("planned (probe)") : tr("planned");
        break;
      case PlanStatus::Moving:
        status = tr("moving...");
        break;
      case PlanStatus::Captured:
        status = tr("captured %1").arg(r.note);
        break;
      case PlanStatus::Failed:
        status = tr("failed: %1").arg(r.note);
        break;
    }
    const QStringList cells = {
        QString::number(i + 1), number(r.pose.angle_deg, 1),
        r.pose.angle_deg == 0
            ? tr("(centre)")
            : QString("%1, %2, %3").arg(number(a.x(), 2), number(a.y(), 2), number(a.z(), 2)),
        status};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (r.status == PlanStatus::Failed) item->setForeground(QColor(0xb0, 0x00, 0x20));
      if (r.status == PlanStatus::Moving) item->setBackground(QColor(0xff, 0xf3, 0xc4));
      plan_table_->setItem(i, c, item);
    }
  }
  if (current_ >= 0 && current_ < plan_table_->rowCount())
    plan_table_->scrollToItem(plan_table_->item(current_, 0));
}

bool HandEyeCapturePage::confirmMotion(const QString& what) {
  if (motion_confirmed_) return true;
  const auto answer = QMessageBox::question(
      this, tr("Robot motion"),
      tr("The robot will now %1 at reduced speed.\n\nMake sure nobody is in the cell and nothing "
         "is in the way. Stop (Esc) ends the motion; the robot's own emergency stop is the "
         "safety device.\n\nMove the robot?")
          .arg(what));
  motion_confirmed_ = answer == QMessageBox::Yes;
  return motion_confirmed_;
}

void HandEyeCapturePage::presentBoard() {
  if (isBusy()) return;
  devices::VirtualCell* cell = workbench_.virtualCell();
  if (!cell) {
    setStatus(tr("Present board works on the virtual rig only: jog the robot so the camera sees "
                 "the whole board, square on, then generate the plan."),
              true);
    return;
  }
  const auto q = cell->boardPresentationJoints();
  if (!q) {
    setStatus(tr("The virtual robot cannot hold the board square to the camera from here."), true);
    return;
  }
  if (!confirmMotion(tr("turn the board to face the camera"))) return;
  QString error;
  if (!mover_.moveJoints(robot(), *q, robot()->speedLimits().max_joint_deg_s, &error)) {
    setStatus(tr("The robot refused the move: %1").arg(error), true);
    return;
  }
  move_for_ = MoveFor::Present;
  setStatus(tr("Moving the board in front of the camera..."));
  updateButtons();
}

void HandEyeCapturePage::generatePlan() {
  if (isBusy()) return;
  devices::Robot* r = robot();
  if (!r || !camera_) {
    setStatus(tr("Planning needs a connected robot and the camera calibration."), true);
    return;
  }
  const devices::RobotStatus st = r->status();
  if (st.moving) {
    setStatus(tr("The robot is moving: plan when it stands still."), true);
    return;
  }
  plan_input_ = {};
  plan_input_.kinematics = &r->kinematics();
  plan_input_.workspace = r->workspace();
  plan_input_.centre_joints = st.joints;
  plan_input_.T_base_centre = st.T_base_flange;
  plan_input_.setup = state_.setup;
  plan_input_.camera = *camera_;
  plan_input_.board = board_;
  plan_input_.estimate = checks_.estimate;
  // Eye-in-hand: probe about where the camera looks (the board's distance), not the flange.
  if (state_.setup == handeye::Setup::EyeInHand && live_pose_)
    plan_input_.probe_pivot_mm = live_pose_->T_cam_board.translation().norm();
  plan_options_ = {};
  plan_options_.poses = poses_->value();
  plan_options_.min_rotation_deg = min_deg_->value();
  plan_options_.max_rotation_deg = std::max(min_deg_->value(), max_deg_->value());
  plan_options_.seed = static_cast<unsigned>(state_.captures.size() + 1);
  HandEyePlan plan;
  try {
    plan = planHandEyePoses(plan_input_, plan_options_);
  } catch (const std::exception& e) {
    setStatus(tr("Cannot plan: %1").arg(QString::fromStdString(e.what())), true);
    return;
  }
  plan_.clear();
  for (const auto& p : plan.poses) plan_.push_back({p, PlanStatus::Planned, {}});
  deferred_ = plan.deferred;
  current_ = -1;
  QString note = tr("%n pose(s) planned around the robot's current pose", "",
                    static_cast<int>(plan.poses.size()));
  if (plan.unreachable + plan.out_of_view > 0)
    note += tr(" (refused while planning: %1 unreachable, %2 with the board out of view)")
                .arg(plan.unreachable)
                .arg(plan.out_of_view);
  note += ".";
  if (deferred_ > 0)
    note += " " + tr("Where the board sits on the flange is not known yet, so the plan starts "
                     "with small probing turns; the other %n pose(s) are planned from those "
                     "captures when they are done.",
                     "", deferred_);
  plan_note_->setText(note);
  setStatus(tr("Plan ready: press Run plan."));
  updatePlanTable();
  updateButtons();
}

void HandEyeCapturePage::runPlan() {
  if (isBusy()) return;
  bool pending = deferred_ > 0;
  for (const auto& r : plan_) pending |= r.status == PlanStatus::Planned;
  if (!pending) {
    setStatus(plan_.empty() ? tr("Generate a plan first.")
                            : tr("Every planned pose is done; generate a new plan for more."),
              true);
    return;
  }
  if (!robot()) return;
  if (!confirmMotion(tr("move through the planned poses"))) return;
  running_ = true;
  failures_in_row_ = 0;
  nextPlanPose();
}

void HandEyeCapturePage::nextPlanPose() {
  if (!running_) return;
  auto next = std::find_if(plan_.begin(), plan_.end(),
                           [](const PlanRow& r) { return r.status == PlanStatus::Planned; });
  if (next == plan_.end() && deferred_ > 0) {
    if (analysis_.busy()) {  // the rest is planned from the probes' board poses
      waiting_for_analysis_ = true;
      setStatus(tr("Measuring the board in the probe captures..."));
      return;
    }
    if (!planRest()) return;
    next = std::find_if(plan_.begin(), plan_.end(),
                        [](const PlanRow& r) { return r.status == PlanStatus::Planned; });
  }
  if (next == plan_.end()) {
    int captured = 0;
    for (const auto& r : plan_) captured += r.status == PlanStatus::Captured;
    finishRun(tr("Plan done: %1 of %2 poses captured.").arg(captured).arg(plan_.size()));
    return;
  }
  current_ = static_cast<int>(next - plan_.begin());
  QString error;
  if (!mover_.moveJoints(robot(), next->pose.joints, robot()->speedLimits().max_joint_deg_s,
                         &error)) {
    onMoveFailed(error);
    return;
  }
  move_for_ = MoveFor::Plan;
  next->status = PlanStatus::Moving;
  setStatus(tr("Moving to pose %1 of %2...").arg(current_ + 1).arg(plan_.size() + deferred_));
  updatePlanTable();
  updateButtons();
}

bool HandEyeCapturePage::planRest() {
  if (!checks_.estimate) {
    const QString why = checks_.motion_problem.empty()
                            ? tr("fewer than 3 captures show the board")
                            : QString::fromStdString(checks_.motion_problem);
    finishRun(tr("Cannot plan the remaining %1 poses: %2").arg(deferred_).arg(why));
    return false;
  }
  plan_input_.estimate = checks_.estimate;
  HandEyePlanOptions options = plan_options_;
  options.poses = std::max(3, deferred_);
  HandEyePlan rest;
  try {
    rest = planHandEyePoses(plan_input_, options);
  } catch (const std::exception& e) {
    finishRun(tr("Cannot plan the remaining poses: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  const int add = std::min(deferred_, static_cast<int>(rest.poses.size()));
  for (int i = 0; i < add; ++i) plan_.push_back({rest.poses[i], PlanStatus::Planned, {}});
  deferred_ = 0;
  plan_note_->setText(tr("%1 poses planned from the probes' estimate of the board on the flange "
                         "(refused: %2 unreachable, %3 with the board out of view).")
                          .arg(add)
                          .arg(rest.unreachable)
                          .arg(rest.out_of_view));
  updatePlanTable();
  if (add == 0) {
    finishRun(tr("No further pose keeps the board in view and is reachable from here."));
    return false;
  }
  return true;
}

void HandEyeCapturePage::finishRun(const QString& message) {
  running_ = false;
  waiting_for_analysis_ = false;
  move_for_ = MoveFor::None;
  current_ = -1;
  setStatus(message);
  workbench_.log(LogLevel::Info, message);
  updatePlanTable();
  updateButtons();
}

void HandEyeCapturePage::onArrived() {
  const MoveFor purpose = move_for_;
  move_for_ = MoveFor::None;
  if (purpose == MoveFor::Present) {
    setStatus(tr("The board faces the camera. Generate the plan around this pose."));
    updateButtons();
  } else if (purpose == MoveFor::Plan && running_) {
    startCapture();
  }
}

void HandEyeCapturePage::onMoveFailed(const QString& error) {
  const MoveFor purpose = move_for_;
  move_for_ = MoveFor::None;
  if (purpose == MoveFor::Present || !running_) {
    setStatus(tr("Move failed: %1").arg(error), true);
    updateButtons();
    return;
  }
  if (current_ >= 0) {
    plan_[current_].status = PlanStatus::Failed;
    plan_[current_].note = error;
  }
  workbench_.log(LogLevel::Warning, tr("Plan pose %1: %2").arg(current_ + 1).arg(error));
  updatePlanTable();
  if (++failures_in_row_ >= 3) {
    finishRun(tr("Stopped after three failed poses in a row: %1").arg(error));
    return;
  }
  QTimer::singleShot(0, this, &HandEyeCapturePage::nextPlanPose);
}

void HandEyeCapturePage::stopPlan() {
  const bool was_running = running_ || mover_.busy();
  mover_.stop();
  move_for_ = MoveFor::None;
  if (current_ >= 0 && plan_[current_].status == PlanStatus::Moving)
    plan_[current_].status = PlanStatus::Planned;
  if (running_)
    finishRun(tr("Stopped."));
  else if (was_running)
    setStatus(tr("Stopped."));
  updateButtons();
}

void HandEyeCapturePage::stopAll() {
  if (running_ || mover_.busy()) stopPlan();
}

void HandEyeCapturePage::captureNow() {
  if (capture_task_ && capture_task_->running()) {
    setStatus(tr("A capture is under way."), true);
    return;
  }
  if (load_task_ && load_task_->running()) {
    setStatus(tr("The session's captures are still being read."), true);
    return;
  }
  devices::Robot* r = robot();
  if (!r) {
    setStatus(tr("No robot connected: a hand-eye capture needs the robot's pose."), true);
    return;
  }
  if (mover_.busy() || r->status().moving) {
    setStatus(tr("The robot is moving: capture when it stands still."), true);
    return;
  }
  startCapture();
}

void HandEyeCapturePage::startCapture() {
  auto out = std::make_shared<ops::CapturedImage>();
  const ops::CaptureDevices devices = workbench_.devices();
  const fs::path session = state_.session;
  capture_task_ = std::make_unique<Task>();
  connect(capture_task_.get(), &Task::finished, this,
          [this, out](bool ok, bool, const QString& error) {
            if (ok) {
              captureTaken(*out);
              return;
            }
            setStatus(tr("Capture failed: %1").arg(error), true);
            if (running_ && current_ >= 0) {
              plan_[current_].status = PlanStatus::Failed;
              plan_[current_].note = error;
              updatePlanTable();
              if (++failures_in_row_ >= 3)
                finishRun(tr("Stopped after three failed poses in a row."));
              else
                QTimer::singleShot(0, this, &HandEyeCapturePage::nextPlanPose);
            }
            updateButtons();
          });
  setStatus(tr("Capturing..."));
  // Image and pose only: the analysis runs in the queue while the robot moves on.
  capture_task_->start([out, devices, session](const Progress&) {
    *out = ops::captureHandEyePose(devices, session);
  });
  updateButtons();
}

void HandEyeCapturePage::captureTaken(const ops::CapturedImage& shot) {
  const QString name = QString::fromStdString(shot.name);
  workbench_.log(LogLevel::Info,
                 tr("Captured %1 (%2).").arg(name, QString::fromStdString(shot.image.string())));
  setStatus(tr("Captured %1; looking for the board in it...").arg(name));
  live_->showCapture(shot.pixels, {}, false);
  analysis_.add(shot);
  if (running_ && current_ >= 0) {
    plan_[current_].status = PlanStatus::Captured;
    plan_[current_].note = name;
    failures_in_row_ = 0;
    updatePlanTable();
    QTimer::singleShot(0, this, &HandEyeCapturePage::nextPlanPose);
  }
  updateButtons();
}

void HandEyeCapturePage::markPlanRowFailed(const QString& capture_name, const QString& why) {
  for (auto& row : plan_)
    if (row.status == PlanStatus::Captured && row.note == capture_name) {
      row.status = PlanStatus::Failed;
      row.note = capture_name + ": " + why;
    }
  updatePlanTable();
}

void HandEyeCapturePage::onAnalysed(const HandEyeCapture& capture, const cv::Mat& pixels) {
  live_->showCapture(pixels, capture.corners, capture.board_found);
  const QString name = QString::fromStdString(capture.name);
  if (!capture.board_found) {
    // Useless for the solve, and the solve's fallback detector is slow on such images: kept in
    // the trash, out of the solve's way.
    QString text;
    try {
      const fs::path to = moveHandEyeCaptureToTrash(state_.session, capture.name);
      text = tr("%1 shows no board: moved to %2.")
                 .arg(name, QString::fromStdString(to.parent_path().string()));
    } catch (const std::exception& e) {
      text = tr("%1 shows no board; delete it: %2").arg(name, QString::fromStdString(e.what()));
      state_.captures.push_back(capture);
    }
    setStatus(text, true);
    markPlanRowFailed(name, tr("board not in view"));
  } else {
    state_.captures.push_back(capture);
    checks_panel_->setLastCapture(&state_.captures.back());
    const QString text = capture.board
                             ? tr("%1: board %2.").arg(name, boardPoseText(*capture.board))
                             : tr("%1: %2 (kept on disk; not used).")
                                   .arg(name, QString::fromStdString(capture.problem));
    workbench_.log(capture.usable() ? LogLevel::Info : LogLevel::Warning, text);
    bool from_plan = false;
    for (const auto& row : plan_) from_plan |= row.note == name;
    if (!from_plan) setStatus(text);
  }
  updateChecks();
  if (waiting_for_analysis_ && !analysis_.busy()) {
    waiting_for_analysis_ = false;
    nextPlanPose();
  }
}

void HandEyeCapturePage::deleteCapture(const QString& name) {
  if (isBusy()) {
    setStatus(tr("Wait until the robot and the capture are done before deleting."), true);
    return;
  }
  try {
    const fs::path to = moveHandEyeCaptureToTrash(state_.session, name.toStdString());
    auto& caps = state_.captures;
    caps.erase(
        std::remove_if(caps.begin(), caps.end(),
                       [&](const HandEyeCapture& c) { return c.name == name.toStdString(); }),
        caps.end());
    const QString text =
        tr("%1 moved to %2.").arg(name, QString::fromStdString(to.parent_path().string()));
    setStatus(text);
    workbench_.log(LogLevel::Info, text);
  } catch (const std::exception& e) {
    setStatus(tr("Cannot delete %1: %2").arg(name, QString::fromStdString(e.what())), true);
  }
  updateChecks();
}

}  // namespace stria::gui
