#pragma once
// Galvo wizard, page 4: the model (axis, phi(U), mirror offset), RMS and held-out RMS of both
// models and which explains the data better, what was skipped and why; plots of the plane RMS
// per voltage and of phi(U); the planes, the axis and the frames in 3D; Save.
#include <QWizardPage>

#include "app/gui/wizards/galvo_wizard_state.h"

class QLabel;
class QListWidget;
class QPushButton;
class QTabWidget;

namespace stria::widgets {
class PlotWidget;
class SceneView;
}  // namespace stria::widgets

namespace stria::gui {

class Workbench;

class GalvoResultsPage : public QWizardPage {
  Q_OBJECT
 public:
  GalvoResultsPage(Workbench& workbench, GalvoWizardState& state, QWidget* parent = nullptr);
  void initializePage() override;
  QString summaryText() const;  // plain text of the summary, for tests
  QString saveStatus() const;
  QTabWidget* tabs() const { return tabs_; }
  widgets::SceneView* sceneView() const { return scene_; }

 public slots:
  // Copies the galvo section (and the camera it was solved with) into the workbench's
  // calibration file, keeping its other sections, then reloads it. True on success.
  bool save();

 private:
  void showSummary();
  void showSkipped();
  void showPlots();

  Workbench& workbench_;
  GalvoWizardState& state_;
  QLabel* summary_;
  QListWidget* skipped_;
  QTabWidget* tabs_;
  widgets::PlotWidget* rms_plot_;
  widgets::PlotWidget* phi_plot_;
  widgets::PlotWidget* residual_plot_;
  widgets::SceneView* scene_;
  QPushButton* save_;
  QLabel* save_status_;
};

}  // namespace stria::gui
