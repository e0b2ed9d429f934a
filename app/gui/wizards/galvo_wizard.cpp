#include "app/gui/wizards/galvo_wizard.h"

#include "app/gui/wizards/galvo_board_presenter.h"
#include "app/gui/wizards/galvo_capture_page.h"
#include "app/gui/wizards/galvo_results_page.h"
#include "app/gui/wizards/galvo_setup_page.h"
#include "app/gui/wizards/galvo_solve_page.h"
#include "app/gui/workbench.h"

namespace stria::gui {

GalvoWizard::GalvoWizard(Workbench& workbench, QWidget* parent)
    : QWizard(parent), workbench_(workbench) {
  setWindowTitle(tr("Galvo (laser plane) calibration"));
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnLastPage, false);
  presenter_ = new GalvoBoardPresenter(workbench_, this);
  setup_ = new GalvoSetupPage(workbench_, state_, *presenter_, this);
  capture_ = new GalvoCapturePage(workbench_, state_, *presenter_, this);
  solve_ = new GalvoSolvePage(workbench_, state_, this);
  results_ = new GalvoResultsPage(workbench_, state_, this);
  setPage(SetupPage, setup_);
  setPage(CapturePage, capture_);
  setPage(SolvePage, solve_);
  setPage(ResultsPage, results_);
  // The live feed runs only on the capture page (nothing else grabs meanwhile).
  connect(this, &QWizard::currentIdChanged, this, [this](int id) {
    if (id == CapturePage)
      capture_->startLive();
    else
      capture_->stopLive();
  });
  resize(1280, 860);
}

GalvoWizard::~GalvoWizard() {
  capture_->stopLive();
  presenter_->stop();
}

void GalvoWizard::setSettings(const ops::GalvoWizardSettings& settings) {
  setup_->loadSettings(settings);
  capture_->refreshPoses();
}

int GalvoWizard::capturedPoseCount() const { return static_cast<int>(capture_->poses().size()); }

bool GalvoWizard::busy() const {
  return setup_->sweeping() || capture_->capturing() || solve_->solving() || presenter_->moving();
}

bool GalvoWizard::robotMoving() const { return presenter_->moving(); }

void GalvoWizard::setRobotMotionConfirmed(bool confirmed) {
  presenter_->setMotionConfirmed(confirmed);
}

void GalvoWizard::setLaserPreview(bool on) { capture_->setLaserPreview(on); }

void GalvoWizard::presentBoard() { presenter_->present(capturedPoseCount()); }
void GalvoWizard::findStripeRange() { setup_->findStripeRange(); }
void GalvoWizard::capturePose() { capture_->capturePose(); }
void GalvoWizard::cancelCapture() {
  setup_->cancelSweep();
  capture_->cancelCapture();
}
void GalvoWizard::deletePose(int index) { capture_->deletePose(index); }
void GalvoWizard::solve() { solve_->solve(); }
void GalvoWizard::save() { results_->save(); }

void GalvoWizard::reject() {
  presenter_->stop();
  cancelCapture();
  solve_->cancel();
  capture_->stopLive();
  QWizard::reject();
}

}  // namespace stria::gui
