#pragma once
// The hand-eye + tool calibration wizard (paper 3.2-3.3): setup, pose plan and capture, solve,
// results. Captures go to the session folder as they are taken (handeye/pose_NNN.png + .yaml),
// so the wizard can be closed at any time and resumed, or solved again offline. Open it with
//   auto* w = new stria::gui::HandEyeWizard(workbench, mainWindow);
//   w->setAttribute(Qt::WA_DeleteOnClose);
//   w->show();
// Saving calls workbench.reloadCalibration(), so listeners of Workbench::calibrationChanged see
// the new handeye and tool sections.
#include <QWizard>

#include "app/gui/wizards/handeye_wizard_state.h"

namespace stria::gui {

class HandEyeCapturePage;
class HandEyeResultsPage;
class HandEyeSetupPage;
class HandEyeSolvePage;
class Workbench;

class HandEyeWizard : public QWizard {
  Q_OBJECT
 public:
  enum PageId { SetupPageId, CapturePageId, SolvePageId, ResultsPageId };

  explicit HandEyeWizard(Workbench& workbench, QWidget* parent = nullptr);
  ~HandEyeWizard() override;

  HandEyeSetupPage* setupPage() const { return setup_; }
  HandEyeCapturePage* capturePage() const { return capture_; }
  HandEyeSolvePage* solvePage() const { return solve_; }
  HandEyeResultsPage* resultsPage() const { return results_; }

  // State (tests, the screenshot tour).
  const HandEyeWizardState& state() const { return state_; }
  int capturedPoses() const { return static_cast<int>(state_.captures.size()); }
  int plannedPoses() const;
  bool isRunningPlan() const;
  bool isBusy() const;  // reading, moving, capturing, analysing or solving
  bool isSolving() const;
  const std::optional<ops::CalibrateHandEyeResult>& result() const { return state_.result; }
  bool saved() const { return state_.saved; }
  // Treats robot motion as confirmed (as if the user had said yes to the first move's question).
  void setMotionConfirmed(bool confirmed);

 public slots:
  void presentBoard();
  void generatePlan();
  void runPlan();
  void stopPlan();
  void captureNow();
  void solve();
  void save();
  void reject() override;  // stops any move of ours first

 private:
  Workbench& workbench_;
  HandEyeWizardState state_;
  HandEyeSetupPage* setup_ = nullptr;
  HandEyeCapturePage* capture_ = nullptr;
  HandEyeSolvePage* solve_ = nullptr;
  HandEyeResultsPage* results_ = nullptr;
};

}  // namespace stria::gui
