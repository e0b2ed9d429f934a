// The tour's wizard screens: camera, galvo, hand-eye + tool, each page after its step, driven
// through the same slots as the buttons (the tour answers the motion confirmations).
#include <QSpinBox>

#include "app/gui/main_window.h"
#include "app/gui/task.h"
#include "app/gui/tour.h"
#include "app/gui/wizards/camera_capture_page.h"
#include "app/gui/wizards/camera_results_page.h"
#include "app/gui/wizards/camera_solve_page.h"
#include "app/gui/wizards/camera_wizard.h"
#include "app/gui/wizards/galvo_wizard.h"
#include "app/gui/wizards/handeye_wizard.h"

namespace stria::gui {

void Tour::addWizardSteps(std::vector<Step>& steps) {
  auto camera = [this] { return qobject_cast<CameraWizard*>(window_.currentWizard()); };
  auto galvo = [this] { return qobject_cast<GalvoWizard*>(window_.currentWizard()); };
  auto handeye = [this] { return qobject_cast<HandEyeWizard*>(window_.currentWizard()); };
  auto shot = [this] { return window_.currentWizard(); };
  auto always = [] { return true; };

  // Camera: board setup, capture (present the board, plan 12 views, run it), solve, results.
  steps.push_back({"02-camera-board", [this] { window_.openCameraWizard(); },
                   [camera] { return camera() != nullptr; }, shot});
  steps.push_back({"03-camera-capture",
                   [camera] {
                     camera()->next();
                     camera()->capturePage()->setAutoCapture(true);
                     camera()->capturePage()->presentBoard();
                   },
                   [camera] {
                     auto* c = camera()->capturePage();
                     return c->viewCount() >= 1 && !c->robotBusy();
                   },
                   shot});
  steps.push_back({"04-camera-plan",
                   [camera] {
                     auto* c = camera()->capturePage();
                     if (auto* views = c->findChild<QSpinBox*>()) views->setValue(12);
                     c->generateViews();
                   },
                   [camera] { return !camera()->capturePage()->robotBusy(); }, shot});
  steps.push_back({"05-camera-captured", [camera] { camera()->capturePage()->runPlan(); },
                   [camera] {
                     auto* c = camera()->capturePage();
                     return !c->robotBusy() && c->viewsDetected();
                   },
                   shot, 300000});
  steps.push_back({"06-camera-solve",
                   [camera] {
                     camera()->next();
                     camera()->solvePage()->solve();
                   },
                   [camera] {
                     auto* t = camera()->solvePage()->task();
                     return t && !t->running();
                   },
                   shot, 180000});
  steps.push_back({"07-camera-results",
                   [camera] {
                     camera()->next();
                     camera()->resultsPage()->save();
                   },
                   always, shot});

  // Galvo: setup with the stripe range found by sweeping, three board poses, solve, results.
  steps.push_back({"08-galvo-setup",
                   [this, camera] {
                     camera()->close();
                     window_.openGalvoWizard();
                   },
                   [galvo] { return galvo() != nullptr; }, shot});
  steps.push_back({"09-galvo-stripe-range",
                   [galvo] {
                     auto s = galvo()->settings();
                     s.board_poses = 3;
                     s.voltage_count = 7;
                     galvo()->setSettings(s);
                     galvo()->setRobotMotionConfirmed(true);  // the tour is the operator
                     galvo()->presentBoard();
                   },
                   [galvo, started = std::make_shared<bool>(false)] {
                     if (galvo()->busy()) return false;
                     if (!*started) {
                       *started = true;
                       galvo()->findStripeRange();
                       return false;
                     }
                     return galvo()->lastStripeRange().has_value();
                   },
                   shot});
  steps.push_back({"09-galvo-capture", [galvo] { galvo()->next(); }, always, shot});
  for (int pose = 0; pose < 3; ++pose)
    steps.push_back({QString("10-galvo-pose-%1").arg(pose + 1),
                     [galvo, pose] {
                       if (pose > 0) galvo()->presentBoard();
                     },
                     [galvo, pose, started = std::make_shared<bool>(false)] {
                       if (galvo()->busy()) return false;
                       if (!*started) {
                         *started = true;
                         galvo()->capturePose();
                         return false;
                       }
                       return galvo()->capturedPoseCount() >= pose + 1;
                     },
                     shot, 180000});
  steps.push_back({"11-galvo-solve",
                   [galvo] {
                     galvo()->next();
                     galvo()->solve();
                   },
                   [galvo] { return !galvo()->busy() && galvo()->lastResult().has_value(); }, shot,
                   180000});
  steps.push_back({"12-galvo-results",
                   [galvo] {
                     galvo()->next();
                     galvo()->save();
                   },
                   [galvo] { return galvo()->saved(); }, shot});

  // Hand-eye + tool: setup, plan around the presented board, run it, solve, results.
  steps.push_back({"13-handeye-setup",
                   [this, galvo] {
                     galvo()->close();
                     window_.openHandEyeWizard();
                   },
                   [handeye] { return handeye() != nullptr; }, shot});
  steps.push_back({"14-handeye-capture",
                   [handeye] {
                     handeye()->setMotionConfirmed(true);
                     handeye()->next();
                     handeye()->presentBoard();
                   },
                   [handeye] { return !handeye()->isBusy(); }, shot});
  steps.push_back({"15-handeye-captured", [handeye] { handeye()->generatePlan(); },
                   [handeye, started = std::make_shared<bool>(false)] {
                     if (handeye()->isBusy()) return false;
                     if (!*started) {
                       *started = true;
                       handeye()->runPlan();
                       return false;
                     }
                     return !handeye()->isRunningPlan() && handeye()->capturedPoses() >= 10;
                   },
                   shot, 400000});
  steps.push_back({"16-handeye-solve",
                   [handeye] {
                     handeye()->next();
                     handeye()->solve();
                   },
                   [handeye] { return !handeye()->isBusy() && handeye()->result().has_value(); },
                   shot, 180000});
  steps.push_back({"17-handeye-results",
                   [handeye] {
                     handeye()->next();
                     handeye()->save();
                   },
                   [handeye] { return handeye()->saved(); }, shot});
  steps.push_back({"18-main-window-calibrated",
                   [handeye] { handeye()->close(); },
                   [this] { return window_.currentWizard() == nullptr; },
                   {}});
}

}  // namespace stria::gui
