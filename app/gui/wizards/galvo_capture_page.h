#pragma once
// Galvo wizard, page 2: the live image with the stripe, and per board pose: place the board (or
// "Present board" on the virtual rig), then "Capture pose" (ops::captureGalvoPose in a Task: the
// laser-off image, then the galvo steps through the voltages). Pose folders already in the
// session are listed and used; deleting one moves it to SESSION/trash/.
#include <QWizardPage>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "app/gui/wizards/galvo_wizard_state.h"
#include "core/ops/galvo_pose_folders.h"

class QCheckBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace stria::widgets {
class LiveView;
}

namespace stria::gui {

class GalvoBoardPresenter;
class LiveFeed;
class ProgressPanel;
class Task;
class Workbench;

class GalvoCapturePage : public QWizardPage {
  Q_OBJECT
 public:
  GalvoCapturePage(Workbench& workbench, GalvoWizardState& state, GalvoBoardPresenter& presenter,
                   QWidget* parent = nullptr);
  ~GalvoCapturePage() override;
  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override;
  bool validatePage() override { return isComplete(); }  // also for a programmatic next()

  const std::vector<ops::GalvoPoseFolder>& poses() const { return poses_; }
  bool capturing() const;
  QString statusText() const;
  widgets::LiveView* liveView() const { return live_; }

 public slots:
  void capturePose();
  void cancelCapture();
  void deletePose(int index);
  void refreshPoses();
  void setLaserPreview(bool on);
  // The live feed runs only while this page is shown and nothing else uses the camera.
  void startLive();
  void stopLive();

 private:
  void frameArrived();
  void captureFinished(bool ok, bool cancelled, const QString& error);
  void applyLaserPreview();
  void setPreviewDevices(bool on);  // laser on at the middle voltage and the laser exposure
  void updateControls();
  void setStatus(const QString& text, bool error = false);

  Workbench& workbench_;
  GalvoWizardState& state_;
  GalvoBoardPresenter& presenter_;
  widgets::LiveView* live_;
  LiveFeed* feed_;
  QLabel* instructions_;
  QPushButton* present_;
  QPushButton* stop_robot_;
  QCheckBox* preview_;
  QPushButton* capture_;
  ProgressPanel* progress_;
  QListWidget* list_;
  QPushButton* delete_;
  QLabel* status_;
  Task* capture_task_ = nullptr;
  Task* stripe_task_ = nullptr;
  std::shared_ptr<std::vector<cv::Point2f>> stripe_points_;
  std::vector<ops::GalvoPoseFolder> poses_;
  bool live_wanted_ = false;
  std::optional<double> preview_exposure_us_;  // the live exposure while the preview lowers it
};

}  // namespace stria::gui
