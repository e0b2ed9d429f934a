#pragma once
// Hand-eye wizard, page 3: ops::solveHandEye on the session's captures (read with the workbench's
// camera), in a gui::Task with a ProgressPanel. Every method of handeye::methods() runs on the
// same input and is shown side by side (rotation and translation residual RMS, reprojection
// RMS); the user chooses the one to save (default refined). The result stays in memory; the
// results page saves its sections into the project's calibration file.
#include <QWizardPage>
#include <memory>

#include "app/gui/wizards/handeye_wizard_state.h"

class QButtonGroup;
class QLabel;
class QTableWidget;

namespace stria::gui {

class ProgressPanel;
class Task;
class Workbench;

class HandEyeSolvePage : public QWizardPage {
  Q_OBJECT
 public:
  HandEyeSolvePage(Workbench& workbench, HandEyeWizardState& state, QWidget* parent = nullptr);
  ~HandEyeSolvePage() override;

  void initializePage() override;
  bool isComplete() const override;
  bool validatePage() override { return isComplete(); }

  bool isSolving() const;
  void setMethod(const std::string& method);  // linear | shah | li | refined; re-solves
  QString statusText() const;
  QTableWidget* table() const { return table_; }

 public slots:
  void solve();

 private:
  void showResult();
  void fitTable();  // the table as tall as its rows, no empty area

  Workbench& workbench_;
  HandEyeWizardState& state_;
  QTableWidget* table_ = nullptr;
  QButtonGroup* choice_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* status_ = nullptr;
  ProgressPanel* progress_ = nullptr;
  std::unique_ptr<Task> task_;
};

}  // namespace stria::gui
