#pragma once
// The galvo (laser plane) calibration wizard (paper 3.1): for m >= 2 board poses a laser-off
// image and laser images at n >= 2 galvo voltages, then one plane per voltage and the galvo model
// (ops::captureGalvoPose, ops::calibrateGalvoFromSession). Pages: setup, capture, solve,
// results. Captures land in SESSION/galvo/pose_NNN as they are taken; existing pose folders are
// resumed; the solve can be run again offline from them.
//
// The main window opens it modeless or modal: `auto* w = new GalvoWizard(workbench, this);
// w->setAttribute(Qt::WA_DeleteOnClose); w->show();`. Saving writes the calibration file's
// galvo section and calls workbench.reloadCalibration() (which emits calibrationChanged).
#include <QWizard>
#include <memory>

#include <optional>

#include "app/gui/wizards/galvo_wizard_state.h"

namespace stria::gui {

class Workbench;
class GalvoBoardPresenter;
class GalvoSetupPage;
class GalvoCapturePage;
class GalvoSolvePage;
class GalvoResultsPage;

class GalvoWizard : public QWizard {
  Q_OBJECT
 public:
  enum PageId { SetupPage, CapturePage, SolvePage, ResultsPage };

  explicit GalvoWizard(Workbench& workbench, QWidget* parent = nullptr);
  ~GalvoWizard() override;

  // State, for the pages and the tests.
  const ops::GalvoWizardSettings& settings() const { return state_.settings; }
  void setSettings(const ops::GalvoWizardSettings& settings);  // updates the setup page's fields
  int capturedPoseCount() const;
  const std::optional<ops::CalibrateGalvoResult>& lastResult() const { return state_.result; }
  const std::optional<ops::StripeRangeResult>& lastStripeRange() const {
    return state_.stripe_range;
  }
  bool busy() const;  // a sweep, capture, solve or robot move is running
  bool robotMoving() const;
  bool saved() const { return state_.saved; }
  // The robot moves only after a confirmation; true skips the question (tests, the tour).
  void setRobotMotionConfirmed(bool confirmed);
  // The live view shows the stripe: laser on at the middle voltage (capture page).
  void setLaserPreview(bool on);

  GalvoSetupPage* setupPage() const { return setup_; }
  GalvoCapturePage* capturePage() const { return capture_; }
  GalvoSolvePage* solvePage() const { return solve_; }
  GalvoResultsPage* resultsPage() const { return results_; }

 public slots:
  void presentBoard();     // virtual rig: the next board pose
  void findStripeRange();  // setup page: sweep, then sets from/to
  void capturePose();      // capture page: one board pose at all voltages
  void cancelCapture();    // cancels a running sweep or capture
  void deletePose(int index);
  void solve();            // solve page: from the session's pose folders
  void save();             // results page: galvo section into the calibration file
  void reject() override;  // Esc / Cancel: stops the robot and running work first

 private:
  Workbench& workbench_;
  GalvoWizardState state_;
  GalvoBoardPresenter* presenter_;
  GalvoSetupPage* setup_;
  GalvoCapturePage* capture_;
  GalvoSolvePage* solve_;
  GalvoResultsPage* results_;
};

}  // namespace stria::gui
