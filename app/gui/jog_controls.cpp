#include "app/gui/jog_controls.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "app/gui/workbench.h"

namespace stria::gui {

Pose cartesianJogTarget(const Pose& T_base_flange, const Pose& T_flange_tool, bool in_tool_frame,
                        int axis, double amount) {
  if (axis < 0 || axis > 5) throw std::invalid_argument("cartesianJogTarget: axis must be 0..5");
  const Eigen::Vector3d unit = Eigen::Vector3d::Unit(axis % 3);
  const Pose T_base_tool = T_base_flange * T_flange_tool;
  Pose moved = T_base_tool;
  if (in_tool_frame) {
    Pose delta = Pose::Identity();
    if (axis < 3)
      delta.translation() = amount * unit;
    else
      delta.linear() = Eigen::AngleAxisd(amount, unit).toRotationMatrix();
    moved = T_base_tool * delta;
  } else if (axis < 3) {
    moved.translation() += amount * unit;
  } else {
    // About a base axis through the tool point: the tool point stays where it is.
    moved.linear() = Eigen::AngleAxisd(amount, unit).toRotationMatrix() * T_base_tool.linear();
  }
  return moved * T_flange_tool.inverse();
}

namespace {
QDoubleSpinBox* spinBox(QWidget* parent, double min, double max, double value, int decimals,
                        const QString& suffix) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(min, max);
  box->setDecimals(decimals);
  box->setValue(value);
  box->setSuffix(suffix);
  return box;
}
}  // namespace

JogControls::JogControls(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  tabs_ = new QTabWidget(this);
  tabs_->addTab(buildJointTab(), tr("Joints"));
  tabs_->addTab(buildCartesianTab(), tr("Cartesian"));
  layout->addWidget(tabs_);

  // Reduced speed by default; the maxima follow the robot's limits (setSpeedLimits).
  auto* speeds = new QFormLayout;
  speed_ = spinBox(this, 1, 250, 50, 0, tr(" mm/s"));
  speed_->setObjectName("jogSpeed");
  speed_->setToolTip(
      tr("Tool speed of jogs and moves (reduced speed; the robot's limit is the "
         "maximum)"));
  joint_speed_ = spinBox(this, 1, 30, 10, 0, tr(" deg/s"));
  joint_speed_->setObjectName("jointSpeed");
  joint_speed_->setToolTip(tr("Joint speed of joint jogs and moves to a target"));
  speeds->addRow(tr("Speed:"), speed_);
  speeds->addRow(tr("Joint speed:"), joint_speed_);
  layout->addLayout(speeds);
}

QPushButton* JogControls::jogButton(const QString& text, const QString& tip) {
  auto* b = new QPushButton(text, this);
  b->setToolTip(tip);
  b->setFixedWidth(36);
  b->setAutoRepeat(false);  // one press = one step: a held button must not keep the arm going
  buttons_.push_back(b);
  return b;
}

QWidget* JogControls::buildJointTab() {
  auto* page = new QWidget(this);
  auto* layout = new QVBoxLayout(page);
  joint_grid_ = new QGridLayout;
  joint_grid_->setColumnStretch(5, 1);  // rows packed to the left, not spread over the dock
  layout->addLayout(joint_grid_);
  auto* form = new QFormLayout;
  joint_step_ = spinBox(page, 0.01, 10, 1, 2, tr(" deg"));
  joint_step_->setObjectName("jointStep");
  form->addRow(tr("Step:"), joint_step_);
  layout->addLayout(form);
  layout->addStretch(1);
  setJointCount(6);
  return page;
}

void JogControls::setJointCount(int dof) {
  if (dof == static_cast<int>(joint_values_.size())) return;
  for (QPushButton* b : joint_buttons_)
    buttons_.erase(std::remove(buttons_.begin(), buttons_.end(), b), buttons_.end());
  while (QLayoutItem* item = joint_grid_->takeAt(0)) {  // the grid holds every row widget
    delete item->widget();
    delete item;
  }
  joint_buttons_.clear();
  joint_values_.clear();
  for (int i = 0; i < dof; ++i) {
    const QString name = tr("A%1").arg(i + 1);
    auto* minus = jogButton(QStringLiteral("\u2212"), tr("Jog %1 by minus one step").arg(name));
    auto* plus = jogButton(QStringLiteral("+"), tr("Jog %1 by plus one step").arg(name));
    minus->setObjectName(QString("jogJointMinus%1").arg(i));
    plus->setObjectName(QString("jogJointPlus%1").arg(i));
    auto* value = new QLabel(QStringLiteral("-"), this);
    value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    value->setMinimumWidth(64);
    joint_grid_->addWidget(new QLabel(name, this), i, 0);
    joint_grid_->addWidget(minus, i, 1);
    joint_grid_->addWidget(value, i, 2);
    joint_grid_->addWidget(plus, i, 3);
    joint_grid_->addWidget(new QLabel(tr("deg"), this), i, 4);
    connect(minus, &QPushButton::clicked, this, [this, i] { emit jointJogRequested(i, -1); });
    connect(plus, &QPushButton::clicked, this, [this, i] { emit jointJogRequested(i, +1); });
    joint_buttons_.push_back(minus);
    joint_buttons_.push_back(plus);
    joint_values_.push_back(value);
    minus->setEnabled(enabled_);
    plus->setEnabled(enabled_);
  }
}

QWidget* JogControls::buildCartesianTab() {
  auto* page = new QWidget(this);
  auto* layout = new QVBoxLayout(page);
  auto* form = new QFormLayout;
  frame_ = new QComboBox(page);
  frame_->addItem(tr("Base"));
  frame_->addItem(tr("Tool"));
  frame_->setObjectName("jogFrame");
  form->addRow(tr("Frame:"), frame_);
  layout->addLayout(form);

  auto* grid = new QGridLayout;
  const QStringList names = {tr("X"), tr("Y"), tr("Z"), tr("RX"), tr("RY"), tr("RZ")};
  for (int axis = 0; axis < 6; ++axis) {
    const int row = axis % 3, col = axis < 3 ? 0 : 4;
    auto* minus = jogButton(QStringLiteral("\u2212"), tr("%1 minus one step").arg(names[axis]));
    auto* plus = jogButton(QStringLiteral("+"), tr("%1 plus one step").arg(names[axis]));
    minus->setObjectName(QString("jogCartMinus%1").arg(axis));
    plus->setObjectName(QString("jogCartPlus%1").arg(axis));
    grid->addWidget(new QLabel(names[axis], page), row, col);
    grid->addWidget(minus, row, col + 1);
    grid->addWidget(plus, row, col + 2);
    connect(minus, &QPushButton::clicked, this,
            [this, axis] { emit cartesianJogRequested(axis, -1); });
    connect(plus, &QPushButton::clicked, this,
            [this, axis] { emit cartesianJogRequested(axis, +1); });
  }
  grid->setColumnMinimumWidth(3, 16);
  layout->addLayout(grid);

  auto* steps = new QFormLayout;
  linear_step_ = spinBox(page, 0.1, 50, 5, 1, tr(" mm"));
  linear_step_->setObjectName("linearStep");
  angular_step_ = spinBox(page, 0.1, 10, 1, 1, tr(" deg"));
  angular_step_->setObjectName("angularStep");
  steps->addRow(tr("Step X Y Z:"), linear_step_);
  steps->addRow(tr("Step RX RY RZ:"), angular_step_);
  layout->addLayout(steps);
  layout->addStretch(1);
  return page;
}

void JogControls::setJointValues(const Eigen::VectorXd& q_rad) {
  for (size_t i = 0; i < joint_values_.size(); ++i)
    joint_values_[i]->setText(static_cast<Eigen::Index>(i) < q_rad.size()
                                  ? number(q_rad[i] * 180.0 / M_PI, 2)
                                  : QStringLiteral("-"));
}

void JogControls::setSpeedLimits(const devices::SpeedLimits& limits) {
  speed_->setMaximum(limits.max_linear_mm_s);
  joint_speed_->setMaximum(limits.max_joint_deg_s);
}

void JogControls::setToolCalibrated(bool calibrated) {
  frame_->setItemText(1, calibrated ? tr("Tool") : tr("Tool (= flange: no tool calibration)"));
}

void JogControls::setJogEnabled(bool enabled) {
  enabled_ = enabled;
  for (QPushButton* b : buttons_) b->setEnabled(enabled);
}

double JogControls::jointStepDeg() const { return joint_step_->value(); }
double JogControls::linearStepMm() const { return linear_step_->value(); }
double JogControls::angularStepDeg() const { return angular_step_->value(); }
double JogControls::linearSpeedMmS() const { return speed_->value(); }
double JogControls::jointSpeedDegS() const { return joint_speed_->value(); }
bool JogControls::toolFrame() const { return frame_->currentIndex() == 1; }
void JogControls::setToolFrame(bool tool) { frame_->setCurrentIndex(tool ? 1 : 0); }

}  // namespace stria::gui
