// The device settings dialog with real backends served in process: an image-folder camera, a
// galvo/laser board (GalvoLaserTcpServer over a VirtualCell's galvo and laser) and a UR
// controller (UrControllerSim over a VirtualCell's robot). OK puts them in use; Test connection
// names a wrong port and changes nothing; the settings persist; Reset returns to the virtual rig;
// the virtual robot's operator actions are disabled with a real robot.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>

#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "app/gui/device_settings_dialog.h"
#include "app/gui/devices_panel.h"
#include "app/gui/main_window.h"
#include "app/gui/workbench.h"
#include "core/devices/device_config_file.h"
#include "core/devices/galvo_laser_server.h"
#include "core/devices/ur_controller_sim.h"
#include "core/sim/rig.h"
#include "gui/gui_test_support.h"
#include "support/test_support.h"

namespace stria::gui {
namespace {
using stria::test::waitUntil;

// The "real" devices: what a lab would have on the network, served from a second virtual cell.
struct ServedCell {
  ServedCell() : rig(sim::builtinPaperRig()), cell(rig), protocol(cell.galvo(), cell.laser()) {
    galvo_server = std::make_unique<devices::GalvoLaserTcpServer>(protocol, 0);
    ur = std::make_unique<devices::UrControllerSim>(cell.robot());
  }
  std::string galvoUrl() const { return "tcp://127.0.0.1:" + std::to_string(galvo_server->port()); }
  sim::Rig rig;
  sim::VirtualCell cell;
  devices::GalvoLaserProtocol protocol;
  std::unique_ptr<devices::GalvoLaserTcpServer> galvo_server;
  std::unique_ptr<devices::UrControllerSim> ur;
};

// A port nobody listens on (bound, then released).
int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof(a);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &size);
  ::close(fd);
  return ntohs(a.sin_port);
}

struct Fixture {
  Fixture() {
    // The settings of this test live in its temporary folder, not in the user's.
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                       QString::fromStdString((dir / "settings").string()));
    QSettings().remove("devices");
    std::filesystem::create_directories(dir / "images");
    for (int i = 0; i < 3; ++i) {
      cv::Mat image(48, 64, CV_8UC1, cv::Scalar(40 * (i + 1)));
      cv::imwrite((dir / "images" / ("frame_" + std::to_string(i) + ".png")).string(), image);
    }
    workbench.useVirtualRig(rig);
  }
  ~Fixture() {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                       QStandardPaths::writableLocation(QStandardPaths::GenericConfigLocation));
  }
  QString folder() const { return QString::fromStdString((dir / "images").string()); }

  // Fills `dialog` with the served devices, the way a user would.
  void fill(DeviceSettingsDialog& dialog, int galvo_port = 0) {
    auto* camera = dialog.findChild<QComboBox*>("cameraBackend");
    camera->setCurrentIndex(camera->findData("folder"));
    dialog.findChild<QLineEdit*>("cameraFolder")->setText(folder());
    auto* galvo = dialog.findChild<QComboBox*>("galvoMode");
    galvo->setCurrentIndex(galvo->findData("tcp"));
    dialog.findChild<QLineEdit*>("galvoHost")->setText("127.0.0.1");
    dialog.findChild<QSpinBox*>("galvoPort")
        ->setValue(galvo_port ? galvo_port : served.galvo_server->port());
    auto* robot = dialog.findChild<QComboBox*>("robotMode");
    robot->setCurrentIndex(robot->findData("ur"));
    dialog.findChild<QLineEdit*>("urHost")->setText("127.0.0.1");
    dialog.findChild<QSpinBox*>("rtdePort")->setValue(served.ur->rtdePort());
    dialog.findChild<QSpinBox*>("secondaryPort")->setValue(served.ur->secondaryPort());
  }
  // Presses OK and waits until the dialog closed or gave up.
  static bool pressOk(DeviceSettingsDialog& dialog) {
    dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    waitUntil([&] { return !dialog.busy(); }, 20000);
    return dialog.result() == QDialog::Accepted;
  }
  static bool test(DeviceSettingsDialog& dialog) {
    QSignalSpy finished(&dialog, &DeviceSettingsDialog::testFinished);
    dialog.findChild<QPushButton*>("testConnection")->click();
    EXPECT_TRUE(waitUntil([&] { return finished.count() > 0; }, 20000));
    return finished.count() > 0 && finished.first().first().toBool();
  }
  void useServedDevices() {
    DeviceSettingsDialog dialog(workbench);
    fill(dialog);
    ASSERT_TRUE(pressOk(dialog)) << dialog.statusText().toStdString();
  }

  test::TempDir dir{"stria-device-settings"};
  sim::Rig rig = sim::builtinPaperRig();
  ServedCell served;
  Workbench workbench;
};

TEST(DeviceSettings, OkPutsTheRealDevicesInUse) {
  Fixture f;
  QSignalSpy changed(&f.workbench, &Workbench::devicesChanged);
  f.useServedDevices();
  EXPECT_EQ(changed.count(), 1);

  const auto d = f.workbench.devices();
  ASSERT_TRUE(d.camera && d.galvo && d.laser && d.robot);
  EXPECT_NE(d.camera->description().find((f.dir / "images").string()), std::string::npos)
      << d.camera->description();
  EXPECT_EQ(d.camera->size().width, 64);
  EXPECT_EQ(f.workbench.deviceConfig().galvo, f.served.galvoUrl());
  EXPECT_EQ(f.workbench.virtualCell(), nullptr);  // every device is real
  EXPECT_NE(f.workbench.backendName().indexOf("image folder"), -1)
      << f.workbench.backendName().toStdString();

  // The galvo and the laser are the served board's.
  d.galvo->setVoltage(1.25);
  EXPECT_NEAR(f.served.cell.galvo().voltage(), 1.25, 1e-6);
  d.laser->setOn(true);
  EXPECT_TRUE(f.served.cell.laser().isOn());

  // The robot is the served controller's, connected, at its joints.
  const devices::RobotStatus st = d.robot->status();
  EXPECT_TRUE(st.connected) << st.error;
  const Eigen::VectorXd q = f.served.cell.robot().status().joints;
  ASSERT_EQ(st.joints.size(), q.size());
  for (int i = 0; i < q.size(); ++i) EXPECT_NEAR(st.joints[i], q[i], 1e-6) << "joint " << i;
}

TEST(DeviceSettings, TestConnectionNamesTheWrongPortAndChangesNothing) {
  Fixture f;
  f.useServedDevices();
  devices::Galvo* galvo_in_use = f.workbench.devices().galvo;

  DeviceSettingsDialog dialog(f.workbench);
  EXPECT_TRUE(Fixture::test(dialog)) << dialog.statusText().toStdString();  // as in use: all OK
  const int wrong = freePort();
  f.fill(dialog, wrong);
  EXPECT_FALSE(Fixture::test(dialog));
  const std::string status = dialog.statusText().toStdString();
  EXPECT_NE(status.find("tcp://127.0.0.1:" + std::to_string(wrong)), std::string::npos) << status;
  EXPECT_NE(status.find("image folder"), std::string::npos) << status;  // the camera answered
  EXPECT_EQ(f.workbench.devices().galvo, galvo_in_use);

  // OK with the wrong port: refused in the dialog, the previous devices stay.
  EXPECT_FALSE(Fixture::pressOk(dialog));
  EXPECT_NE(dialog.statusText().indexOf(QString("127.0.0.1:%1").arg(wrong)), -1);
  EXPECT_EQ(f.workbench.devices().galvo, galvo_in_use);
  EXPECT_EQ(f.workbench.deviceConfig().galvo, f.served.galvoUrl());
  f.workbench.devices().galvo->setVoltage(-0.5);
  EXPECT_NEAR(f.served.cell.galvo().voltage(), -0.5, 1e-6);
}

TEST(DeviceSettings, SettingsPersistAndResetReturnsToTheVirtualRig) {
  Fixture f;
  {
    DeviceSettingsDialog dialog(f.workbench);
    f.fill(dialog);
    dialog.findChild<QDoubleSpinBox*>("maxLinear")->setValue(1000);  // capped, never above
    EXPECT_DOUBLE_EQ(dialog.findChild<QDoubleSpinBox*>("maxLinear")->value(), 250);
    dialog.findChild<QDoubleSpinBox*>("maxLinear")->setValue(120);
    ASSERT_TRUE(Fixture::pressOk(dialog)) << dialog.statusText().toStdString();
  }
  EXPECT_DOUBLE_EQ(f.workbench.devices().robot->speedLimits().max_linear_mm_s, 120);
  const devices::DeviceConfig saved = loadDeviceConfig();
  EXPECT_EQ(saved.camera, "folder:" + f.folder().toStdString());
  EXPECT_EQ(saved.galvo, f.served.galvoUrl());
  EXPECT_EQ(saved.robot, "ur://127.0.0.1:" + std::to_string(f.served.ur->rtdePort()) + ":" +
                             std::to_string(f.served.ur->secondaryPort()));

  // A new workbench (the next start) opens what was remembered; a new dialog shows it.
  Workbench next;
  useRememberedDevices(next, f.rig);
  ASSERT_TRUE(next.hasDevices());
  EXPECT_EQ(next.deviceConfig().galvo, f.served.galvoUrl());
  EXPECT_EQ(next.virtualCell(), nullptr);
  DeviceSettingsDialog shown(next);
  EXPECT_EQ(shown.findChild<QComboBox*>("cameraBackend")->currentData().toString(), "folder");
  EXPECT_EQ(shown.findChild<QLineEdit*>("cameraFolder")->text(), f.folder());
  EXPECT_EQ(shown.findChild<QSpinBox*>("galvoPort")->value(), f.served.galvo_server->port());
  EXPECT_EQ(shown.findChild<QLineEdit*>("urHost")->text(), "127.0.0.1");
  EXPECT_DOUBLE_EQ(shown.findChild<QDoubleSpinBox*>("maxLinear")->value(), 120);

  // Reset: the virtual rig now, and next time.
  shown.findChild<QPushButton*>("resetToVirtualRig")->click();
  ASSERT_NE(next.virtualCell(), nullptr);
  EXPECT_EQ(next.devices().robot, &next.virtualCell()->robot());
  EXPECT_EQ(next.backendName(),
            Workbench::tr("virtual rig '%1'").arg(QString::fromStdString(f.rig.name)));
  EXPECT_EQ(shown.findChild<QComboBox*>("galvoMode")->currentData().toString(), "virtual");
  EXPECT_EQ(loadDeviceConfig().galvo, "virtual");
  EXPECT_EQ(loadDeviceConfig().robot, "virtual");
}

TEST(DeviceSettings, RememberedDevicesThatDoNotOpenFallBackToTheVirtualRig) {
  Fixture f;
  devices::DeviceConfig config;
  const int wrong = freePort();
  config.galvo = "tcp://127.0.0.1:" + std::to_string(wrong);
  saveDeviceConfig(config);
  Workbench workbench;
  useRememberedDevices(workbench, f.rig);
  ASSERT_NE(workbench.virtualCell(), nullptr);
  EXPECT_EQ(workbench.deviceConfig().galvo, "virtual");
  bool warned = false;
  for (const auto& [level, text] : workbench.logHistory())
    warned = warned || (level == LogLevel::Warning &&
                        text.contains(QString("tcp://127.0.0.1:%1").arg(wrong)));
  EXPECT_TRUE(warned);
}

TEST(DeviceSettings, VirtualRobotActionsAreDisabledWithARealRobot) {
  Fixture f;
  DevicesPanel panel(f.workbench);
  auto button = [&](const QString& text) {
    for (QPushButton* b : panel.findChildren<QPushButton*>())
      if (b->text() == text) return b;
    return static_cast<QPushButton*>(nullptr);
  };
  QPushButton* present = button(DevicesPanel::tr("Present board to camera (virtual rig)"));
  QPushButton* park = button(DevicesPanel::tr("Park robot out of view (virtual rig)"));
  ASSERT_TRUE(present && park);
  EXPECT_TRUE(present->isEnabled());
  EXPECT_TRUE(park->isEnabled());
  QSignalSpy settings(&panel, &DevicesPanel::settingsRequested);
  panel.findChild<QPushButton*>("deviceSettings")->click();
  EXPECT_EQ(settings.count(), 1);

  f.useServedDevices();
  EXPECT_FALSE(present->isEnabled());
  EXPECT_FALSE(park->isEnabled());
  EXPECT_FALSE(park->toolTip().isEmpty());
  EXPECT_EQ(f.workbench.virtualRobotCell(), nullptr);

  // A real robot with the virtual camera: the virtual cell exists, its robot is not in use.
  devices::DeviceConfig mixed = f.workbench.deviceConfig();
  mixed.camera = "virtual";
  f.workbench.useDevices(mixed, f.rig);
  EXPECT_NE(f.workbench.virtualCell(), nullptr);
  EXPECT_EQ(f.workbench.virtualRobotCell(), nullptr);
  EXPECT_FALSE(present->isEnabled());
  panel.presentBoard();  // refused quietly: nothing to move
  EXPECT_FALSE(f.workbench.virtualCell()->robot().status().moving);

  f.workbench.useVirtualRig(f.rig);
  EXPECT_TRUE(present->isEnabled());
}

TEST(DeviceSettings, FileMenuEntryOpensTheDialog) {
  Fixture f;
  MainWindow window(f.workbench);
  QAction* action = window.action("deviceSettings");
  ASSERT_NE(action, nullptr);
  action->trigger();
  auto* dialog = window.findChild<DeviceSettingsDialog*>();
  ASSERT_NE(dialog, nullptr);
  EXPECT_TRUE(dialog->isVisible());
  dialog->reject();
}

// Save... writes the form's devices to a devices file (what `stria capture --devices FILE`
// reads) and Load... fills a form from it: the ids, the robot model and the speed limits come
// back; nothing is opened until OK.
TEST(DeviceSettings, DevicesFileSavesAndLoadsTheForm) {
  Fixture f;
  DeviceSettingsDialog dialog(f.workbench);
  f.fill(dialog);
  auto* model = dialog.findChild<QComboBox*>("robotModel");
  model->setCurrentIndex(model->findData("ur10e"));
  dialog.findChild<QDoubleSpinBox*>("maxLinear")->setValue(120);
  dialog.findChild<QDoubleSpinBox*>("maxJoint")->setValue(15);
  // The keep-out volumes: a bad line is refused naming it, then two boxes.
  dialog.findChild<QCheckBox*>("keepOutDeclared")->setChecked(true);
  dialog.findChild<QPlainTextEdit*>("keepOut")->setPlainText("table:0,-600,-100,1500,600");
  EXPECT_THROW(dialog.config(), std::invalid_argument);
  EXPECT_FALSE(Fixture::pressOk(dialog));
  EXPECT_NE(dialog.statusText().indexOf("table:0,-600,-100,1500,600"), -1)
      << dialog.statusText().toStdString();
  dialog.findChild<QPlainTextEdit*>("keepOut")->setPlainText(
      "table:0,-600,-100,1500,600,0\n\nstand:1400,-100,0,1600,100,1800\n");
  dialog.findChild<QDoubleSpinBox*>("keepOutClearance")->setValue(25);
  const devices::DeviceConfig saved = dialog.config();
  ASSERT_EQ(saved.robot_model, "ur10e");
  ASSERT_EQ(saved.ur.workspace.keep_out.boxes.size(), 2u);
  const QString file = QString::fromStdString((f.dir / "cell.yaml").string());
  ASSERT_TRUE(dialog.saveDevicesFile(file)) << dialog.statusText().toStdString();
  EXPECT_NE(dialog.statusText().indexOf(file), -1) << dialog.statusText().toStdString();

  const devices::DeviceConfig read = devices::readDeviceConfig(f.dir / "cell.yaml");
  EXPECT_EQ(read.camera, "folder:" + (f.dir / "images").string());
  EXPECT_EQ(read.galvo, f.served.galvoUrl());
  EXPECT_EQ(read.robot, saved.robot);
  EXPECT_EQ(read.robot_model, "ur10e");
  EXPECT_DOUBLE_EQ(read.ur.speed_limits.max_linear_mm_s, 120);
  EXPECT_DOUBLE_EQ(read.ur.speed_limits.max_joint_deg_s, 15);
  EXPECT_TRUE(read.ur.workspace.keep_out.declared);
  ASSERT_EQ(read.ur.workspace.keep_out.boxes.size(), 2u);
  EXPECT_EQ(read.ur.workspace.keep_out.boxes[1].name, "stand");
  EXPECT_DOUBLE_EQ(read.ur.workspace.keep_out.boxes[1].max.z(), 1800);
  EXPECT_DOUBLE_EQ(read.ur.workspace.keep_out.clearance_mm, 25);

  DeviceSettingsDialog other(f.workbench);  // shows the virtual rig in use
  ASSERT_EQ(other.config().camera, "virtual");
  ASSERT_TRUE(other.loadDevicesFile(file)) << other.statusText().toStdString();
  const devices::DeviceConfig loaded = other.config();
  EXPECT_EQ(loaded.camera, saved.camera);
  EXPECT_EQ(loaded.galvo, saved.galvo);
  EXPECT_EQ(loaded.robot, saved.robot);
  EXPECT_EQ(loaded.robot_model, saved.robot_model);
  EXPECT_DOUBLE_EQ(loaded.ur.speed_limits.max_linear_mm_s, 120);
  EXPECT_DOUBLE_EQ(loaded.ur.speed_limits.max_joint_deg_s, 15);
  EXPECT_TRUE(loaded.ur.workspace.keep_out.declared);
  EXPECT_EQ(loaded.ur.workspace.keep_out.boxes.size(), 2u);
  EXPECT_TRUE(other.findChild<QCheckBox*>("keepOutDeclared")->isChecked());
  EXPECT_EQ(other.findChild<QComboBox*>("cameraBackend")->currentData().toString(), "folder");
  EXPECT_EQ(other.findChild<QLineEdit*>("cameraFolder")->text(), f.folder());
  EXPECT_EQ(other.findChild<QComboBox*>("galvoMode")->currentData().toString(), "tcp");
  EXPECT_EQ(other.findChild<QSpinBox*>("galvoPort")->value(), f.served.galvo_server->port());
  EXPECT_EQ(other.findChild<QLineEdit*>("urHost")->text(), "127.0.0.1");
  EXPECT_EQ(other.findChild<QSpinBox*>("rtdePort")->value(), f.served.ur->rtdePort());
  EXPECT_EQ(other.findChild<QComboBox*>("robotModel")->currentData().toString(), "ur10e");
  EXPECT_NE(other.statusText().indexOf(file), -1);
  EXPECT_NE(f.workbench.virtualCell(), nullptr);  // still the virtual rig: only OK opens them
}

// A devices file that is missing, not one, or cannot be written, and a form that names no valid
// robot: the message names the file and the form stays as it was.
TEST(DeviceSettings, DevicesFileErrorsNameTheFile) {
  Fixture f;
  DeviceSettingsDialog dialog(f.workbench);
  auto path = [&](const std::string& name) {
    return QString::fromStdString((f.dir / name).string());
  };

  const QString missing = path("missing.yaml");
  EXPECT_FALSE(dialog.loadDevicesFile(missing));
  EXPECT_NE(dialog.statusText().indexOf(missing), -1) << dialog.statusText().toStdString();

  const QString other = path("other.yaml");
  std::ofstream(other.toStdString()) << "%YAML:1.0\ncamera: aravis:cam\n";  // no format_version
  EXPECT_FALSE(dialog.loadDevicesFile(other));
  EXPECT_NE(dialog.statusText().indexOf(other), -1) << dialog.statusText().toStdString();
  EXPECT_NE(dialog.statusText().indexOf("format_version"), -1) << dialog.statusText().toStdString();
  EXPECT_EQ(dialog.config().camera, "virtual");  // unchanged

  const QString nowhere = path("other.yaml/cell.yaml");  // under a file: cannot be written
  EXPECT_FALSE(dialog.saveDevicesFile(nowhere));
  EXPECT_NE(dialog.statusText().indexOf(nowhere), -1) << dialog.statusText().toStdString();

  auto* robot = dialog.findChild<QComboBox*>("robotMode");
  robot->setCurrentIndex(robot->findData("ur"));
  dialog.findChild<QLineEdit*>("urHost")->clear();
  const QString cell = path("cell.yaml");
  EXPECT_FALSE(dialog.saveDevicesFile(cell));
  EXPECT_NE(dialog.statusText().indexOf(cell), -1) << dialog.statusText().toStdString();
  EXPECT_NE(dialog.statusText().indexOf("ur://"), -1) << dialog.statusText().toStdString();
  EXPECT_FALSE(std::filesystem::exists(f.dir / "cell.yaml"));
}

// With STRIA_SCREENSHOT_DIR set, the dialog filled with the served devices after a connection
// test (the picture in the docs).
TEST(DeviceSettings, Screenshot) {
  const char* out = std::getenv("STRIA_SCREENSHOT_DIR");
  if (!out) GTEST_SKIP() << "STRIA_SCREENSHOT_DIR not set";
  Fixture f;
  DeviceSettingsDialog dialog(f.workbench);
  f.fill(dialog);
  dialog.findChild<QCheckBox*>("limitWorkspace")->setChecked(true);
  dialog.show();
  EXPECT_TRUE(Fixture::test(dialog));
  dialog.resize(dialog.sizeHint());
  QCoreApplication::processEvents();
  EXPECT_TRUE(dialog.grab().save(QString(out) + "/device-settings.png"));
  // The Aravis page too (for a look; no camera is searched here).
  auto* camera = dialog.findChild<QComboBox*>("cameraBackend");
  camera->setCurrentIndex(camera->findData("aravis"));
  dialog.resize(dialog.sizeHint());
  QCoreApplication::processEvents();
  EXPECT_TRUE(dialog.grab().save(QString(out) + "/device-settings-aravis.png"));
}

}  // namespace
}  // namespace stria::gui
