#pragma once
// The robot dock: connection, live joints / flange pose / mode / last error (10 Hz), jogging
// (JogControls), a big STOP (and Esc anywhere in the application), and "move to target": the plan
// from ops::planMoveTo, a preview (ghost in the 3D view), an explicit Yes, then a joint move at
// the reduced speed. Nothing moves without a confirmation except the operator's own jog steps.
#include <Eigen/Core>
#include <QString>
#include <QWidget>
#include <functional>
#include <optional>
#include <vector>

#include "app/gui/motion_runner.h"
#include "app/gui/workbench.h"
#include "core/ops/move.h"

class QComboBox;
class QLabel;
class QPushButton;
class QShortcut;
class QTimer;

namespace stria::gui {

class JogControls;

class RobotPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RobotPanel(Workbench& workbench, QWidget* parent = nullptr);

  // Connected: the panel is connected (Connect / Disconnect), the workbench has devices and the
  // robot reports itself connected. Motion commands are refused otherwise.
  bool isConnected();
  JogControls* jogControls() const { return jog_; }
  QPushButton* stopButton() const { return stop_; }
  // One more application-wide Esc = STOP owned by `owner` (the main window), so Esc still stops
  // the robot while this dock is hidden (a QShortcut only fires while its widget is visible).
  QShortcut* addStopShortcut(QWidget* owner);
  // A motion of this panel is under way (moving or settling).
  bool motionRunning() const { return motion_->busy(); }
  QString lastMessage() const;  // the panel's status line (refusals, errors, what was sent)

  // Replaces the Yes/No message box of "move to target" (tests, the screenshot tour). nullptr
  // restores it (gui::confirm, which honours the application-wide handler of confirm.h).
  void setConfirmationHandler(std::function<bool(const QString& text)> handler);
  // Approach orientation of "move to target": the target's frame (tool z into the surface) or the
  // flange orientation the robot has now.
  void setApproachFromTarget(bool from_target);
  bool approachFromTarget() const;

  // T_flange_tool of the calibration's tool section, identity (the flange) without one.
  Pose flangeToTool() const;
  // The plan that puts the tool on `T_base_target` from the current joints. Throws
  // std::runtime_error with the reason (not connected, unreachable, outside the workspace).
  ops::MovePlan planFor(const Pose& T_base_target);

 public slots:
  void connectRobot();
  void disconnectRobot();
  // One jog step (the step and speed of JogControls). False when refused; the reason is in
  // lastMessage() and the log.
  bool jogJoint(int joint, int sign);
  bool jogCartesian(int axis, int sign);
  void stopMotion();  // robot.stop(), always, connected or not
  // Plans and emits previewRequested (no motion). False when it cannot be planned.
  bool previewTarget(const stria::Pose& T_base_target);
  // Plan, preview, confirmation (flange pose and joints shown), then moveJoints at the reduced
  // speed. False when refused, not confirmed or the backend refused the move.
  bool moveToTarget(const stria::Pose& T_base_target);
  void refresh();  // re-reads the robot's state (the timer calls it at ~10 Hz)

 signals:
  // The planned arm (joint origins from DhRobot::linkFrames, base frame) and flange pose, for
  // SceneView::setRobotGhost.
  void previewRequested(std::vector<Eigen::Vector3d> joint_positions, stria::Pose T_base_flange);
  void previewCleared();  // declined or arrived: SceneView::clearRobotGhost
  void robotMoved();      // the reported joints changed (while moving and on arrival)

 private:
  void buildUi();
  void updateLimits();
  void updateTargets();
  void refuse(const QString& why);
  void report(const QString& what);
  bool startMove(const ops::MotionCommand& command, const QString& what);
  void motionEnded(bool arrived, const QString& message);
  bool motionAllowed(devices::RobotStatus* status);
  std::optional<ops::MovePlan> planAndPreview(const Pose& T_base_target);
  double jointSpeedFor(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const;
  void moveToSelectedTarget(bool move);

  Workbench& workbench_;
  bool connected_ = false;
  QLabel *connection_, *mode_, *joints_, *pose_, *error_, *message_, *kinematics_;
  MotionRunner* motion_;
  QComboBox *convention_, *targets_, *approach_;
  QPushButton *connect_, *stop_, *preview_, *move_;
  JogControls* jog_;
  QShortcut* esc_;
  QTimer* timer_;
  std::function<bool(const QString&)> confirm_;
  std::optional<Eigen::VectorXd> last_joints_;
  bool moving_ = false, move_to_target_ = false;
};

}  // namespace stria::gui
