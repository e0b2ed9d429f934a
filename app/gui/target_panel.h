#pragma once
// The Target dock: locate the prism in the current cloud (ops::locateInCloud on the cloud
// on show, the same as `stria locate`), and inspect the cloud by picking: coordinates in cam and
// base, the distance between the last two picks, and a plane fit of the picked region.
#include <Eigen/Core>
#include <QWidget>
#include <optional>

#include "app/gui/workbench.h"
#include "core/ops/locate.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace stria::gui {

class ProgressPanel;
class Task;

class TargetPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TargetPanel(Workbench& workbench, QWidget* parent = nullptr);
  Task* task() const { return task_; }
  const std::optional<ops::LocateResult>& lastLocation() const { return location_; }
  QString inspectText() const;

 public slots:
  void locatePrism();
  // A pick on the current cloud (from SceneView::pointPicked): adds it to the inspect table.
  void inspectPick(const QString& cloud, int index, const Eigen::Vector3d& point);

 signals:
  // The located target (cloud frame and base when known) for the 3D view and the robot panel.
  void targetLocated(const stria::Pose& T_cloud_target, const stria::Pose& T_base_target,
                     bool has_base);
  void planeFitted(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal);

 private:
  std::optional<Pose> baseFromCloud() const;
  Workbench& workbench_;
  QLineEdit* prism_;
  QDoubleSpinBox* radius_;
  QPushButton* locate_;
  ProgressPanel* progress_;
  QLabel* result_;
  QTableWidget* picks_;
  QLabel* inspect_;
  Task* task_ = nullptr;
  std::optional<ops::LocateResult> location_;
  std::vector<Eigen::Vector3d> picked_;  // cloud frame
};

}  // namespace stria::gui
