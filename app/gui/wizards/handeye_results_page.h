#pragma once
// Hand-eye wizard, page 4: the chosen solution as poses the robot people read (translation in mm
// and rotation in the robot's own convention, with standard deviations), the tool frame from the
// mount drawing, the per-pose residuals as bar charts with the inconsistent poses highlighted,
// and the skipped views. Save writes the handeye and tool sections the solve produced into the
// project's calibration file, keeping its other sections, and reloads it.
#include <QWizardPage>

#include "app/gui/wizards/handeye_wizard_state.h"

class QLabel;
class QPushButton;

namespace stria::widgets {
class PlotWidget;
}

namespace stria::gui {

class Workbench;

class HandEyeResultsPage : public QWizardPage {
  Q_OBJECT
 public:
  HandEyeResultsPage(Workbench& workbench, HandEyeWizardState& state, QWidget* parent = nullptr);

  void initializePage() override;
  QString statusText() const;
  QString poseText() const;  // the poses as shown
  widgets::PlotWidget* translationPlot() const { return trans_plot_; }

 public slots:
  void save();

 private:
  void showPoses();
  void showPlots();

  Workbench& workbench_;
  HandEyeWizardState& state_;
  QLabel* poses_ = nullptr;
  QLabel* skipped_ = nullptr;
  QLabel* status_ = nullptr;
  widgets::PlotWidget* trans_plot_ = nullptr;
  widgets::PlotWidget* rot_plot_ = nullptr;
  widgets::PlotWidget* reproj_plot_ = nullptr;
  QPushButton* save_ = nullptr;
};

}  // namespace stria::gui
