#include "app/gui/wizards/camera_wizard.h"

#include "app/gui/wizards/camera_board_page.h"
#include "app/gui/wizards/camera_capture_page.h"
#include "app/gui/wizards/camera_results_page.h"
#include "app/gui/wizards/camera_solve_page.h"
#include "app/gui/workbench.h"
#include "core/io/session.h"

namespace stria::gui {

CameraWizard::CameraWizard(Workbench& workbench, QWidget* parent)
    : QWizard(parent), workbench_(workbench) {
  setWindowTitle(tr("Camera calibration"));
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnStartPage);
  setOption(QWizard::HaveHelpButton, false);
  board_page_ = new CameraBoardPage(*this);
  capture_page_ = new CameraCapturePage(*this);
  solve_page_ = new CameraSolvePage(*this);
  results_page_ = new CameraResultsPage(*this);
  setPage(BoardPageId, board_page_);
  setPage(CapturePageId, capture_page_);
  setPage(SolvePageId, solve_page_);
  setPage(ResultsPageId, results_page_);
  setStartId(BoardPageId);
  resize(1280, 900);
}

CameraWizard::~CameraWizard() = default;

std::filesystem::path CameraWizard::cameraDir() const {
  return session_ / session_files::kCameraDir;
}

void CameraWizard::setSetup(const BoardSpec& board, ChessboardDetector detector,
                            const std::filesystem::path& session) {
  const bool changed = board != board_ || session != session_ || detector != detector_;
  board_ = board;
  detector_ = detector;
  session_ = session;
  if (changed) {
    setResult(std::nullopt);
    emit setupChanged();
  }
}

void CameraWizard::setResult(std::optional<ops::CalibrateCameraResult> result) {
  if (!result && !result_) return;
  result_ = std::move(result);
  emit resultChanged();
}

void CameraWizard::reject() {
  // Esc must stop the robot; closing while it moves would leave it running unattended.
  if (capture_page_->robotBusy()) {
    capture_page_->stopRobot();
    return;
  }
  QWizard::reject();
}

}  // namespace stria::gui
