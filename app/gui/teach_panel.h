#pragma once
// The Teach dock: targets taught by clicking on the cloud (3D view) or on the live image, the
// list of taught targets (rename in place, delete, move there again through the robot panel,
// save / load a targets file). The teach logic itself is two plain functions below, usable
// without any UI; the target comes from core/target/picked_point.h (point + local normal).
#include <Eigen/Core>
#include <QString>
#include <QWidget>
#include <optional>

#include "app/gui/workbench.h"
#include "core/camera/camera_model.h"
#include "core/scan/cloud.h"

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace stria::gui {

class RobotPanel;

// The target at point `organized_index` of `cloud` (cam or base frame): the picked point with its
// local surface normal fitted within `radius_mm` (pickedPointTarget; z = outward normal, towards
// the camera). In base when T_base_cam (the eye-to-hand hand-eye X) is known, else in cam. The
// name is left empty. Throws std::invalid_argument for an index outside the cloud or on an
// invalid point, std::runtime_error when the fit fails (too few points, ...) or a base cloud
// comes without T_base_cam.
TaughtTarget targetFromPick(const OrganizedCloud& cloud, int organized_index,
                            const std::optional<Pose>& T_base_cam, double radius_mm);

// The valid point of `cloud` (cam frame) whose projection into the image is nearest to pixel
// (u, v), if within kPixelPickTolerance pixels; the live-view route to a cloud point. Throws
// std::invalid_argument when the cloud is not in the cam frame.
inline constexpr double kPixelPickTolerance = 3.0;
std::optional<int> cloudIndexForPixel(const OrganizedCloud& cloud, const CameraModel& camera,
                                      double u, double v);

class TeachPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TeachPanel(Workbench& workbench, QWidget* parent = nullptr);

  // "Move there" goes through this panel's moveToTarget (plan, preview, confirmation).
  void setRobotPanel(RobotPanel* robot);
  QTableWidget* table() const { return table_; }
  QString lastMessage() const;

  // Save / load the taught targets (targets_file.h). False on error; the message names the file.
  bool saveTargets(const QString& file);
  bool loadTargets(const QString& file);

 public slots:
  // From SceneView::pointPicked on the workbench's cloud (the organized index is what counts).
  bool teachFromPick(QString cloud, int index, Eigen::Vector3d point);
  // From LiveView::imageClicked: the cloud point seen at that pixel (camera calibration needed).
  bool teachFromPixel(double u, double v);
  bool moveToTarget(int index);  // "Move there": the robot panel's moveToTarget
  void removeTarget(int index);

 signals:
  // A target was added at `index` of workbench.targets(): show its frame and the tool approach.
  void targetTaught(int index);

 private:
  bool teach(int index, const QString& where);
  QString nextName() const;
  std::optional<Pose> baseFromCam() const;
  void rebuildTable();
  int selectedRow() const;
  void fail(const QString& why);
  void report(const QString& what);

  Workbench& workbench_;
  RobotPanel* robot_ = nullptr;
  QDoubleSpinBox* radius_;
  QTableWidget* table_;
  QPushButton *move_, *delete_, *save_, *load_;
  QLabel* message_;
  bool rebuilding_ = false;
};

}  // namespace stria::gui
