#include "app/gui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <limits>

#include "app/gui/calibration_status.h"
#include "app/gui/chain_panel.h"
#include "app/gui/device_settings_dialog.h"
#include "app/gui/devices_panel.h"
#include "app/gui/live_feed.h"
#include "app/gui/log_dock.h"
#include "app/gui/project_file.h"
#include "app/gui/robot_panel.h"
#include "app/gui/scan_dialog.h"
#include "app/gui/target_panel.h"
#include "app/gui/teach_panel.h"
#include "core/io/camera_export.h"
#include "core/scan/cloud_io.h"
#include "stria/version.h"
#include "widgets/live_view.h"
#include "widgets/scene_view.h"

namespace stria::gui {
namespace fs = std::filesystem;

MainWindow::MainWindow(Workbench& workbench, QWidget* parent)
    : QMainWindow(parent), workbench_(workbench) {
  setObjectName("MainWindow");
  resize(1500, 950);
  feed_ = new LiveFeed(this);
  buildCentral();
  buildDocks();
  buildMenus();
  auto* status = new CalibrationStatus(workbench_, this);
  statusBar()->addWidget(status, 1);
  robot_status_ = new QLabel(this);
  statusBar()->addPermanentWidget(robot_status_);
  robot_timer_ = new QTimer(this);
  robot_timer_->setInterval(200);
  connect(robot_timer_, &QTimer::timeout, this, &MainWindow::updateRobot);
  robot_timer_->start();
  connect(feed_, &LiveFeed::frameReady, this, &MainWindow::onFrame);
  connect(feed_, &LiveFeed::failed, this, [this](const QString& e) {
    workbench_.log(LogLevel::Error, tr("Live view stopped: %1").arg(e));
  });
  connect(&workbench_, &Workbench::calibrationChanged, this, &MainWindow::refreshScene);
  connect(&workbench_, &Workbench::cloudChanged, this, &MainWindow::refreshScene);
  // The live feed grabs on a worker thread: stop it before the devices are released.
  connect(&workbench_, &Workbench::devicesAboutToChange, feed_, &LiveFeed::stop);
  connect(&workbench_, &Workbench::devicesChanged, this, &MainWindow::updateLiveFeed);
  connect(&workbench_, &Workbench::projectChanged, this, &MainWindow::updateTitle);
  restoreLayout();
  updateTitle();
  refreshScene();
  updateLiveFeed();
}

MainWindow::~MainWindow() { feed_->stop(); }

ScanDialog* MainWindow::scanDialog() const { return scan_dialog_; }

QAction* MainWindow::action(const QString& name) const {
  const auto it = actions_.find(name);
  return it == actions_.end() ? nullptr : it->second;
}

void MainWindow::buildCentral() {
  tabs_ = new QTabWidget(this);
  // Live view tab: the camera image with its overlay toggles.
  auto* live = new QWidget(tabs_);
  auto* lv = new QVBoxLayout(live);
  lv->setContentsMargins(0, 0, 0, 0);
  auto* live_bar = new QToolBar(live);
  live_view_ = new widgets::LiveView(live);
  QAction* sat = live_bar->addAction(tr("Saturation"));
  sat->setCheckable(true);
  sat->setChecked(true);
  sat->setToolTip(tr("Paint saturated pixels red"));
  live_view_->setShowSaturation(true);
  connect(sat, &QAction::toggled, live_view_, &widgets::LiveView::setShowSaturation);
  QAction* fit = live_bar->addAction(tr("Fit"));
  connect(fit, &QAction::triggered, live_view_, &widgets::LiveView::fitToWindow);
  QAction* pause = live_bar->addAction(tr("Pause"));
  pause->setCheckable(true);
  pause->setObjectName("livePause");
  connect(pause, &QAction::toggled, this, [this](bool) { updateLiveFeed(); });
  actions_["livePause"] = pause;
  // The live rate: a real camera gives 30-100 frames/s, the virtual rig renders each one.
  auto* rate = new QComboBox(live_bar);
  rate->setObjectName("liveRate");
  rate->setToolTip(tr("Most frames per second the live view grabs"));
  for (const int fps : {5, 10, 15, 30, 60}) rate->addItem(tr("%1 frames/s").arg(fps), fps);
  const int remembered = rate->findData(qRound(LiveFeed::configuredMaxFps()));
  rate->setCurrentIndex(remembered >= 0 ? remembered : rate->findData(30));
  connect(rate, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this, rate](int) {
    const double fps = rate->currentData().toDouble();
    LiveFeed::rememberMaxFps(fps);
    feed_->setMaxFps(fps);
  });
  live_bar->addWidget(rate);
  lv->addWidget(live_bar);
  lv->addWidget(live_view_, 1);
  tabs_->addTab(live, tr("Live view"));

  // 3D view tab.
  auto* scene = new QWidget(tabs_);
  auto* sv = new QVBoxLayout(scene);
  sv->setContentsMargins(0, 0, 0, 0);
  auto* scene_bar = new QToolBar(scene);
  scene_view_ = new widgets::SceneView(scene);
  scene_bar->addWidget(new QLabel(tr(" Colour by "), scene_bar));
  coloring_ = new QComboBox(scene_bar);
  coloring_->addItem(tr("Intensity"), static_cast<int>(widgets::CloudColoring::Intensity));
  coloring_->addItem(tr("Height"), static_cast<int>(widgets::CloudColoring::Height));
  coloring_->addItem(tr("Fit error"), static_cast<int>(widgets::CloudColoring::FitError));
  scene_bar->addWidget(coloring_);
  connect(coloring_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int) {
    scene_view_->setCloudColoring(
        static_cast<widgets::CloudColoring>(coloring_->currentData().toInt()));
  });
  scene_bar->addSeparator();
  connect(scene_bar->addAction(tr("Front")), &QAction::triggered, scene_view_,
          &widgets::SceneView::viewFront);
  connect(scene_bar->addAction(tr("Top")), &QAction::triggered, scene_view_,
          &widgets::SceneView::viewTop);
  connect(scene_bar->addAction(tr("Fit")), &QAction::triggered, scene_view_,
          &widgets::SceneView::viewFit);
  scene_bar->addSeparator();
  scene_bar->addWidget(new QLabel(tr(" Click: "), scene_bar));
  pick_mode_ = new QComboBox(scene_bar);
  pick_mode_->addItem(tr("Inspect"), "inspect");
  pick_mode_->addItem(tr("Teach target"), "teach");
  pick_mode_->setObjectName("pickMode");
  scene_bar->addWidget(pick_mode_);
  sv->addWidget(scene_bar);
  sv->addWidget(scene_view_, 1);
  tabs_->addTab(scene, tr("3D view"));
  setCentralWidget(tabs_);
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int) { updateLiveFeed(); });
}

void MainWindow::buildDocks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* content,
                     Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(content);
    addDockWidget(area, d);
    return d;
  };
  // The home: the calibration chain, in front of the devices and the robot.
  chain_panel_ = new ChainPanel(workbench_, this);
  dock(tr("Calibration chain"), "ChainDock", chain_panel_, Qt::LeftDockWidgetArea);
  connect(chain_panel_, &ChainPanel::stepRequested, this, &MainWindow::openChainStep);
  devices_panel_ = new DevicesPanel(workbench_, this);
  dock(tr("Devices"), "DevicesDock", devices_panel_, Qt::LeftDockWidgetArea);
  connect(devices_panel_, &DevicesPanel::settingsRequested, this, &MainWindow::openDeviceSettings);
  target_panel_ = new TargetPanel(workbench_, this);
  dock(tr("Target"), "TargetDock", target_panel_, Qt::RightDockWidgetArea);
  robot_panel_ = new RobotPanel(workbench_, this);
  dock(tr("Robot"), "RobotDock", robot_panel_, Qt::LeftDockWidgetArea);
  robot_panel_->addStopShortcut(this);  // Esc stops the robot wherever the focus is
  teach_panel_ = new TeachPanel(workbench_, this);
  teach_panel_->setRobotPanel(robot_panel_);
  QDockWidget* teach_dock =
      dock(tr("Taught targets"), "TeachDock", teach_panel_, Qt::RightDockWidgetArea);
  tabifyDockWidget(findChild<QDockWidget*>("TargetDock"), teach_dock);
  log_view_ = new LogView(workbench_, this);
  dock(tr("Log"), "LogDock", log_view_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(findChild<QDockWidget*>("DevicesDock"), findChild<QDockWidget*>("RobotDock"));
  tabifyDockWidget(findChild<QDockWidget*>("DevicesDock"), findChild<QDockWidget*>("ChainDock"));
  findChild<QDockWidget*>("ChainDock")->raise();
  findChild<QDockWidget*>("TargetDock")->raise();

  connect(robot_panel_, &RobotPanel::previewRequested, this,
          [this](std::vector<Eigen::Vector3d> joints, Pose) {
            show3dView();
            scene_view_->setRobotGhost(joints);
            scene_view_->render();
          });
  connect(robot_panel_, &RobotPanel::previewCleared, this, [this] {
    scene_view_->clearRobotGhost();
    scene_view_->render();
  });
  connect(teach_panel_, &TeachPanel::targetTaught, this, [this](int index) {
    const TaughtTarget& t = workbench_.targets().at(index);
    const auto T_base_cam = displayFromCam();
    const Pose T_display_target =
        t.frame == "base" || !T_base_cam ? t.T_target : *T_base_cam * t.T_target;
    scene_view_->setFrame(t.name.toStdString(), T_display_target, 30);
    if (t.frame == "base") robot_panel_->previewTarget(t.T_target);
    scene_view_->render();
  });
  connect(live_view_, &widgets::LiveView::imageClicked, this, [this](double u, double v) {
    if (pick_mode_->currentData().toString() == "teach") teach_panel_->teachFromPixel(u, v);
  });

  connect(scene_view_, &widgets::SceneView::pointPicked, this,
          [this](QString cloud, int index, Eigen::Vector3d point) {
            if (pick_mode_->currentData().toString() == "inspect") {
              target_panel_->inspectPick(cloud, index, point);
              scene_view_->setMarker("pick", point, QColor(255, 220, 0), 2.5);
            } else {
              teach_panel_->teachFromPick(cloud, index, point);
            }
          });
  // "Fit error" colouring: each point's signed distance to the plane fitted at the last pick
  // (in the cloud's own frame; distances do not depend on the frame it is shown in).
  connect(target_panel_, &TargetPanel::planeFitted, this,
          [this](const Eigen::Vector3d& centre, const Eigen::Vector3d& normal) {
            const OrganizedCloud* cloud = workbench_.cloud();
            if (!cloud || !scene_view_->hasCloud("scan")) return;
            std::vector<float> distance(cloud->size(), std::numeric_limits<float>::quiet_NaN());
            for (size_t i = 0; i < cloud->size(); ++i)
              if (cloud->valid(i))
                distance[i] = static_cast<float>(normal.dot(cloud->xyz[i].cast<double>() - centre));
            scene_view_->setCloudScalars("scan", std::move(distance),
                                         tr("Distance to the fitted plane (mm)"));
            coloring_->setCurrentIndex(
                coloring_->findData(static_cast<int>(widgets::CloudColoring::FitError)));
            scene_view_->render();
          });
  connect(target_panel_, &TargetPanel::targetLocated, chain_panel_,
          [this](const Pose&, const Pose&, bool) { chain_panel_->noteTargetLocated(); });
  connect(target_panel_, &TargetPanel::targetLocated, this,
          [this](const Pose& T_cloud_target, const Pose&, bool) {
            // The cloud is shown in the display frame when that is its own frame, or mapped.
            const auto* cloud = workbench_.cloud();
            const auto T_display_cam = displayFromCam();
            Pose T_display_cloud = Pose::Identity();
            if (cloud && cloud->frame == "cam" && T_display_cam) T_display_cloud = *T_display_cam;
            located_target_ = T_display_cloud * T_cloud_target;
            // The located vertex joins the targets list, so the robot panel can move there.
            const auto T_base_cam = displayFromCam();
            TaughtTarget t;
            t.name = tr("prism vertex %1").arg(workbench_.targets().size() + 1);
            t.source = tr("located prism vertex");
            if (cloud && cloud->frame == "base") {
              t.T_target = T_cloud_target;
            } else if (T_base_cam) {
              t.T_target = *T_base_cam * T_cloud_target;
            } else {
              t.T_target = T_cloud_target;
              t.frame = "cam";
            }
            workbench_.addTarget(t);
            refreshScene();
          });
}

void MainWindow::buildMenus() {
  auto add = [this](QMenu* menu, const QString& name, const QString& text,
                    const QKeySequence& key = {}) {
    QAction* a = menu->addAction(text);
    a->setObjectName(name);
    if (!key.isEmpty()) a->setShortcut(key);
    actions_[name] = a;
    return a;
  };
  QMenu* file = menuBar()->addMenu(tr("&File"));
  connect(add(file, "newProject", tr("&New project"), QKeySequence::New), &QAction::triggered, this,
          &MainWindow::newProject);
  connect(add(file, "openProject", tr("&Open project..."), QKeySequence::Open), &QAction::triggered,
          this, &MainWindow::openProject);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  connect(add(file, "saveProject", tr("&Save project"), QKeySequence::Save), &QAction::triggered,
          this, [this] { saveProject(false); });
  connect(add(file, "saveProjectAs", tr("Save project &as..."), QKeySequence::SaveAs),
          &QAction::triggered, this, [this] { saveProject(true); });
  file->addSeparator();
  connect(add(file, "sessionFolder", tr("Session &folder...")), &QAction::triggered, this,
          &MainWindow::chooseSessionFolder);
  connect(add(file, "calibrationFile", tr("&Calibration file...")), &QAction::triggered, this,
          &MainWindow::chooseCalibrationFile);
  connect(add(file, "importCalibration",
              tr("&Import camera calibration (rig YAML, OpenCV YAML, ROS camera_info)...")),
          &QAction::triggered, this, &MainWindow::importCalibration);
  connect(add(file, "exportCalibration",
              tr("&Export camera calibration (OpenCV YAML, ROS camera_info)...")),
          &QAction::triggered, this, &MainWindow::exportCalibration);
  connect(add(file, "deviceSettings", tr("&Device settings...")), &QAction::triggered, this,
          &MainWindow::openDeviceSettings);
  file->addSeparator();
  connect(add(file, "openCloud", tr("Open c&loud (PLY, PCD)...")), &QAction::triggered, this,
          &MainWindow::openCloud);
  connect(add(file, "exportCloud", tr("E&xport cloud (PLY, PCD, XYZ)...")), &QAction::triggered,
          this, &MainWindow::exportCloud);
  file->addSeparator();
  connect(add(file, "quit", tr("&Quit"), QKeySequence::Quit), &QAction::triggered, this,
          &QWidget::close);
  updateRecentMenu();

  QMenu* calibrate = menuBar()->addMenu(tr("&Calibrate"));
  connect(add(calibrate, "cameraWizard", tr("&Camera...")), &QAction::triggered, this,
          &MainWindow::openCameraWizard);
  connect(add(calibrate, "galvoWizard", tr("&Galvo laser planes...")), &QAction::triggered, this,
          &MainWindow::openGalvoWizard);
  connect(add(calibrate, "handEyeWizard", tr("&Hand-eye and tool...")), &QAction::triggered, this,
          &MainWindow::openHandEyeWizard);

  QMenu* scan = menuBar()->addMenu(tr("&Scan"));
  connect(add(scan, "scan", tr("&Scan..."), QKeySequence(Qt::CTRL + Qt::Key_R)),
          &QAction::triggered, this, &MainWindow::openScanDialog);

  QMenu* target = menuBar()->addMenu(tr("&Target"));
  connect(add(target, "locatePrism", tr("&Locate prism")), &QAction::triggered, this, [this] {
    show3dView();
    target_panel_->locatePrism();
  });
  connect(add(target, "inspectMode", tr("&Inspect by clicking")), &QAction::triggered, this,
          [this] {
            show3dView();
            pick_mode_->setCurrentIndex(0);
          });
  connect(add(target, "teachMode", tr("&Teach by clicking")), &QAction::triggered, this, [this] {
    show3dView();
    pick_mode_->setCurrentIndex(1);
  });

  QMenu* robot = menuBar()->addMenu(tr("&Robot"));
  connect(add(robot, "presentBoard", tr("&Present board to camera (virtual rig)")),
          &QAction::triggered, devices_panel_, &DevicesPanel::presentBoard);
  connect(add(robot, "parkRobot", tr("P&ark robot out of view (virtual rig)")), &QAction::triggered,
          devices_panel_, &DevicesPanel::parkRobot);

  view_menu_ = menuBar()->addMenu(tr("&View"));
  connect(add(view_menu_, "liveView", tr("&Live view"), QKeySequence(Qt::CTRL + Qt::Key_1)),
          &QAction::triggered, this, &MainWindow::showLiveView);
  connect(add(view_menu_, "view3d", tr("&3D view"), QKeySequence(Qt::CTRL + Qt::Key_2)),
          &QAction::triggered, this, &MainWindow::show3dView);
  view_menu_->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view_menu_->addAction(d->toggleViewAction());
  view_menu_->addSeparator();
  connect(add(view_menu_, "resetLayout", tr("&Reset layout")), &QAction::triggered, this, [this] {
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
      d->setFloating(false);
      d->show();
    }
  });

  QMenu* language = menuBar()->addMenu(tr("&Language"));
  auto* group = new QActionGroup(language);
  const QString current = QSettings().value("language").toString();
  for (const auto& [locale, text] :
       std::vector<std::pair<QString, QString>>{{"", tr("System default")},
                                                {"en", QStringLiteral("English")},
                                                {"zh_CN", QStringLiteral("中文 (简体)")}}) {
    QAction* a = language->addAction(text);
    a->setCheckable(true);
    a->setChecked(locale == current);
    a->setObjectName("language_" + (locale.isEmpty() ? QString("system") : locale));
    actions_[a->objectName()] = a;
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, locale] { emit languageChangeRequested(locale); });
  }

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  connect(add(help, "about", tr("&About Stria")), &QAction::triggered, this, [this] {
    QMessageBox::about(
        this, tr("About Stria"),
        tr("<h3>Stria %1</h3><p>Line-structured-light robot guidance workbench: camera, galvo "
           "laser planes, hand-eye and tool calibration, scanning, target location and robot "
           "positioning.</p><p>Units: millimetres and degrees. Stria is not a safety controller; "
           "the robot's own safety system must be able to stop it.</p>")
            .arg(kVersion));
  });
}

void MainWindow::restoreLayout() {
  QSettings s;
  if (s.contains("mainwindow/geometry"))
    restoreGeometry(s.value("mainwindow/geometry").toByteArray());
  if (s.contains("mainwindow/state")) restoreState(s.value("mainwindow/state").toByteArray());
  coloring_->setCurrentIndex(s.value("scene/coloring", 0).toInt());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings s;
  s.setValue("mainwindow/geometry", saveGeometry());
  s.setValue("mainwindow/state", saveState());
  s.setValue("scene/coloring", coloring_->currentIndex());
  feed_->stop();
  if (auto d = workbench_.devices(); d.robot) d.robot->stop();
  event->accept();
}

void MainWindow::updateTitle() {
  const QString session = workbench_.sessionDir().empty()
                              ? tr("no session folder")
                              : QString::fromStdString(workbench_.sessionDir().string());
  setWindowTitle(tr("Stria %1 - %2 - %3")
                     .arg(kVersion)
                     .arg(project_file_.isEmpty() ? tr("unsaved project")
                                                  : QFileInfo(project_file_).fileName())
                     .arg(session));
}

void MainWindow::showLiveView() { tabs_->setCurrentIndex(0); }
void MainWindow::show3dView() { tabs_->setCurrentIndex(1); }

void MainWindow::updateLiveFeed() {
  const bool want = workbench_.hasDevices() && tabs_->currentIndex() == 0 && !wizard_open_ &&
                    !(action("livePause") && action("livePause")->isChecked());
  if (want && !feed_->running())
    feed_->start(workbench_.devices().camera, LiveFeed::configuredMaxFps());
  else if (!want && feed_->running())
    feed_->stop();
}

void MainWindow::onFrame() {
  const devices::Frame frame = feed_->latest();
  if (frame.image.empty()) return;
  live_view_->setBitDepth(frame.bit_depth);
  live_view_->setImage(frame.image);
  live_view_->setFrameRate(feed_->shownFps());
  devices_panel_->setLiveFps(feed_->shownFps());
}

void MainWindow::runWizard(QWidget* wizard) {
  // One camera user at a time: the live feed pauses while a wizard captures.
  wizard_open_ = true;
  wizard_ = wizard;
  updateLiveFeed();
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  connect(wizard, &QObject::destroyed, this, [this] {
    wizard_open_ = false;
    updateLiveFeed();
    workbench_.reloadCalibration();
  });
  wizard->show();
}

void MainWindow::openScanDialog() {
  if (!scan_dialog_) {
    scan_dialog_ = new ScanDialog(workbench_, this);
    connect(scan_dialog_, &ScanDialog::cloudUpdated, this, [this](const OrganizedCloud& cloud) {
      const auto T = displayFromCam();
      scene_view_->setCloud("scan",
                            T && cloud.frame == "cam" ? transformCloud(cloud, *T, "base") : cloud);
      scene_view_->render();
    });
    connect(scan_dialog_, &ScanDialog::scanFinished, this,
            [this](bool) { scene_view_->viewFit(); });
  }
  show3dView();
  scan_dialog_->show();
  scan_dialog_->raise();
}

void MainWindow::openDeviceSettings() {
  // Wizards and scans hold the devices while they are open: changing them under their feet
  // would leave them with devices that no longer exist.
  if (wizard_ || (scan_dialog_ && scan_dialog_->isVisible())) {
    QMessageBox::information(this, tr("Device settings"),
                             tr("Close the calibration wizard or the scan dialog first: they use "
                                "the devices."));
    return;
  }
  auto* dialog = new DeviceSettingsDialog(workbench_, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->open();
}

// ---- Project and files -------------------------------------------------------------------

void MainWindow::newProject() {
  project_file_.clear();
  workbench_.setSessionDir({});
  workbench_.setCalibrationFile({});
  workbench_.setTargets({});
  updateTitle();
  chooseSessionFolder();
}

void MainWindow::openProject() {
  const QString file = QFileDialog::getOpenFileName(this, tr("Open project"), {},
                                                    tr("Stria projects (*.stria);;All files (*)"));
  if (!file.isEmpty()) openProjectFile(file);
}

void MainWindow::openProjectFile(const QString& file) {
  try {
    const Project p = readProject(file);
    project_file_ = file;
    workbench_.setSessionDir(p.session.toStdString());
    workbench_.setCalibrationFile(p.calibration.toStdString());
    if (!p.cloud.isEmpty() && QFileInfo::exists(p.cloud))
      workbench_.setCloud(readCloud(p.cloud.toStdString()), p.cloud.toStdString());
    QSettings s;
    QStringList recent = s.value("recentProjects").toStringList();
    recent.removeAll(file);
    recent.prepend(file);
    while (recent.size() > 8) recent.removeLast();
    s.setValue("recentProjects", recent);
    updateRecentMenu();
    updateTitle();
    workbench_.log(LogLevel::Info, tr("Opened project %1").arg(file));
  } catch (const std::exception& e) {
    workbench_.log(LogLevel::Error, QString::fromStdString(e.what()));
    QMessageBox::warning(this, tr("Open project"), QString::fromStdString(e.what()));
  }
}

bool MainWindow::saveProject(bool ask_name) {
  QString file = project_file_;
  if (ask_name || file.isEmpty()) {
    file = QFileDialog::getSaveFileName(this, tr("Save project"), "project.stria",
                                        tr("Stria projects (*.stria)"));
    if (file.isEmpty()) return false;
    if (!file.endsWith(".stria")) file += ".stria";
  }
  Project p;
  if (const auto* rig = workbench_.rig())
    p.rig = rig->source == "built-in" ? "built-in:" + QString::fromStdString(rig->name)
                                      : QString::fromStdString(rig->source);
  p.session = QString::fromStdString(workbench_.sessionDir().string());
  p.calibration = QString::fromStdString(workbench_.calibrationFile().string());
  p.cloud = QString::fromStdString(workbench_.cloudFile().string());
  try {
    writeProject(file, p);
    project_file_ = file;
    updateTitle();
    workbench_.log(LogLevel::Info, tr("Saved project %1").arg(file));
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Save project"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::updateRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value("recentProjects").toStringList();
  for (const QString& f : recent)
    connect(recent_menu_->addAction(f), &QAction::triggered, this,
            [this, f] { openProjectFile(f); });
  recent_menu_->setEnabled(!recent.isEmpty());
}

void MainWindow::chooseSessionFolder() {
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Session folder (captures are written here as they are taken)"),
      QString::fromStdString(workbench_.sessionDir().string()));
  if (dir.isEmpty()) return;
  workbench_.setSessionDir(dir.toStdString());
  if (workbench_.calibrationFile().empty())
    workbench_.setCalibrationFile((fs::path(dir.toStdString()) / "calibration.yaml"));
}

void MainWindow::chooseCalibrationFile() {
  const QString file = QFileDialog::getSaveFileName(
      this, tr("Calibration file (read and written by the calibration steps)"),
      QString::fromStdString(workbench_.calibrationFile().string()), tr("YAML (*.yaml *.yml)"),
      nullptr, QFileDialog::DontConfirmOverwrite);
  if (!file.isEmpty()) workbench_.setCalibrationFile(file.toStdString());
}

void MainWindow::importCalibration() {
  QString filter;
  const QString file = QFileDialog::getOpenFileName(
      this, tr("Import camera calibration"), {},
      tr("Stria rig calibration (*.yaml *.yml);;OpenCV camera YAML (*.yaml *.yml *.xml);;ROS "
         "camera_info (*.yaml *.yml)"),
      &filter);
  if (file.isEmpty()) return;
  try {
    if (filter.startsWith("Stria") || filter == tr("Stria rig calibration (*.yaml *.yml)")) {
      readCalibration(file.toStdString());  // validates before the project switches to it
      workbench_.setCalibrationFile(file.toStdString());
    } else {
      const CameraModel model = filter.contains("ROS") ? readRosCameraInfo(file.toStdString())
                                                       : readOpenCvCameraYaml(file.toStdString());
      if (workbench_.calibrationFile().empty())
        throw std::runtime_error("choose a calibration file first (File > Calibration file)");
      RigCalibration calib = workbench_.calibration().value_or(RigCalibration{});
      CameraSection camera;
      camera.model = model;
      camera.solved_at = utcNowIso8601();
      camera.flags = "imported from " + file.toStdString();
      calib.camera = camera;
      writeCalibration(workbench_.calibrationFile(), calib);
      workbench_.reloadCalibration();
    }
    workbench_.log(LogLevel::Info, tr("Imported %1").arg(file));
  } catch (const std::exception& e) {
    workbench_.log(LogLevel::Error, QString::fromStdString(e.what()));
    QMessageBox::warning(this, tr("Import calibration"), QString::fromStdString(e.what()));
  }
}

void MainWindow::exportCalibration() {
  const auto& calib = workbench_.calibration();
  if (!calib || !calib->camera) {
    QMessageBox::information(this, tr("Export calibration"),
                             tr("The project has no camera calibration yet."));
    return;
  }
  QString filter;
  const QString file = QFileDialog::getSaveFileName(
      this, tr("Export camera calibration"), "camera.yaml",
      tr("OpenCV camera YAML (*.yaml);;ROS camera_info (*.yaml)"), &filter);
  if (file.isEmpty()) return;
  try {
    if (filter.contains("ROS"))
      writeRosCameraInfo(file.toStdString(), calib->camera->model, "stria_camera");
    else
      writeOpenCvCameraYaml(file.toStdString(), calib->camera->model, calib->camera->rms_px);
    workbench_.log(LogLevel::Info, tr("Exported the camera calibration to %1").arg(file));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export calibration"), QString::fromStdString(e.what()));
  }
}

void MainWindow::openCloud() {
  const QString file =
      QFileDialog::getOpenFileName(this, tr("Open cloud"), {}, tr("Point clouds (*.ply *.pcd)"));
  if (file.isEmpty()) return;
  try {
    workbench_.setCloud(readCloud(file.toStdString()), file.toStdString());
    show3dView();
    scene_view_->viewFit();
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Open cloud"), QString::fromStdString(e.what()));
  }
}

void MainWindow::exportCloud() {
  const OrganizedCloud* cloud = workbench_.cloud();
  if (!cloud) {
    QMessageBox::information(this, tr("Export cloud"), tr("No cloud to export: scan first."));
    return;
  }
  const QString file = QFileDialog::getSaveFileName(
      this, tr("Export cloud"), "cloud.ply", tr("PLY (*.ply);;PCD (*.pcd);;ASCII XYZ (*.xyz)"));
  if (file.isEmpty()) return;
  try {
    writeCloud(file.toStdString(), *cloud);
    workbench_.log(LogLevel::Info, tr("Exported the cloud to %1").arg(file));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export cloud"), QString::fromStdString(e.what()));
  }
}

}  // namespace stria::gui
