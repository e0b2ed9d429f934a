#pragma once
// The jog part of the robot panel: per-joint and Cartesian -/+ buttons, the step sizes and the
// speeds. It only asks (signals); RobotPanel sends the moves. Speeds are capped at the robot's
// reduced-speed limits and start low.
#include <Eigen/Core>
#include <QWidget>
#include <vector>

#include "core/devices/robot.h"
#include "core/geometry/transform.h"

class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QPushButton;
class QTabWidget;

namespace stria::gui {

// The flange pose after one Cartesian jog step of the tool centre point: `axis` 0..2 translates
// by `amount` mm along x, y, z, 3..5 rotates by `amount` rad about x, y, z (about the tool
// point, so it stays put). The axes are the base frame's, or the tool frame's when
// `in_tool_frame`. T_flange_tool = identity jogs the flange itself.
Pose cartesianJogTarget(const Pose& T_base_flange, const Pose& T_flange_tool, bool in_tool_frame,
                        int axis, double amount);

class JogControls : public QWidget {
  Q_OBJECT
 public:
  explicit JogControls(QWidget* parent = nullptr);

  void setJointCount(int dof);                        // rebuilds the joint rows
  void setJointValues(const Eigen::VectorXd& q_rad);  // live values shown in the joint rows
  void setSpeedLimits(const devices::SpeedLimits& limits);
  // Tool frame offered as the tool calibration's, or as the flange when there is none.
  void setToolCalibrated(bool calibrated);
  void setJogEnabled(bool enabled);

  double jointStepDeg() const;
  double linearStepMm() const;
  double angularStepDeg() const;
  double linearSpeedMmS() const;
  double jointSpeedDegS() const;
  bool toolFrame() const;  // Cartesian axes of the tool (true) or the base (false)
  void setToolFrame(bool tool);

  QDoubleSpinBox* speedBox() const { return speed_; }
  QDoubleSpinBox* jointSpeedBox() const { return joint_speed_; }
  QDoubleSpinBox* jointStepBox() const { return joint_step_; }
  QDoubleSpinBox* linearStepBox() const { return linear_step_; }
  QDoubleSpinBox* angularStepBox() const { return angular_step_; }

 signals:
  void jointJogRequested(int joint, int sign);
  void cartesianJogRequested(int axis, int sign);

 private:
  QWidget* buildJointTab();
  QWidget* buildCartesianTab();
  QPushButton* jogButton(const QString& text, const QString& tip);

  QTabWidget* tabs_;
  QGridLayout* joint_grid_;
  std::vector<QLabel*> joint_values_;
  std::vector<QPushButton*> buttons_;        // every -/+ button (enabled together)
  std::vector<QPushButton*> joint_buttons_;  // the joint rows' (rebuilt with the joint count)
  QComboBox* frame_;
  QDoubleSpinBox *joint_step_, *linear_step_, *angular_step_, *speed_, *joint_speed_;
  bool enabled_ = true;
};

}  // namespace stria::gui
