#pragma once
// Galvo wizard, page 3: ops::calibrateGalvoFromSession on the session's pose folders, in a Task
// with progress and cancel; then what happened to every laser image.
#include <QWizardPage>

#include "app/gui/wizards/galvo_wizard_state.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace stria::gui {

class ProgressPanel;
class Task;
class Workbench;

class GalvoSolvePage : public QWizardPage {
  Q_OBJECT
 public:
  GalvoSolvePage(Workbench& workbench, GalvoWizardState& state, QWidget* parent = nullptr);
  void initializePage() override;  // solves on arrival
  bool isComplete() const override;
  bool validatePage() override { return isComplete(); }  // also for a programmatic next()
  bool solving() const;
  QString statusText() const;

 public slots:
  void solve();
  void cancel();

 signals:
  void solved(bool ok);

 private:
  void solveFinished(bool ok, bool cancelled, const QString& error);
  void showImages();

  Workbench& workbench_;
  GalvoWizardState& state_;
  ProgressPanel* progress_;
  QPushButton* again_;
  QLabel* status_;
  QTableWidget* images_;
  Task* task_ = nullptr;
};

}  // namespace stria::gui
