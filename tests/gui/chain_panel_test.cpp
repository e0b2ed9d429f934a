// The chain panel (issue 19): each step's state from the workbench's calibration and session,
// the next step highlighted, stale steps after a camera recalibration, and its buttons opening
// the wizards.
#include "app/gui/chain_panel.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>

#include "app/gui/main_window.h"
#include "app/gui/wizards/camera_wizard.h"
#include "app/gui/workbench.h"
#include "core/io/calibration_file.h"
#include "core/ops/provenance.h"
#include "core/sim/rig.h"
#include "gui/gui_test_support.h"
#include "support/test_support.h"

namespace stria::gui {
namespace {
namespace fs = std::filesystem;

CameraSection camera(double fx) {
  CameraSection c;
  c.model.width = 1280;
  c.model.height = 1024;
  c.model.fx = fx;
  c.model.fy = fx;
  c.model.cx = 640;
  c.model.cy = 512;
  c.rms_px = 0.123;
  c.views_used = 12;
  c.solved_at = "2026-12-21T10:00:00Z";
  c.provenance = ops::newProvenance("zhang", "");
  return c;
}

RigCalibration chain() {
  RigCalibration rig;
  rig.camera = camera(2400);
  rig.galvo = GalvoSection{};
  rig.galvo->model.phi_coeffs = {0.0, 0.05};
  rig.galvo->voltages = {-1, 0, 1};
  rig.galvo->plane_rms_mm = {0.02, 0.02, 0.02};
  rig.galvo->phi_residuals_rad = {0, 0, 0};
  rig.galvo->rms_mm = 0.0456;
  rig.galvo->provenance = ops::newProvenance("paper", "");
  ops::recordInputSection(rig.galvo->provenance, rig, "camera");
  rig.handeye = HandEyeSection{};
  rig.handeye->rms_trans_mm = 0.31;
  rig.tool = ToolSection{};
  ops::stampHandEyeProvenance(rig, &*rig.camera, {}, {}, "", true);
  return rig;
}

QString text(QLabel* label) { return label ? label->text() : QString("(no label)"); }

TEST(ChainPanel, StatesNextStepAndStaleAfterACameraRecalibration) {
  test::TempDir dir("stria-gui-chain");
  fs::create_directories(dir / "session");
  Workbench wb;
  wb.setSessionDir(dir / "session");
  wb.setCalibrationFile(dir / "calibration.yaml");  // not written yet
  ChainPanel panel(wb);
  panel.resize(420, 700);
  panel.show();

  // Nothing calibrated: every step not done, the camera next and the only one to start.
  for (const char* s : {"camera", "laser_planes", "handeye_tool", "scan", "locate", "move"}) {
    ASSERT_NE(panel.button(s), nullptr) << s;
    EXPECT_TRUE(text(panel.stateLabel(s)).contains("Not done")) << s;
  }
  EXPECT_EQ(panel.highlightedStep(), "camera");
  EXPECT_TRUE(panel.button("camera")->isEnabled());
  EXPECT_FALSE(panel.button("laser_planes")->isEnabled());
  EXPECT_FALSE(panel.button("move")->isEnabled());

  // Calibrated: done with the date and the key figure, the scan next.
  writeCalibration(dir / "calibration.yaml", chain());
  wb.reloadCalibration();
  EXPECT_TRUE(text(panel.stateLabel("camera")).contains("Done"));
  EXPECT_TRUE(text(panel.detailLabel("camera")).contains("RMS 0.123 px"))
      << text(panel.detailLabel("camera")).toStdString();
  EXPECT_TRUE(text(panel.detailLabel("camera")).contains("UTC"));
  EXPECT_TRUE(text(panel.detailLabel("laser_planes")).contains("RMS 0.046 mm"))
      << text(panel.detailLabel("laser_planes")).toStdString();
  EXPECT_TRUE(text(panel.stateLabel("handeye_tool")).contains("Done"));
  EXPECT_EQ(panel.highlightedStep(), "scan");
  EXPECT_TRUE(panel.button("scan")->isEnabled());
  EXPECT_FALSE(panel.button("locate")->isEnabled());

  // The camera calibrated again: the planes and the hand-eye were made with the old one.
  RigCalibration rig = readCalibration(dir / "calibration.yaml");
  const QString old_hash = QString::fromStdString(sectionHash(*rig.camera));
  rig.camera = camera(2410);
  writeCalibration(dir / "calibration.yaml", rig);
  wb.reloadCalibration();
  EXPECT_TRUE(text(panel.stateLabel("camera")).contains("Done"));
  for (const char* s : {"laser_planes", "handeye_tool"}) {
    EXPECT_TRUE(text(panel.stateLabel(s)).contains("Stale")) << s;
    const QString why = text(panel.detailLabel(s));
    EXPECT_TRUE(why.contains("camera section changed since it was computed")) << why.toStdString();
    EXPECT_TRUE(why.contains(old_hash)) << why.toStdString();
  }
  EXPECT_EQ(panel.highlightedStep(), "laser_planes");
  EXPECT_FALSE(panel.button("scan")->isEnabled());  // its planes are stale

  QSignalSpy spy(&panel, &ChainPanel::stepRequested);
  panel.button("laser_planes")->click();
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.at(0).at(0).toString(), "laser_planes");
}

TEST(ChainPanel, IsTheMainWindowsHomeAndOpensTheWizards) {
  test::TempDir dir("stria-gui-chain-mw");
  Workbench wb;
  wb.useVirtualRig(sim::builtinPaperRig());
  wb.setSessionDir(dir / "session");
  wb.setCalibrationFile(dir / "session" / "calibration.yaml");
  MainWindow w(wb);
  w.show();
  auto* dock = w.findChild<QDockWidget*>("ChainDock");
  ASSERT_NE(dock, nullptr);
  ASSERT_NE(w.chainPanel(), nullptr);
  EXPECT_EQ(dock->widget(), w.chainPanel());
  EXPECT_EQ(w.chainPanel()->highlightedStep(), "camera");
  w.chainPanel()->button("camera")->click();
  ASSERT_TRUE(test::waitUntil([&] { return w.currentWizard() != nullptr; }, 10000));
  EXPECT_NE(qobject_cast<CameraWizard*>(w.currentWizard()), nullptr);
  w.currentWizard()->close();
  // The closed wizard is deleted later: let that happen before the window goes.
  ASSERT_TRUE(test::waitUntil([&] {
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    return w.currentWizard() == nullptr;
  }));
}

}  // namespace
}  // namespace stria::gui
