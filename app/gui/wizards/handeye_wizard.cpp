#include "app/gui/wizards/handeye_wizard.h"

#include "app/gui/wizards/handeye_capture_page.h"
#include "app/gui/wizards/handeye_results_page.h"
#include "app/gui/wizards/handeye_setup_page.h"
#include "app/gui/wizards/handeye_solve_page.h"
#include "app/gui/workbench.h"

namespace stria::gui {

HandEyeWizard::HandEyeWizard(Workbench& workbench, QWidget* parent)
    : QWizard(parent), workbench_(workbench) {
  setWindowTitle(tr("Hand-eye and tool calibration"));
  setWizardStyle(QWizard::ClassicStyle);
  setOption(QWizard::NoBackButtonOnStartPage);
  setup_ = new HandEyeSetupPage(workbench_, state_, this);
  capture_ = new HandEyeCapturePage(workbench_, state_, this);
  solve_ = new HandEyeSolvePage(workbench_, state_, this);
  results_ = new HandEyeResultsPage(workbench_, state_, this);
  setPage(SetupPageId, setup_);
  setPage(CapturePageId, capture_);
  setPage(SolvePageId, solve_);
  setPage(ResultsPageId, results_);
  resize(1400, 900);
}

HandEyeWizard::~HandEyeWizard() { capture_->stopAll(); }

int HandEyeWizard::plannedPoses() const {
  return static_cast<int>(capture_->plan().size()) + capture_->deferredPoses();
}
bool HandEyeWizard::isRunningPlan() const { return capture_->isRunningPlan(); }
bool HandEyeWizard::isBusy() const { return capture_->isBusy() || solve_->isSolving(); }
bool HandEyeWizard::isSolving() const { return solve_->isSolving(); }
void HandEyeWizard::setMotionConfirmed(bool confirmed) { capture_->setMotionConfirmed(confirmed); }

void HandEyeWizard::presentBoard() { capture_->presentBoard(); }
void HandEyeWizard::generatePlan() { capture_->generatePlan(); }
void HandEyeWizard::runPlan() { capture_->runPlan(); }
void HandEyeWizard::stopPlan() { capture_->stopPlan(); }
void HandEyeWizard::captureNow() { capture_->captureNow(); }
void HandEyeWizard::solve() { solve_->solve(); }
void HandEyeWizard::save() { results_->save(); }

void HandEyeWizard::reject() {
  capture_->stopAll();
  QWizard::reject();
}

}  // namespace stria::gui
