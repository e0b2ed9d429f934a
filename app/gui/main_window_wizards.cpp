// MainWindow: opening the calibration wizards (each runs non-modal; the live feed pauses), and
// the chain panel's steps.
#include <QDockWidget>
#include <QMessageBox>

#include "app/gui/main_window.h"
#include "app/gui/target_panel.h"
#if __has_include("app/gui/wizards/camera_wizard.h")
#include "app/gui/wizards/camera_wizard.h"
#define STRIA_HAVE_CAMERA_WIZARD 1
#endif
#if __has_include("app/gui/wizards/galvo_wizard.h")
#include "app/gui/wizards/galvo_wizard.h"
#define STRIA_HAVE_GALVO_WIZARD 1
#endif
#if __has_include("app/gui/wizards/handeye_wizard.h")
#include "app/gui/wizards/handeye_wizard.h"
#define STRIA_HAVE_HANDEYE_WIZARD 1
#endif

namespace stria::gui {

void MainWindow::openCameraWizard() {
#ifdef STRIA_HAVE_CAMERA_WIZARD
  runWizard(new CameraWizard(workbench_, this));
#endif
}
void MainWindow::openGalvoWizard() {
#ifdef STRIA_HAVE_GALVO_WIZARD
  runWizard(new GalvoWizard(workbench_, this));
#endif
}
void MainWindow::openHandEyeWizard() {
#ifdef STRIA_HAVE_HANDEYE_WIZARD
  runWizard(new HandEyeWizard(workbench_, this));
#endif
}

void MainWindow::openChainStep(const QString& step) {
  auto raise = [this](const char* dock) {
    if (auto* d = findChild<QDockWidget*>(dock)) {
      d->show();
      d->raise();
    }
  };
  if (step == "camera") {
    openCameraWizard();
  } else if (step == "laser_planes") {
    openGalvoWizard();
  } else if (step == "handeye_tool") {
    openHandEyeWizard();
  } else if (step == "scan") {
    openScanDialog();
  } else if (step == "locate") {
    raise("TargetDock");
    target_panel_->locatePrism();
  } else if (step == "move") {
    raise("RobotDock");  // the robot panel plans and moves to the located or a taught target
  }
}

}  // namespace stria::gui
