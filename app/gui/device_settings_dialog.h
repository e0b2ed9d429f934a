#pragma once
// Device settings: which camera, galvo/laser board and robot the workbench uses (the in-process
// virtual rig or real backends: a devices::DeviceConfig) and their options; a connection test
// that opens each device on a worker thread and reports per device; the configuration
// remembered in QSettings (group "devices") for the next start; and saved to / loaded from a
// devices file (core/devices/device_config_file.h, what `stria capture --devices FILE` reads).
#include <QDialog>
#include <functional>
#include <vector>

#include "app/gui/workbench.h"

class QCheckBox;
class QPlainTextEdit;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace stria::gui {

class Task;

// The configuration remembered in QSettings group "devices" (all virtual when there is none).
devices::DeviceConfig loadDeviceConfig();
void saveDeviceConfig(const devices::DeviceConfig& config);
// Start-up: the remembered devices, or the virtual rig when they do not open (a warning naming
// the device that failed is logged).
void useRememberedDevices(Workbench& workbench, const sim::Rig& rig);

// One device's line in a connection test.
struct DeviceTestResult {
  QString device;  // "Camera", "Galvo + laser", "Robot" (translated)
  bool ok = false;
  QString message;  // what answered, or the error (DeviceError names the device / port)
};
// Opens each real device of `config` on its own in a DeviceSet and closes it again (blocking:
// run it on a worker). Devices flagged in `skip` are not opened (they are open now and take one
// client; the caller reports them).
struct DeviceTestSkip {
  bool camera = false, galvo = false;
};
std::vector<DeviceTestResult> testDevices(const devices::DeviceConfig& config, const sim::Rig& rig,
                                          DeviceTestSkip skip = {});

class DeviceSettingsDialog : public QDialog {
  Q_OBJECT
 public:
  explicit DeviceSettingsDialog(Workbench& workbench, QWidget* parent = nullptr);
  ~DeviceSettingsDialog() override;

  // What the form says (not checked), and filling the form from a configuration.
  devices::DeviceConfig config() const;
  void setConfig(const devices::DeviceConfig& config);
  bool busy() const;           // a test, a camera search or the opening of the devices runs
  QString statusText() const;  // the test results / the last error, as plain text

 public slots:
  void findCameras();        // devices::listCameras() on a worker; fills the device lists
  void testConnection();     // testDevices() on a worker; results in the status area
  void resetToVirtualRig();  // uses (and remembers) the virtual rig now
  void accept() override;    // opens the devices on a worker; closes once they are in use
  // The form's devices to a devices file (camera, galvo, robot, robot model, speed limits), and
  // a devices file into the form (the options a devices file does not hold stay as they are;
  // OK then opens them). False, with the error naming the file in the status area, when the
  // file cannot be written or read or the form names no valid devices.
  bool saveDevicesFile(const QString& file);
  bool loadDevicesFile(const QString& file);

 signals:
  void testFinished(bool all_ok);
  void camerasFound(int count);

 private:
  QWidget* buildCamera();
  QWidget* buildGalvo();
  QWidget* buildRobot();
  void updateVisibility();
  void chooseDevicesFile(bool save);  // QFileDialog, then save/loadDevicesFile
  void setBusy(bool busy, const QString& what = {});
  void showStatus(const QString& html, bool error);
  void run(std::function<void()> work, std::function<void(bool, const QString&)> done);
  void applied(const devices::DeviceConfig& config);
  sim::Rig rig() const;

  Workbench& workbench_;
  Task* task_ = nullptr;
  std::function<void(bool, const QString&)> on_done_;
  bool busy_ = false;

  QComboBox *camera_backend_, *aravis_found_, *v4l2_found_, *trigger_;
  QWidget *aravis_section_, *v4l2_section_, *folder_section_;
  QLabel* camera_info_;
  QLineEdit *aravis_id_, *v4l2_id_, *folder_;
  QSpinBox *packet_size_, *buffers_;
  QCheckBox* packet_resend_;
  QPushButton *find_, *browse_;
  QLabel* find_status_;

  QComboBox *galvo_mode_, *baud_;
  QWidget *tcp_section_, *serial_section_, *board_section_;
  QLabel* galvo_info_;
  QLineEdit *galvo_host_, *serial_device_;
  QSpinBox *galvo_port_, *timeout_, *retries_;
  QDoubleSpinBox *settle_, *vmin_, *vmax_;

  QComboBox* robot_mode_;
  QWidget* ur_section_;
  QLabel *robot_info_, *speed_note_;
  QLineEdit* ur_host_;
  QSpinBox *rtde_port_, *secondary_port_;
  QComboBox* robot_model_;
  QDoubleSpinBox *max_linear_, *max_joint_;
  QCheckBox* limit_workspace_;
  QWidget* workspace_box_;
  QDoubleSpinBox* workspace_[6];  // min x y z, max x y z
  QCheckBox* keep_out_declared_;
  QPlainTextEdit* keep_out_;  // one NAME:xmin,ymin,zmin,xmax,ymax,zmax per line
  QDoubleSpinBox* keep_out_clearance_;

  QLabel* status_;
  QPushButton *test_, *reset_, *ok_, *save_, *load_;
};

}  // namespace stria::gui
