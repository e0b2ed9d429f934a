#pragma once
// Scan: a galvo sweep captured into the session (frames on disk as they are taken), the cloud
// growing in the 3D view while it runs, then the session's sweep processed by ops::scanSession
// into a cloud file (exactly what `stria scan` gives), shown and exportable.
#include <QDialog>
#include <memory>

#include "app/gui/workbench.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace stria::gui {

class ProgressPanel;
class Task;

class ScanDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ScanDialog(Workbench& workbench, QWidget* parent = nullptr);
  ~ScanDialog() override;
  bool running() const;
  Task* task() const { return task_; }
  QString lastError() const { return last_error_; }

 public slots:
  void startScan();
  void cancelScan();

 signals:
  // The cloud so far (every few frames) and when done; the main window shows it.
  void cloudUpdated(const stria::OrganizedCloud& cloud);
  void scanFinished(bool ok);

 private:
  void finish(bool ok, bool cancelled, const QString& error);
  Workbench& workbench_;
  QDoubleSpinBox *from_, *to_, *exposure_;
  QSpinBox* steps_;
  QCheckBox* auto_exposure_;
  QCheckBox* laser_off_;
  QComboBox* frame_;
  QLineEdit* name_;
  QPushButton *start_, *close_;
  QLabel* result_;
  ProgressPanel* progress_;
  Task* task_ = nullptr;
  QString last_error_;
  struct Run;
  std::shared_ptr<Run> run_;
};

}  // namespace stria::gui
