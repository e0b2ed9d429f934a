#pragma once
// The workbench's main window: menus, the Live view and 3D view tabs, docks (devices, robot,
// target, teach, log) and the calibration state in the status bar. It wires widgets to the
// Workbench and to core/ops; the work itself lives in those.
#include <QMainWindow>
#include <QPointer>
#include <map>

#include "app/gui/workbench.h"

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QTabWidget;
class QTimer;

namespace stria::widgets {
class LiveView;
class SceneView;
}  // namespace stria::widgets

namespace stria::gui {

class ChainPanel;
class DevicesPanel;
class LiveFeed;
class LogView;
class RobotPanel;
class TeachPanel;
class ScanDialog;
class TargetPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(Workbench& workbench, QWidget* parent = nullptr);
  ~MainWindow() override;

  widgets::LiveView* liveView() const { return live_view_; }
  widgets::SceneView* sceneView() const { return scene_view_; }
  QTabWidget* tabs() const { return tabs_; }
  TargetPanel* targetPanel() const { return target_panel_; }
  ChainPanel* chainPanel() const { return chain_panel_; }
  ScanDialog* scanDialog() const;
  QAction* action(const QString& name) const;  // menu actions by objectName, for tests and tour
  LiveFeed* liveFeed() const { return feed_; }
  QWidget* currentWizard() const { return wizard_; }  // the open calibration wizard, if any
  void openProjectFileForStartup(const QString& file) { openProjectFile(file); }

 public slots:
  void openCameraWizard();
  void openGalvoWizard();
  void openHandEyeWizard();
  void openScanDialog();
  // A chain panel step: its wizard, the scan dialog, a locate, or the robot panel for a move.
  void openChainStep(const QString& step);
  void openDeviceSettings();  // refused while a wizard or a scan uses the devices
  void showLiveView();
  void show3dView();
  void refreshScene();  // frames, planes, robot, cloud from the workbench's state

 signals:
  void languageChangeRequested(const QString& locale);  // "" = system, "en", "zh_CN"

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void buildDocks();
  void buildCentral();
  void restoreLayout();
  void newProject();
  void openProject();
  void openProjectFile(const QString& file);
  bool saveProject(bool ask_name);
  void chooseSessionFolder();
  void chooseCalibrationFile();
  void importCalibration();
  void exportCalibration();
  void openCloud();
  void exportCloud();
  void updateRecentMenu();
  void updateTitle();
  void updateLiveFeed();
  void onFrame();
  void updateRobot();
  void runWizard(QWidget* wizard);
  std::optional<Pose> displayFromCam() const;  // T_display_cam; display = base with hand-eye

  Workbench& workbench_;
  QTabWidget* tabs_ = nullptr;
  widgets::LiveView* live_view_ = nullptr;
  widgets::SceneView* scene_view_ = nullptr;
  QComboBox* coloring_ = nullptr;
  QComboBox* pick_mode_ = nullptr;
  ChainPanel* chain_panel_ = nullptr;
  DevicesPanel* devices_panel_ = nullptr;
  TargetPanel* target_panel_ = nullptr;
  RobotPanel* robot_panel_ = nullptr;
  TeachPanel* teach_panel_ = nullptr;
  LogView* log_view_ = nullptr;
  QPointer<ScanDialog> scan_dialog_;
  LiveFeed* feed_ = nullptr;
  QTimer* robot_timer_ = nullptr;
  QLabel* robot_status_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  std::map<QString, QAction*> actions_;
  QString project_file_;
  bool wizard_open_ = false;
  QPointer<QWidget> wizard_;
  std::optional<Pose> located_target_;  // display frame
};

}  // namespace stria::gui
