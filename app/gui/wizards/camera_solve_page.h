#pragma once
// Camera wizard, page 3: solves the session's camera views (ops::calibrateCameraFromImages) in
// a Task with progress and Cancel; options: model flags, leave-one-out cross-validation,
// excluding outlier views.
#include <QWizardPage>
#include <memory>

#include "core/ops/calibrate_camera.h"

class QCheckBox;
class QLabel;
class QPushButton;

namespace stria::gui {

class CameraWizard;
class ProgressPanel;
class Task;

class CameraSolvePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit CameraSolvePage(CameraWizard& wizard);
  ~CameraSolvePage() override;

  void initializePage() override;
  bool isComplete() const override;

  ops::CalibrateCameraOptions options() const;  // what solve() runs
  bool solving() const;
  Task* task() const { return task_.get(); }
  QString statusText() const;

  QCheckBox* k3Box() const { return k3_; }

 public slots:
  void solve();
  void cancel();

 private:
  void finished(bool ok, bool cancelled, const QString& error);
  void showStatus(const QString& text, bool error);

  CameraWizard& wizard_;
  QCheckBox* fix_aspect_;
  QCheckBox* zero_tangent_;
  QCheckBox* k3_;
  QCheckBox* cross_validate_;
  QCheckBox* exclude_outliers_;
  QPushButton* solve_;
  ProgressPanel* progress_;
  QLabel* views_;
  QLabel* status_;
  std::unique_ptr<Task> task_;
  std::shared_ptr<ops::CalibrateCameraResult> pending_;
};

}  // namespace stria::gui
