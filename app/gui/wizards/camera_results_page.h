#pragma once
// Camera wizard, page 4: the solved model with standard deviations, RMS, views used and
// rejected, a bar chart of the per-view RMS (outliers in red; clicking a bar shows that view
// with its detected and reprojected corners and selects its thumbnail), and Save, which writes
// the camera section into the workbench's calibration file, keeping its other sections.
#include <QWizardPage>

class QLabel;
class QPushButton;

namespace stria::widgets {
class LiveView;
class PlotWidget;
}  // namespace stria::widgets

namespace stria::gui {

class CameraWizard;

class CameraResultsPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit CameraResultsPage(CameraWizard& wizard);

  void initializePage() override;
  widgets::PlotWidget& plot() const { return *plot_; }
  widgets::LiveView& viewImage() const { return *view_; }
  QString shownView() const { return shown_; }
  QString summaryText() const;
  bool saved() const { return saved_; }

 public slots:
  // Writes the camera section into workbench.calibrationFile() (asks for a file when none is
  // set, and before replacing an existing camera section); reloads the workbench's calibration.
  bool save();
  // Shows the view's image with its detected corners (green) and reprojected corners (cyan).
  void showView(const QString& name);

 private:
  void fill();
  void showStatus(const QString& text, bool error);

  CameraWizard& wizard_;
  QLabel* parameters_;
  QLabel* summary_;
  widgets::PlotWidget* plot_;
  widgets::LiveView* view_;
  QLabel* view_caption_;
  QPushButton* save_;
  QLabel* status_;
  QString shown_;
  bool saved_ = false;
};

}  // namespace stria::gui
