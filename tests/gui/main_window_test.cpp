// The main window on the virtual rig: menus, status, and the scan -> cloud -> locate flow driven
// as a user would (park the robot, scan, locate the prism), checked against the rig's truth.
#include <gtest/gtest.h>

#include <QAction>
#include <QCoreApplication>
#include <QMenuBar>
#include <QStatusBar>
#include <QTabWidget>
#include <filesystem>
#include <fstream>

#include "app/gui/calibration_status.h"
#include "app/gui/confirm.h"
#include "app/gui/gui_main.h"
#include "app/gui/live_feed.h"
#include "app/gui/main_window.h"
#include "app/gui/project_file.h"
#include "app/gui/scan_dialog.h"
#include "app/gui/target_panel.h"
#include "app/gui/task.h"
#include "app/gui/workbench.h"
#include "core/devices/robot.h"
#include "core/io/laser_capture.h"
#include "core/ops/calibrate_camera.h"
#include "core/ops/calibrate_galvo.h"
#include "core/ops/simulate.h"
#include "gui/gui_test_support.h"
#include "support/test_support.h"
#include "widgets/scene_view.h"

namespace stria::gui {
namespace {
namespace fs = std::filesystem;

// A camera + galvo calibration solved from a small simulated session (built once per run).
const fs::path& calibrationFile() {
  static test::TempDir dir("stria-gui-calib");
  static const fs::path file = [] {
    ops::SimulateOptions sim;
    sim.rig = sim::builtinPaperRig();
    sim.out_dir = dir / "session";
    sim.camera_views = 12;
    sim.galvo_poses = 3;
    sim.galvo_voltages = 7;
    sim.handeye_poses = 0;
    sim.scan_steps = 0;
    ops::simulate(sim);
    ops::CalibrateCameraOptions cam;
    cam.board = sim.rig.board.spec;
    for (const auto& v : listCaptureViews(sim.out_dir / "camera")) cam.images.push_back(v.image);
    cam.out = dir / "calibration.yaml";
    ops::calibrateCameraFromImages(cam);
    ops::CalibrateGalvoOptions galvo;
    galvo.calib = *cam.out;
    galvo.session = sim.out_dir;
    galvo.out = *cam.out;
    ops::calibrateGalvoFromSession(galvo);
    return *cam.out;
  }();
  return file;
}

struct AutoConfirm {
  AutoConfirm() {
    setConfirmationHandler([](const QString&, const QString&) { return true; });
  }
  ~AutoConfirm() { setConfirmationHandler(nullptr); }
};

TEST(MainWindow, MenusDocksAndStatus) {
  test::TempDir dir("stria-gui-mw");
  Workbench wb;
  wb.useVirtualRig(sim::builtinPaperRig());
  wb.setSessionDir(dir / "session");
  wb.setCalibrationFile(dir / "session" / "calibration.yaml");
  MainWindow w(wb);
  w.show();
  QStringList menus;
  for (QAction* a : w.menuBar()->actions()) menus << a->text().remove('&');
  EXPECT_EQ(menus, (QStringList{"File", "Calibrate", "Scan", "Target", "Robot", "View", "Language",
                                "Help"}));
  for (const char* name :
       {"newProject", "openProject", "saveProject", "importCalibration", "exportCalibration",
        "openCloud", "exportCloud", "cameraWizard", "galvoWizard", "handEyeWizard", "scan",
        "locatePrism", "teachMode", "language_zh_CN"})
    EXPECT_NE(w.action(name), nullptr) << name;
  EXPECT_EQ(w.tabs()->count(), 2);
  const QStringList summary = calibrationSummary(wb.calibration());
  ASSERT_EQ(summary.size(), 4);
  EXPECT_TRUE(summary[0].contains("not calibrated"));
  // The live view receives frames from the virtual camera.
  EXPECT_TRUE(test::waitUntil([&] { return w.liveFeed()->fps() > 0; }, 20000));
}

TEST(MainWindow, ScanShowsTheCloudAndLocatesThePrism) {
  AutoConfirm yes;
  test::TempDir dir("stria-gui-scan");
  const sim::Rig rig = sim::builtinPaperRig();
  Workbench wb;
  wb.useVirtualRig(rig);
  wb.setSessionDir(dir / "session");
  fs::copy_file(calibrationFile(), dir / "calibration.yaml");
  wb.setCalibrationFile(dir / "calibration.yaml");
  ASSERT_TRUE(wb.calibration() && wb.calibration()->galvo);
  MainWindow w(wb);
  w.show();
  // Park the robot out of view as the operator would, then scan.
  w.action("parkRobot")->trigger();
  // (At home the paper rig's robot is already out of view; parking then does not move it.)
  ASSERT_TRUE(test::waitUntil([&] { return !wb.devices().robot->status().moving; }, 60000));
  w.openScanDialog();
  ASSERT_NE(w.scanDialog(), nullptr);
  w.scanDialog()->startScan();
  ASSERT_TRUE(w.scanDialog()->running()) << w.scanDialog()->lastError().toStdString();
  ASSERT_TRUE(w.scanDialog()->task()->wait(240000));
  ASSERT_NE(wb.cloud(), nullptr) << w.scanDialog()->lastError().toStdString();
  EXPECT_GT(wb.cloud()->validCount(), 20000u);
  EXPECT_EQ(wb.cloud()->height, 400);
  // Frames are on disk and indexed, and the cloud file is where the dialog says.
  const auto sweeps = listIndexedFolders(dir / "session" / kScanDir, kScanIndexFile);
  ASSERT_EQ(sweeps.size(), 1u);
  const LaserCaptureIndex scan_index = readLaserCaptureIndex(sweeps[0] / kScanIndexFile);
  EXPECT_EQ(scan_index.files.size(), 400u);
  // Auto exposure is on by default: the dark table made it expose longer than the 0.5 start.
  EXPECT_GT(scan_index.exposure, 0.6);
  EXPECT_TRUE(fs::exists(wb.cloudFile()));
  // The 3D view shows it.
  w.show3dView();
  const QImage image = w.sceneView()->renderToImage();
  EXPECT_GT(test::nonBackgroundPixels(image), 1000);

  w.targetPanel()->locatePrism();
  ASSERT_NE(w.targetPanel()->task(), nullptr);
  ASSERT_TRUE(w.targetPanel()->task()->wait(120000));
  ASSERT_TRUE(w.targetPanel()->lastLocation().has_value());
  // The vertex against the truth, in cam: the ridge end whose end face the camera sees.
  const auto& prism = *std::find_if(rig.objects.begin(), rig.objects.end(),
                                    [](const auto& o) { return o.type == sim::ObjectType::Prism; });
  double best = 1e9;
  for (double sign : {-1.0, 1.0}) {
    const Eigen::Vector3d v =
        prism.T_base_object * Eigen::Vector3d(0, sign * prism.length_mm / 2, prism.height_mm);
    const Eigen::Vector3d v_cam = rig.camera.T_base_cam.inverse() * v;
    best = std::min(best, (w.targetPanel()->lastLocation()->prism->vertex - v_cam).norm());
  }
  EXPECT_LT(best, 1.0);

  // Inspect: a pick on the cloud fits a local plane; "Fit error" colours by distance to it.
  const OrganizedCloud& cloud = *wb.cloud();
  // A point inside a surface: its organized neighbours (+-4 rows and columns) are all valid.
  size_t pick = 0;
  for (int r = cloud.height / 2; r < cloud.height - 4 && !pick; ++r)
    for (int c = 4; c < cloud.width - 4 && !pick; ++c) {
      bool inside = true;
      for (int dr = -4; dr <= 4 && inside; ++dr)
        for (int dc = -4; dc <= 4 && inside; ++dc)
          inside = cloud.valid(cloud.index(r + dr, c + dc));
      if (inside) pick = cloud.index(r, c);
    }
  ASSERT_NE(pick, 0u);
  w.targetPanel()->inspectPick("scan", static_cast<int>(pick), cloud.xyz[pick].cast<double>());
  EXPECT_TRUE(w.targetPanel()->inspectText().contains("Plane fit"))
      << w.targetPanel()->inspectText().toStdString();
  EXPECT_EQ(w.sceneView()->cloudColoring(), widgets::CloudColoring::FitError)
      << w.targetPanel()->inspectText().toStdString();
  EXPECT_EQ(w.sceneView()->colorQuantity(), "Distance to the fitted plane (mm)");
}

TEST(MainWindow, ScanCancelKeepsTheFramesTaken) {
  AutoConfirm yes;
  test::TempDir dir("stria-gui-cancel");
  Workbench wb;
  wb.useVirtualRig(sim::builtinPaperRig());
  wb.setSessionDir(dir / "session");
  fs::copy_file(calibrationFile(), dir / "calibration.yaml");
  wb.setCalibrationFile(dir / "calibration.yaml");
  ScanDialog dialog(wb);
  dialog.show();
  dialog.startScan();
  ASSERT_TRUE(dialog.running());
  ASSERT_TRUE(test::waitUntil(
      [&] {
        const auto s = listIndexedFolders(dir / "session" / kScanDir, kScanIndexFile);
        return !s.empty() && readLaserCaptureIndex(s[0] / kScanIndexFile).files.size() >= 5;
      },
      60000));
  dialog.cancelScan();
  ASSERT_TRUE(dialog.task()->wait(60000));
  EXPECT_EQ(wb.cloud(), nullptr);
  const auto sweeps = listIndexedFolders(dir / "session" / kScanDir, kScanIndexFile);
  ASSERT_EQ(sweeps.size(), 1u);
  const LaserCaptureIndex index = readLaserCaptureIndex(sweeps[0] / kScanIndexFile);
  EXPECT_GE(index.files.size(), 5u);
  EXPECT_LT(index.files.size(), 400u);
  int frames_on_disk = 0;
  for (const auto& e : fs::directory_iterator(sweeps[0]))
    if (e.path().filename().string().rfind("frame_", 0) == 0) ++frames_on_disk;
  EXPECT_EQ(frames_on_disk, static_cast<int>(index.files.size()));
}

TEST(MainWindow, ScanWithoutGalvoCalibrationSaysWhatIsMissing) {
  test::TempDir dir("stria-gui-nocal");
  Workbench wb;
  wb.useVirtualRig(sim::builtinPaperRig());
  wb.setSessionDir(dir / "session");
  wb.setCalibrationFile(dir / "missing.yaml");
  ScanDialog dialog(wb);
  dialog.startScan();
  EXPECT_FALSE(dialog.running());
  EXPECT_TRUE(dialog.lastError().contains("galvo")) << dialog.lastError().toStdString();
}

TEST(ProjectFile, RoundTripAndErrors) {
  test::TempDir dir("stria-gui-project");
  Project p;
  p.session = QString::fromStdString((dir / "session").string());
  p.calibration = QString::fromStdString((dir / "session" / "calibration.yaml").string());
  p.cloud = "/elsewhere/cloud.ply";
  const QString file = QString::fromStdString((dir / "p.stria").string());
  writeProject(file, p);
  const Project q = readProject(file);
  EXPECT_EQ(q.session, p.session);
  EXPECT_EQ(q.calibration, p.calibration);
  EXPECT_EQ(q.cloud, p.cloud);
  EXPECT_EQ(q.rig, "built-in:paper");
  // Paths beside the project are stored relative, so the folder can move.
  std::ofstream(dir / "bad.stria") << "{\"format\": \"other\"}";
  try {
    readProject(QString::fromStdString((dir / "bad.stria").string()));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.stria"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("format"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stria::gui

namespace stria::gui {
namespace {

// Language > 中文 asks for the switch; the window rebuilt after installing the translation
// (what `stria gui` does at runtime) shows Chinese menus; English comes back the same way.
TEST(MainWindow, LanguageSwitchRebuildsTheWindowInChinese) {
  test::TempDir dir("stria-gui-lang");
  Workbench wb;
  wb.useVirtualRig(sim::builtinPaperRig());
  wb.setSessionDir(dir / "session");
  QString requested;
  {
    MainWindow w(wb);
    QObject::connect(&w, &MainWindow::languageChangeRequested,
                     [&](const QString& locale) { requested = locale; });
    w.action("language_zh_CN")->trigger();
  }
  ASSERT_EQ(requested, "zh_CN");
  ASSERT_EQ(installTranslation(requested.toStdString()), "zh_CN");
  {
    MainWindow w(wb);
    const QString file = w.menuBar()->actions().at(0)->text();
    EXPECT_NE(file, "&File");
    EXPECT_TRUE(file.contains(QChar(0x6587))) << file.toStdString();  // 文 of 文件
  }
  ASSERT_EQ(installTranslation("en"), "en");
  MainWindow w(wb);
  EXPECT_EQ(w.menuBar()->actions().at(0)->text(), "&File");
}

}  // namespace
}  // namespace stria::gui
