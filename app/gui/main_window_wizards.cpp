// MainWindow: opening the calibration wizards (each runs non-modal; the live feed pauses).
#include <QMessageBox>

#include "app/gui/main_window.h"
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

}  // namespace stria::gui
