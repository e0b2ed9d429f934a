#include "app/gui/robot_panel.h"

#include <Eigen/Geometry>

#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "app/gui/chain_panel.h"
#include "app/gui/confirm.h"
#include "app/gui/jog_controls.h"
#include "core/geometry/rotation.h"

namespace stria::gui {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kRefreshMs = 100;  // ~10 Hz

QString jointsText(const Eigen::VectorXd& q) {
  QStringList parts;
  for (Eigen::Index i = 0; i < q.size(); ++i) parts << number(q[i] / kDeg, 2);
  return parts.join(QStringLiteral("  "));
}

// Labels of a convention's values, as a pendant shows them.
QStringList valueNames(RotationConvention c) {
  switch (c) {
    case RotationConvention::KukaABC:
      return {"A", "B", "C"};
    case RotationConvention::FanucWPR:
      return {"W", "P", "R"};
    case RotationConvention::ZYZ:
      return {"Z", "Y'", "Z''"};
    case RotationConvention::QuaternionWXYZ:
      return {"qw", "qx", "qy", "qz"};
    case RotationConvention::RotationVector:
      return {"Rx", "Ry", "Rz"};
  }
  return {};
}

struct Tr {
  Q_DECLARE_TR_FUNCTIONS(stria::gui::RobotPanel)
};

QString poseText(const Pose& T, RotationConvention c) {
  const std::vector<double> v = poseValues(T, c);
  const QStringList names = valueNames(c);
  const QString xyz =
      Tr::tr("X %1  Y %2  Z %3 mm").arg(number(v[0], 2), number(v[1], 2), number(v[2], 2));
  QStringList rot;
  for (size_t i = 3; i < v.size(); ++i)
    rot << QString("%1 %2").arg(names.value(static_cast<int>(i) - 3),
                                number(v[i], conventionUsesAngles(c) ? 2 : 5));
  return xyz + "\n" + rot.join("  ") + (conventionUsesAngles(c) ? Tr::tr(" deg") : QString());
}

}  // namespace

RobotPanel::RobotPanel(Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench) {
  buildUi();
  motion_ = new MotionRunner(this);
  connect(motion_, &MotionRunner::arrived, this, [this] { motionEnded(true, {}); });
  connect(motion_, &MotionRunner::failed, this,
          [this](const QString& error) { motionEnded(false, error); });
  // Esc stops the robot wherever the focus is in the application (not only in this dock).
  esc_ = new QShortcut(QKeySequence(Qt::Key_Escape), this);
  esc_->setContext(Qt::ApplicationShortcut);
  connect(esc_, &QShortcut::activated, this, &RobotPanel::stopMotion);
  connect(esc_, &QShortcut::activatedAmbiguously, this, &RobotPanel::stopMotion);

  timer_ = new QTimer(this);
  timer_->setInterval(kRefreshMs);
  connect(timer_, &QTimer::timeout, this, &RobotPanel::refresh);
  timer_->start();

  connect(&workbench_, &Workbench::devicesChanged, this, [this] {
    connected_ = workbench_.hasDevices();
    updateLimits();
    refresh();
  });
  connect(&workbench_, &Workbench::calibrationChanged, this, &RobotPanel::updateLimits);
  connect(&workbench_, &Workbench::targetsChanged, this, &RobotPanel::updateTargets);
  connected_ = workbench_.hasDevices();
  updateLimits();
  updateTargets();
  refresh();
}

QShortcut* RobotPanel::addStopShortcut(QWidget* owner) {
  auto* shortcut = new QShortcut(QKeySequence(Qt::Key_Escape), owner);
  shortcut->setContext(Qt::ApplicationShortcut);
  connect(shortcut, &QShortcut::activated, this, &RobotPanel::stopMotion);
  connect(shortcut, &QShortcut::activatedAmbiguously, this, &RobotPanel::stopMotion);
  return shortcut;
}

void RobotPanel::buildUi() {
  auto* layout = new QVBoxLayout(this);

  auto* connection = new QHBoxLayout;
  connection_ = new QLabel(this);
  connection_->setWordWrap(true);
  connect_ = new QPushButton(tr("Connect"), this);
  connect_->setObjectName("robotConnect");
  connect(connect_, &QPushButton::clicked, this, [this] {
    if (connected_)
      disconnectRobot();
    else
      connectRobot();
  });
  connection->addWidget(connection_, 1);
  connection->addWidget(connect_);
  layout->addLayout(connection);

  stop_ = new QPushButton(tr("STOP"), this);
  stop_->setObjectName("robotStop");
  stop_->setToolTip(tr("Stop the robot now (Esc, anywhere in the application)"));
  stop_->setMinimumHeight(56);
  stop_->setFocusPolicy(Qt::NoFocus);  // never "pressed" by Space on a focused button by mistake
  stop_->setStyleSheet(
      "QPushButton { background: #c62828; color: white; font-size: 22px; font-weight: bold;"
      " border: 2px solid #7f0000; border-radius: 6px; }"
      "QPushButton:pressed { background: #8e0000; }");
  connect(stop_, &QPushButton::clicked, this, &RobotPanel::stopMotion);
  layout->addWidget(stop_);

  auto* state = new QGroupBox(tr("State"), this);
  auto* form = new QFormLayout(state);
  mode_ = new QLabel(state);
  joints_ = new QLabel(state);
  joints_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  convention_ = new QComboBox(state);
  convention_->setObjectName("poseConvention");
  for (RotationConvention c :
       {RotationConvention::KukaABC, RotationConvention::FanucWPR, RotationConvention::ZYZ,
        RotationConvention::QuaternionWXYZ, RotationConvention::RotationVector})
    convention_->addItem(QString::fromStdString(conventionName(c)), static_cast<int>(c));
  connect(convention_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &RobotPanel::refresh);
  pose_ = new QLabel(state);
  pose_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_ = new QLabel(state);
  error_->setWordWrap(true);
  kinematics_ = new QLabel(state);
  kinematics_->setObjectName("robotKinematics");
  kinematics_->setWordWrap(true);
  kinematics_->setToolTip(
      tr("The kinematics every plan, reach check and jog of this robot uses: a real robot's "
         "own (its controller's calibrated table), or the robot model chosen in the device "
         "settings when the controller sends none. The TCP offset is the controller's active "
         "TCP in the flange frame; Stria's poses are always the flange's."));
  form->addRow(tr("Mode:"), mode_);
  form->addRow(tr("Joints (deg):"), joints_);
  form->addRow(tr("Convention:"), convention_);
  form->addRow(tr("Flange:"), pose_);
  form->addRow(tr("Kinematics:"), kinematics_);
  form->addRow(tr("Last error:"), error_);
  layout->addWidget(state);

  auto* jog = new QGroupBox(tr("Jog"), this);
  auto* jog_layout = new QVBoxLayout(jog);
  jog_ = new JogControls(jog);
  jog_layout->addWidget(jog_);
  connect(jog_, &JogControls::jointJogRequested, this, &RobotPanel::jogJoint);
  connect(jog_, &JogControls::cartesianJogRequested, this, &RobotPanel::jogCartesian);
  layout->addWidget(jog);

  auto* move = new QGroupBox(tr("Move to target"), this);
  auto* move_form = new QFormLayout(move);
  targets_ = new QComboBox(move);
  targets_->setObjectName("moveTarget");
  approach_ = new QComboBox(move);
  approach_->setObjectName("approach");
  approach_->addItem(tr("Target frame (tool into the surface)"));
  approach_->addItem(tr("Keep the current flange orientation"));
  auto* buttons = new QHBoxLayout;
  preview_ = new QPushButton(tr("Preview"), move);
  move_ = new QPushButton(tr("Move..."), move);
  move_->setToolTip(tr("Shows the plan and asks before anything moves"));
  connect(preview_, &QPushButton::clicked, this, [this] { moveToSelectedTarget(false); });
  connect(move_, &QPushButton::clicked, this, [this] { moveToSelectedTarget(true); });
  buttons->addWidget(preview_);
  buttons->addWidget(move_);
  move_form->addRow(tr("Target:"), targets_);
  move_form->addRow(tr("Approach:"), approach_);
  move_form->addRow(buttons);
  layout->addWidget(move);

  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setObjectName("robotMessage");
  layout->addWidget(message_);
  layout->addStretch(1);
}

void RobotPanel::updateLimits() {
  const auto d = workbench_.devices();
  if (d.robot) {
    jog_->setSpeedLimits(d.robot->speedLimits());
    jog_->setJointCount(d.robot->kinematics().dof());
    try {
      const int c = static_cast<int>(parseRotationConvention(d.robot->convention()));
      convention_->setCurrentIndex(std::max(0, convention_->findData(c)));
    } catch (const std::exception& e) {
      workbench_.log(LogLevel::Warning, QString::fromStdString(e.what()));
    }
  }
  const auto& calib = workbench_.calibration();
  jog_->setToolCalibrated(calib && calib->tool);
}

void RobotPanel::updateTargets() {
  const QString current = targets_->currentText();
  targets_->clear();
  const auto& list = workbench_.targets();
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].frame == "base") targets_->addItem(list[i].name, static_cast<int>(i));
  targets_->setCurrentIndex(std::max(0, targets_->findText(current)));
}

QString RobotPanel::lastMessage() const { return message_->text(); }

void RobotPanel::setConfirmationHandler(std::function<bool(const QString&)> handler) {
  confirm_ = std::move(handler);
}

void RobotPanel::setApproachFromTarget(bool from_target) {
  approach_->setCurrentIndex(from_target ? 0 : 1);
}
bool RobotPanel::approachFromTarget() const { return approach_->currentIndex() == 0; }

Pose RobotPanel::flangeToTool() const {
  const auto& calib = workbench_.calibration();
  return calib && calib->tool ? calib->tool->T_flange_tool : Pose::Identity();
}

bool RobotPanel::isConnected() {
  const auto d = workbench_.devices();
  return connected_ && d.robot && d.robot->status().connected;
}

void RobotPanel::refuse(const QString& why) {
  message_->setStyleSheet("color: #c62828;");
  message_->setText(why);
  workbench_.log(LogLevel::Error, tr("Robot: %1").arg(why));
}

void RobotPanel::report(const QString& what) {
  message_->setStyleSheet(QString());
  message_->setText(what);
  workbench_.log(LogLevel::Info, tr("Robot: %1").arg(what));
}

void RobotPanel::connectRobot() {
  if (!workbench_.hasDevices()) {
    refuse(tr("Cannot connect: no devices (choose a backend first)"));
    return;
  }
  connected_ = true;
  report(tr("Connected to %1").arg(workbench_.backendName()));
  refresh();
}

void RobotPanel::disconnectRobot() {
  stopMotion();  // never leave a motion running that this panel can no longer stop
  connected_ = false;
  report(tr("Disconnected"));
  refresh();
}

bool RobotPanel::motionAllowed(devices::RobotStatus* status) {
  const auto d = workbench_.devices();
  if (!d.robot) {
    refuse(tr("Refused: disconnected (no devices)"));
    return false;
  }
  if (!connected_) {
    refuse(tr("Refused: disconnected (press Connect)"));
    return false;
  }
  *status = d.robot->status();
  if (!status->connected) {
    refuse(tr("Refused: the robot reports it is disconnected"));
    return false;
  }
  if (status->moving || motion_->busy()) {
    refuse(tr("Refused: the robot is moving (wait, or press STOP)"));
    return false;
  }
  return true;
}

// The joint speed that keeps both the joints and the flange (sampled along the joint path) within
// the speeds set in the jog controls, so a joint move is also a reduced-speed move.
double RobotPanel::jointSpeedFor(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const {
  const double joint_speed = jog_->jointSpeedDegS();
  const double dq_deg = (to - from).cwiseAbs().maxCoeff() / kDeg;
  if (!(dq_deg > 1e-9)) return joint_speed;
  const DhRobot& kin = workbench_.devices().robot->kinematics();
  double path_mm = 0;
  Eigen::Vector3d last = kin.forward(from).translation();
  for (int i = 1; i <= 20; ++i) {
    const Eigen::Vector3d p = kin.forward(from + (to - from) * (i / 20.0)).translation();
    path_mm += (p - last).norm();
    last = p;
  }
  const double seconds = std::max(dq_deg / joint_speed, path_mm / jog_->linearSpeedMmS());
  return std::max(dq_deg / seconds, 0.01);
}

bool RobotPanel::startMove(const ops::MotionCommand& command, const QString& what) {
  QString error;
  if (!motion_->start(workbench_.devices().robot, command, &error)) {
    refuse(tr("Refused by the robot: %1").arg(error));
    return false;
  }
  moving_ = true;
  report(what);
  refresh();
  return true;
}

void RobotPanel::motionEnded(bool arrived, const QString& message) {
  moving_ = false;
  if (move_to_target_) emit previewCleared();
  move_to_target_ = false;
  if (arrived) {
    const ops::MotionResult& r = motion_->lastResult();
    report(tr("Arrived within %1 mm / %2 deg, settled in %3 s")
               .arg(number(r.arrival_error_mm, 3), number(r.arrival_error_deg, 4),
                    number(r.settle_s, 2)));
  } else {
    refuse(message);
  }
  refresh();
}

bool RobotPanel::jogJoint(int joint, int sign) {
  devices::RobotStatus st;
  if (!motionAllowed(&st)) return false;
  if (joint < 0 || joint >= st.joints.size() || (sign != 1 && sign != -1)) {
    refuse(tr("Refused: no joint A%1").arg(joint + 1));
    return false;
  }
  Eigen::VectorXd q = st.joints;
  const double step = sign * jog_->jointStepDeg();
  q[joint] += step * kDeg;
  const double speed = jointSpeedFor(st.joints, q);
  return startMove(ops::MotionCommand::toJoints(q, speed),
                   tr("Jog A%1 by %2 deg").arg(joint + 1).arg(number(step, 2)));
}

bool RobotPanel::jogCartesian(int axis, int sign) {
  devices::RobotStatus st;
  if (!motionAllowed(&st)) return false;
  if (axis < 0 || axis > 5 || (sign != 1 && sign != -1)) {
    refuse(tr("Refused: no Cartesian axis %1").arg(axis));
    return false;
  }
  const double amount = sign * (axis < 3 ? jog_->linearStepMm() : jog_->angularStepDeg() * kDeg);
  const Pose target =
      cartesianJogTarget(st.T_base_flange, flangeToTool(), jog_->toolFrame(), axis, amount);
  const double speed = jog_->linearSpeedMmS();
  static const char* const names[] = {"X", "Y", "Z", "RX", "RY", "RZ"};
  return startMove(
      ops::MotionCommand::toPose(target, speed),
      tr("Jog %1 by %2 %3 (%4 frame)")
          .arg(names[axis], number(axis < 3 ? amount : amount / kDeg, 2),
               axis < 3 ? tr("mm") : tr("deg"), jog_->toolFrame() ? tr("tool") : tr("base")));
}

void RobotPanel::stopMotion() {
  const auto d = workbench_.devices();
  motion_->stop();
  moving_ = false;
  if (!d.robot) return;
  d.robot->stop();  // always sent, whatever the panel's state
  workbench_.log(LogLevel::Warning, tr("Robot: STOP"));
  message_->setStyleSheet("color: #c62828; font-weight: bold;");
  message_->setText(tr("STOP sent"));
  if (move_to_target_) emit previewCleared();
  move_to_target_ = false;
  refresh();
}

ops::MovePlan RobotPanel::planFor(const Pose& T_base_target) {
  const auto d = workbench_.devices();
  if (!d.robot) throw std::runtime_error(tr("no robot (no devices)").toStdString());
  const devices::RobotStatus st = d.robot->status();
  ApproachOrientation orientation;
  if (approachFromTarget()) {
    orientation.use_target_frame = true;
  } else {
    orientation.convention = RotationConvention::KukaABC;  // any convention names it exactly
    orientation.values = valuesFromRotation(orientation.convention, st.T_base_flange.linear());
  }
  return ops::planMoveTo(T_base_target, orientation, flangeToTool(), d.robot->kinematics(),
                         st.joints, d.robot->workspace());
}

std::optional<ops::MovePlan> RobotPanel::planAndPreview(const Pose& T_base_target) {
  try {
    const ops::MovePlan plan = planFor(T_base_target);
    std::vector<Eigen::Vector3d> joints;
    for (const Pose& T : workbench_.devices().robot->kinematics().linkFrames(plan.joints))
      joints.push_back(T.translation());
    emit previewRequested(joints, plan.T_base_flange);
    const auto c = static_cast<RotationConvention>(convention_->currentData().toInt());
    report(tr("Preview: flange %1").arg(QString::fromStdString(formatPose(plan.T_base_flange, c))));
    return plan;
  } catch (const std::exception& e) {
    refuse(tr("Cannot reach the target: %1").arg(QString::fromStdString(e.what())));
    return std::nullopt;
  }
}

bool RobotPanel::previewTarget(const Pose& T_base_target) {
  return planAndPreview(T_base_target).has_value();
}

bool RobotPanel::moveToTarget(const Pose& T_base_target) {
  devices::RobotStatus st;
  if (!motionAllowed(&st)) return false;
  const std::optional<ops::MovePlan> planned = planAndPreview(T_base_target);
  if (!planned) return false;
  const ops::MovePlan& plan = *planned;
  const auto c = static_cast<RotationConvention>(convention_->currentData().toInt());
  // A stale section (computed from one that changed since, as `stria move` refuses without
  // --allow-stale) is named first, so the confirmation is the operator's override.
  QString stale;
  if (const auto& calib = workbench_.calibration()) {
    const auto all = ops::sectionStatuses(*calib);
    for (const auto& s :
         ops::staleSections(*calib, {"camera", "galvo", "laser", "handeye", "tool"}))
      stale += ChainPanel::sectionReason(s, all) + "\n";
  }
  if (!stale.isEmpty())
    stale = tr("The calibration is stale:\n%1Move with it anyway?\n\n").arg(stale);
  const QString text =
      stale + tr("Move the robot to the target at reduced speed?\n\n"
                 "Flange: %1\nJoints (deg): %2\nSpeed: at most %3 mm/s, %4 deg/s\n\n"
                 "Keep clear of the robot. STOP or Esc stops it.")
                  .arg(QString::fromStdString(formatPose(plan.T_base_flange, c)),
                       jointsText(plan.joints), number(jog_->linearSpeedMmS(), 0),
                       number(jog_->jointSpeedDegS(), 0));
  const bool yes = confirm_ ? confirm_(text) : confirm(this, tr("Move the robot"), text);
  if (!yes) {
    report(tr("Move cancelled: nothing moved"));
    emit previewCleared();
    return false;
  }
  // The dialog took time: the plan only holds if the robot is still where it was planned from.
  const Eigen::VectorXd planned_from = st.joints;
  if (!motionAllowed(&st)) {
    emit previewCleared();
    return false;
  }
  if ((st.joints - planned_from).cwiseAbs().maxCoeff() > 1e-6) {
    refuse(tr("Refused: the robot moved while the confirmation was open; plan again"));
    emit previewCleared();
    return false;
  }
  const double speed = jointSpeedFor(st.joints, plan.joints);
  if (!startMove(ops::MotionCommand::toJoints(plan.joints, speed),
                 tr("Moving to the target: flange %1")
                     .arg(QString::fromStdString(formatPose(plan.T_base_flange, c))))) {
    emit previewCleared();
    return false;
  }
  move_to_target_ = true;
  return true;
}

void RobotPanel::moveToSelectedTarget(bool move) {
  const int index = targets_->currentData().isValid() ? targets_->currentData().toInt() : -1;
  const auto& list = workbench_.targets();
  if (index < 0 || index >= static_cast<int>(list.size())) {
    refuse(tr("No target in the base frame: teach or locate one (with a hand-eye calibration)"));
    return;
  }
  if (move)
    moveToTarget(list[index].T_target);
  else
    previewTarget(list[index].T_target);
}

void RobotPanel::refresh() {
  const auto d = workbench_.devices();
  const bool has_targets = targets_->count() > 0;
  if (!d.robot) {
    connection_->setText(tr("<b>Disconnected</b> (no devices)"));
    connect_->setText(tr("Connect"));
    connect_->setEnabled(false);
    mode_->setText(tr("disconnected"));
    joints_->setText(QStringLiteral("-"));
    pose_->setText(QStringLiteral("-"));
    kinematics_->setText(QStringLiteral("-"));
    jog_->setJogEnabled(false);
    preview_->setEnabled(false);
    move_->setEnabled(false);
    return;
  }
  const devices::RobotStatus st = d.robot->status();
  const bool on = connected_ && st.connected;
  connect_->setEnabled(true);
  connect_->setText(connected_ ? tr("Disconnect") : tr("Connect"));
  connection_->setText(on ? tr("<b>Connected</b>: %1")
                                .arg(QString::fromStdString(d.robot->description()).toHtmlEscaped())
                          : tr("<b>Disconnected</b>"));
  mode_->setText(on ? QString::fromStdString(st.mode) : tr("disconnected"));
  error_->setText(st.error.empty() ? tr("none") : QString::fromStdString(st.error));
  error_->setStyleSheet(st.error.empty() ? QString() : QStringLiteral("color: #c62828;"));
  joints_->setText(jointsText(st.joints));
  jog_->setJointValues(st.joints);
  const auto c = static_cast<RotationConvention>(convention_->currentData().toInt());
  pose_->setText(poseText(st.T_base_flange, c));
  const Pose tcp = d.robot->tcpOffset();
  const Eigen::Vector3d t = tcp.translation();
  const double tcp_deg = Eigen::AngleAxisd(tcp.linear()).angle() / kDeg;
  const QString model = QString::fromStdString(d.robot->model());
  const QString source = QString::fromStdString(d.robot->kinematicsSource());
  // "controller (ur10e)"; a source that names the model already is not repeated.
  const bool named = model.isEmpty() || source.endsWith(QLatin1Char(':') + model);
  kinematics_->setText(tr("%1%2\nTCP offset (%3, %4, %5) mm, turned %6 deg")
                           .arg(source, named ? QString() : QStringLiteral(" (%1)").arg(model),
                                number(t.x(), 1), number(t.y(), 1), number(t.z(), 1),
                                number(tcp_deg, 2)));
  const bool busy = moving_ || motion_->busy() || st.moving;
  jog_->setJogEnabled(on && !busy);
  preview_->setEnabled(has_targets);
  move_->setEnabled(on && !busy && has_targets);

  const bool changed = !last_joints_ || last_joints_->size() != st.joints.size() ||
                       (*last_joints_ - st.joints).cwiseAbs().maxCoeff() > 1e-9;
  last_joints_ = st.joints;
  if (changed) emit robotMoved();
}

}  // namespace stria::gui
