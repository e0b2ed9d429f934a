#include "app/gui/wizards/handeye_capture_page.h"
#include "core/io/session_trash.h"

#include "app/gui/confirm.h"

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

  runner_.setHooks({[this] { return analysis_.busy(); },
                    [this](QString* why) {
                      if (!checks_.estimate)
                        *why = checks_.motion_problem.empty()
                                   ? tr("fewer than 3 captures show the board")
                                   : QString::fromStdString(checks_.motion_problem);
                      return checks_.estimate;
                    }});
  connect(&runner_, &HandEyePlanRunner::captureRequested, this, &HandEyeCapturePage::startCapture);
  connect(&runner_, &HandEyePlanRunner::changed, this, [this] {
    updatePlanTable();
    updateButtons();
  });
  connect(&runner_, &HandEyePlanRunner::status, this, &HandEyeCapturePage::setStatus);
  connect(&runner_, &HandEyePlanRunner::noteChanged, plan_note_, &QLabel::setText);
  connect(&runner_, &HandEyePlanRunner::finished, this, [this](const QString& message) {
    setStatus(message);
    workbench_.log(LogLevel::Info, message);
  });
  connect(&runner_, &HandEyePlanRunner::moveArrived, this, [this] {
    setStatus(tr("The board faces the camera. Generate the plan around this pose."));
  });
  connect(&runner_, &HandEyePlanRunner::moveFailed, this,
          [this](const QString& error) { setStatus(tr("Move failed: %1").arg(error), true); });
  connect(list_, &HandEyeCaptureList::deleteRequested, this, &HandEyeCapturePage::deleteCapture);
  connect(&analysis_, &HandEyeAnalysisQueue::analysed, this, &HandEyeCapturePage::onAnalysed);
  connect(&analysis_, &HandEyeAnalysisQueue::failed, this,
          [this](const QString& name, const QString& error) {
            setStatus(tr("Cannot analyse %1: %2").arg(name, error), true);
            runner_.markFailed(name, error);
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
         analysis_.busy() || runner_.moving() || runner_.running();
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
  auto out = std::make_shared<std::vector<ops::HandEyeCapture>>();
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
    *out = ops::loadHandEyeCaptures(session, board, camera ? &*camera : nullptr);
  });
  updateButtons();
}

void HandEyeCapturePage::updateChecks() {
  try {
    checks_ = ops::checkHandEyeCaptures(state_.captures, state_.setup);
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
  present_->setEnabled(!busy && workbench_.virtualRobotCell() != nullptr);
  generate_->setEnabled(!busy && has_robot && camera_.has_value());
  run_->setEnabled(!busy && has_robot && runner_.hasPending());
  stop_->setEnabled(runner_.moving() || runner_.running());
  capture_->setEnabled(!busy && has_robot);
  list_->setDeleteEnabled(!busy);
  emit completeChanged();
}

void HandEyeCapturePage::updatePlanTable() {
  using Status = HandEyePlanRunner::Status;
  const auto& rows = runner_.rows();
  plan_table_->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    const PlanRow& r = rows[i];
    const Eigen::Vector3d& a = r.pose.axis_base;
    QString status;
    switch (r.status) {
      case Status::Planned:
        status = r.pose.probe ? tr("planned (probe)") : tr("planned");
        break;
      case Status::Moving:
        status = tr("moving...");
        break;
      case Status::Captured:
        status = tr("captured %1").arg(r.note);
        break;
      case Status::Failed:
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
      if (r.status == Status::Failed) item->setForeground(QColor(0xb0, 0x00, 0x20));
      if (r.status == Status::Moving) item->setBackground(QColor(0xff, 0xf3, 0xc4));
      plan_table_->setItem(i, c, item);
    }
  }
  const int current = runner_.current();
  if (current >= 0 && current < plan_table_->rowCount())
    plan_table_->scrollToItem(plan_table_->item(current, 0));
}

bool HandEyeCapturePage::confirmMotion(const QString& what) {
  if (motion_confirmed_) return true;
  motion_confirmed_ = confirm(
      this, tr("Robot motion"),
      tr("The robot will now %1 at reduced speed.\n\nMake sure nobody is in the cell and nothing "
         "is in the way. Stop (Esc) ends the motion; the robot's own emergency stop is the "
         "safety device.\n\nMove the robot?")
          .arg(what));
  return motion_confirmed_;
}

void HandEyeCapturePage::presentBoard() {
  if (isBusy()) return;
  sim::VirtualCell* cell = workbench_.virtualRobotCell();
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
  if (!runner_.moveOnce(robot(), *q, &error)) {
    setStatus(tr("The robot refused the move: %1").arg(error), true);
    return;
  }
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
  ops::HandEyePlanInput input;
  input.kinematics = &r->kinematics();
  input.workspace = r->workspace();
  input.centre_joints = st.joints;
  input.T_base_centre = st.T_base_flange;
  input.setup = state_.setup;
  input.camera = *camera_;
  input.board = board_;
  input.estimate = checks_.estimate;
  // Eye-in-hand: probe about where the camera looks (the board's distance), not the flange.
  if (state_.setup == handeye::Setup::EyeInHand && live_pose_)
    input.probe_pivot_mm = live_pose_->T_cam_board.translation().norm();
  ops::HandEyePlanOptions options;
  options.poses = poses_->value();
  options.min_rotation_deg = min_deg_->value();
  options.max_rotation_deg = std::max(min_deg_->value(), max_deg_->value());
  options.seed = static_cast<unsigned>(state_.captures.size() + 1);
  try {
    plan_note_->setText(runner_.generate(input, options));
  } catch (const std::exception& e) {
    setStatus(tr("Cannot plan: %1").arg(QString::fromStdString(e.what())), true);
    return;
  }
  if (runner_.rows().empty())
    setStatus(tr("No planned pose keeps the board in view and is reachable from here: bring the "
                 "board in front of the camera (Present board, or jog the robot) and plan again."),
              true);
  else
    setStatus(tr("Plan ready: press Run plan."));
}

void HandEyeCapturePage::runPlan() {
  if (isBusy()) return;
  if (!runner_.hasPending()) {
    setStatus(runner_.rows().empty()
                  ? tr("Generate a plan first.")
                  : tr("Every planned pose is done; generate a new plan for more."),
              true);
    return;
  }
  if (!robot()) return;
  if (!confirmMotion(tr("move through the planned poses"))) return;
  runner_.start(robot());
}

void HandEyeCapturePage::stopPlan() { runner_.stop(); }

void HandEyeCapturePage::stopAll() {
  if (runner_.running() || runner_.moving()) runner_.stop();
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
  if (runner_.moving() || r->status().moving) {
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
            runner_.captureFailed(error);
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
  runner_.captureTaken(name);
  updateButtons();
}

void HandEyeCapturePage::onAnalysed(const ops::HandEyeCapture& capture, const cv::Mat& pixels) {
  live_->showCapture(pixels, capture.corners, capture.board_found);
  const QString name = QString::fromStdString(capture.name);
  if (!capture.board_found) {
    // Useless for the solve, and the solve's fallback detector is slow on such images: kept in
    // the trash, out of the solve's way.
    QString text;
    try {
      const fs::path to =
          moveCaptureToTrash(state_.session, CaptureKind::HandEye, capture.name).trashed();
      text = tr("%1 shows no board: moved to %2.")
                 .arg(name, QString::fromStdString(to.parent_path().string()));
    } catch (const std::exception& e) {
      text = tr("%1 shows no board; delete it: %2").arg(name, QString::fromStdString(e.what()));
      state_.captures.push_back(capture);
    }
    setStatus(text, true);
    runner_.markFailed(name, tr("board not in view"));
  } else {
    state_.captures.push_back(capture);
    checks_panel_->setLastCapture(&state_.captures.back());
    const QString text = capture.board
                             ? tr("%1: board %2.").arg(name, boardPoseText(*capture.board))
                             : tr("%1: %2 (kept on disk; not used).")
                                   .arg(name, QString::fromStdString(capture.problem));
    workbench_.log(capture.usable() ? LogLevel::Info : LogLevel::Warning, text);
    if (!runner_.fromPlan(name)) setStatus(text);
  }
  updateChecks();
  if (!analysis_.busy()) runner_.analysisIdle();
}

void HandEyeCapturePage::deleteCapture(const QString& name) {
  if (isBusy()) {
    setStatus(tr("Wait until the robot and the capture are done before deleting."), true);
    return;
  }
  try {
    const fs::path to =
        moveCaptureToTrash(state_.session, CaptureKind::HandEye, name.toStdString()).trashed();
    auto& caps = state_.captures;
    caps.erase(
        std::remove_if(caps.begin(), caps.end(),
                       [&](const ops::HandEyeCapture& c) { return c.name == name.toStdString(); }),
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
