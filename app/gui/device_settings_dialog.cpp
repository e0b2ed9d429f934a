#include "app/gui/device_settings_dialog.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTextDocument>
#include <QVBoxLayout>
#include <memory>

#include "app/gui/task.h"
#include "core/devices/camera_factory.h"
#include "core/devices/device_config_file.h"
#include "core/io/robot_model_file.h"

namespace stria::gui {
namespace {

QString q(const std::string& text) { return QString::fromStdString(text); }
std::string s(const QString& text) { return text.trimmed().toStdString(); }

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}
bool allVirtual(const devices::DeviceConfig& c) {
  return c.camera == "virtual" && c.galvo == "virtual" && c.robot == "virtual";
}

// Keep-out boxes as the dialog's text: one NAME:xmin,ymin,zmin,xmax,ymax,zmax per line.
QString keepOutText(const KeepOut& k) {
  QStringList lines;
  for (const KeepOutBox& b : k.boxes) lines << q(b.toString());
  return lines.join('\n');
}
std::vector<KeepOutBox> parseKeepOutText(const QString& text) {
  std::vector<KeepOutBox> boxes;
  for (const QString& line : text.split('\n', Qt::SkipEmptyParts))
    if (!line.trimmed().isEmpty()) boxes.push_back(KeepOutBox::parse(s(line.trimmed())));
  return boxes;
}

// Everything of a DeviceConfig the dialog edits, as QSettings keys (also used to compare two).
QVariantMap toMap(const devices::DeviceConfig& c) {
  QVariantMap m;
  m["camera"] = q(c.camera);
  m["aravis/trigger"] = c.aravis.trigger == devices::TriggerMode::FreeRun ? "free run" : "software";
  m["aravis/packet_size"] = c.aravis.packet_size;
  m["aravis/packet_resend"] = c.aravis.packet_resend;
  m["aravis/buffers"] = c.aravis.buffers;
  m["galvo"] = q(c.galvo);
  m["galvo/timeout_ms"] = c.galvo_options.timeout_ms;
  m["galvo/retries"] = c.galvo_options.retries;
  m["galvo/settle_ms"] = c.galvo_options.settle_ms;
  m["galvo/voltage_min"] = c.galvo_options.voltage_range.first;
  m["galvo/voltage_max"] = c.galvo_options.voltage_range.second;
  m["robot"] = q(c.robot);
  m["robot/model"] = q(c.robot_model);
  m["robot/max_linear_mm_s"] = c.ur.speed_limits.max_linear_mm_s;
  m["robot/max_joint_deg_s"] = c.ur.speed_limits.max_joint_deg_s;
  static const char* const axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    m[QString("robot/workspace_min_") + axes[i]] = c.ur.workspace.min[i];
    m[QString("robot/workspace_max_") + axes[i]] = c.ur.workspace.max[i];
  }
  const KeepOut& k = c.ur.workspace.keep_out;
  m["robot/keep_out_declared"] = k.declared;
  m["robot/keep_out"] = keepOutText(k);
  m["robot/keep_out_clearance_mm"] = k.clearance_mm;
  return m;
}

devices::DeviceConfig fromMap(const QVariantMap& m) {
  devices::DeviceConfig c;
  auto get = [&](const char* key, const QVariant& fallback) { return m.value(key, fallback); };
  c.camera = s(get("camera", q(c.camera)).toString());
  c.aravis.trigger = get("aravis/trigger", "software").toString() == "free run"
                         ? devices::TriggerMode::FreeRun
                         : devices::TriggerMode::Software;
  c.aravis.packet_size = get("aravis/packet_size", c.aravis.packet_size).toInt();
  c.aravis.packet_resend = get("aravis/packet_resend", c.aravis.packet_resend).toBool();
  c.aravis.buffers = get("aravis/buffers", c.aravis.buffers).toInt();
  c.galvo = s(get("galvo", q(c.galvo)).toString());
  auto& g = c.galvo_options;
  g.timeout_ms = get("galvo/timeout_ms", g.timeout_ms).toInt();
  g.retries = get("galvo/retries", g.retries).toInt();
  g.settle_ms = get("galvo/settle_ms", g.settle_ms).toDouble();
  g.voltage_range.first = get("galvo/voltage_min", g.voltage_range.first).toDouble();
  g.voltage_range.second = get("galvo/voltage_max", g.voltage_range.second).toDouble();
  c.robot = s(get("robot", q(c.robot)).toString());
  c.robot_model = s(get("robot/model", q(c.robot_model)).toString());
  // Never above the defaults (the reduced-speed limits), whatever the settings file says.
  const devices::SpeedLimits cap;
  auto& v = c.ur.speed_limits;
  v.max_linear_mm_s =
      std::min(cap.max_linear_mm_s, get("robot/max_linear_mm_s", v.max_linear_mm_s).toDouble());
  v.max_joint_deg_s =
      std::min(cap.max_joint_deg_s, get("robot/max_joint_deg_s", v.max_joint_deg_s).toDouble());
  static const char* const axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    auto& w = c.ur.workspace;
    w.min[i] = m.value(QString("robot/workspace_min_") + axes[i], w.min[i]).toDouble();
    w.max[i] = m.value(QString("robot/workspace_max_") + axes[i], w.max[i]).toDouble();
  }
  KeepOut& k = c.ur.workspace.keep_out;
  k.declared = m.value("robot/keep_out_declared", false).toBool();
  k.clearance_mm = m.value("robot/keep_out_clearance_mm", k.clearance_mm).toDouble();
  try {
    k.boxes = parseKeepOutText(m.value("robot/keep_out").toString());
  } catch (const std::invalid_argument&) {
    k.declared = false;  // a hand-edited settings file: planning stays refused until fixed
    k.boxes.clear();
  }
  return c;
}

constexpr double kUnbounded = 1e8;  // |workspace| beyond this: no box (the default is +-1e9)

}  // namespace

devices::DeviceConfig loadDeviceConfig() {
  QSettings settings;
  settings.beginGroup("devices");
  QVariantMap m;
  for (const QString& key : settings.allKeys()) m[key] = settings.value(key);
  return fromMap(m);
}

void saveDeviceConfig(const devices::DeviceConfig& config) {
  QSettings settings;
  settings.remove("devices");
  settings.beginGroup("devices");
  const QVariantMap m = toMap(config);
  for (auto it = m.begin(); it != m.end(); ++it) settings.setValue(it.key(), it.value());
}

void useRememberedDevices(Workbench& workbench, const sim::Rig& rig) {
  const devices::DeviceConfig config = loadDeviceConfig();
  if (allVirtual(config)) return workbench.useVirtualRig(rig);
  try {
    workbench.useDevices(config, rig);
  } catch (const std::exception& e) {
    workbench.log(
        LogLevel::Warning,
        DeviceSettingsDialog::tr("The remembered devices did not open (%1); using the virtual rig. "
                                 "File > Device settings... chooses others.")
            .arg(q(e.what())));
    workbench.useVirtualRig(rig);
  }
}

std::vector<DeviceTestResult> testDevices(const devices::DeviceConfig& config, const sim::Rig& rig,
                                          DeviceTestSkip skip) {
  std::vector<DeviceTestResult> results;
  // One device at a time (the others virtual or none), so every device gets its own answer.
  auto probe = [&](const QString& name, const std::string& which, bool skipped,
                   const std::function<void(devices::DeviceConfig&)>& only,
                   const std::function<QString(const devices::DeviceSet&)>& describe) {
    DeviceTestResult r{name, true, {}};
    if (which == "virtual") {
      r.message = DeviceSettingsDialog::tr("virtual rig");
    } else if (which == "none") {
      r.message = DeviceSettingsDialog::tr("none");
    } else if (skipped) {
      r.message = DeviceSettingsDialog::tr("in use now (this device takes one client; it answers)");
    } else {
      devices::DeviceConfig c = config;
      c.camera = "virtual";
      c.galvo = c.robot = "none";
      only(c);
      try {
        const devices::DeviceSet set(c, sim::virtualRigFactory(rig));
        r.message = describe(set);
      } catch (const std::exception& e) {
        r.ok = false;
        r.message = q(e.what());
      }
    }
    results.push_back(r);
  };
  probe(
      DeviceSettingsDialog::tr("Camera"), config.camera, skip.camera,
      [&](devices::DeviceConfig& c) { c.camera = config.camera; },
      [](const devices::DeviceSet& set) {
        const auto* cam = set.camera();
        return DeviceSettingsDialog::tr("OK: %1, %2 x %3")
            .arg(q(cam->description()))
            .arg(cam->size().width)
            .arg(cam->size().height);
      });
  probe(
      DeviceSettingsDialog::tr("Galvo + laser"), config.galvo, skip.galvo,
      [&](devices::DeviceConfig& c) { c.galvo = config.galvo; },
      [](const devices::DeviceSet& set) {
        const auto range = set.galvo()->voltageRange();
        return DeviceSettingsDialog::tr("OK: %1, range %2 .. %3 V")
            .arg(q(set.galvo()->description()))
            .arg(range.first)
            .arg(range.second);
      });
  probe(
      DeviceSettingsDialog::tr("Robot"), config.robot, false,
      [&](devices::DeviceConfig& c) { c.robot = config.robot; },
      [](const devices::DeviceSet& set) {
        const auto st = set.robot()->status();
        return DeviceSettingsDialog::tr("OK: %1, %2")
            .arg(q(set.robot()->description()), q(st.mode));
      });
  return results;
}

// ---- the dialog --------------------------------------------------------------------------

DeviceSettingsDialog::DeviceSettingsDialog(Workbench& workbench, QWidget* parent)
    : QDialog(parent), workbench_(workbench) {
  setWindowTitle(tr("Device settings"));
  setObjectName("DeviceSettingsDialog");
  task_ = new Task(this);
  connect(task_, &Task::finished, this, [this](bool ok, bool, const QString& error) {
    auto done = std::move(on_done_);
    on_done_ = nullptr;
    setBusy(false);
    if (done) done(ok, error);
  });

  auto* layout = new QVBoxLayout(this);
  auto* columns = new QHBoxLayout;
  auto* left = new QVBoxLayout;
  left->addWidget(buildCamera());
  left->addWidget(buildGalvo());
  left->addStretch();
  columns->addLayout(left, 1);
  auto* right = new QVBoxLayout;
  right->addWidget(buildRobot());
  right->addStretch();
  columns->addLayout(right, 1);
  layout->addLayout(columns);

  status_ = new QLabel(this);
  status_->setObjectName("status");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  status_->setMinimumHeight(60);
  status_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  status_->setFrameShape(QFrame::StyledPanel);
  layout->addWidget(status_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  ok_->setToolTip(
      tr("Opens the devices and uses them (the previous ones stay when they do not "
         "open); remembered for the next start."));
  test_ = buttons->addButton(tr("Test connection"), QDialogButtonBox::ActionRole);
  test_->setObjectName("testConnection");
  test_->setToolTip(tr("Opens each device, reports what answered, and closes it again."));
  reset_ = buttons->addButton(tr("Reset to virtual rig"), QDialogButtonBox::ResetRole);
  reset_->setObjectName("resetToVirtualRig");
  save_ = buttons->addButton(tr("Save..."), QDialogButtonBox::ActionRole);
  save_->setObjectName("saveDevicesFile");
  save_->setToolTip(
      tr("Writes these devices (ids, robot model, speed limits) to a devices file, the one "
         "'stria capture --devices FILE' reads."));
  load_ = buttons->addButton(tr("Load..."), QDialogButtonBox::ActionRole);
  load_->setObjectName("loadDevicesFile");
  load_->setToolTip(tr("Fills the form from a devices file; OK then opens the devices."));
  connect(save_, &QPushButton::clicked, this, [this] { chooseDevicesFile(true); });
  connect(load_, &QPushButton::clicked, this, [this] { chooseDevicesFile(false); });
  connect(buttons, &QDialogButtonBox::accepted, this, &DeviceSettingsDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &DeviceSettingsDialog::reject);
  connect(test_, &QPushButton::clicked, this, &DeviceSettingsDialog::testConnection);
  connect(reset_, &QPushButton::clicked, this, &DeviceSettingsDialog::resetToVirtualRig);
  layout->addWidget(buttons);

  setConfig(workbench_.hasDevices() ? workbench_.deviceConfig() : loadDeviceConfig());
  showStatus(tr("In use: %1").arg(workbench_.backendName().toHtmlEscaped()), false);
}

DeviceSettingsDialog::~DeviceSettingsDialog() {
  if (busy_) QApplication::restoreOverrideCursor();
}

namespace {
// A part of a group shown or hidden as one (hidden QFormLayout rows would still take spacing).
QFormLayout* section(QWidget*& widget, QBoxLayout* parent) {
  widget = new QWidget;
  auto* form = new QFormLayout(widget);
  form->setContentsMargins(0, 0, 0, 0);
  parent->addWidget(widget);
  return form;
}
// The labels of every form in `box` as wide as the widest, so the sections line up.
void alignLabels(QWidget* box) {
  std::vector<QWidget*> labels;
  int width = 0;
  for (QFormLayout* form : box->findChildren<QFormLayout*>())
    for (int row = 0; row < form->rowCount(); ++row)
      if (QLayoutItem* item = form->itemAt(row, QFormLayout::LabelRole))
        if (QWidget* label = item->widget()) {
          labels.push_back(label);
          width = std::max(width, label->sizeHint().width());
        }
  for (QWidget* label : labels) label->setMinimumWidth(width);
}
QLabel* infoLabel(const QString& text) {
  auto* label = new QLabel(text);
  label->setWordWrap(true);
  label->setStyleSheet("color: palette(mid);");
  return label;
}
}  // namespace

QWidget* DeviceSettingsDialog::buildCamera() {
  auto* box = new QGroupBox(tr("Camera"), this);
  auto* layout = new QVBoxLayout(box);
  QWidget* top_section = nullptr;
  QFormLayout* top_form = section(top_section, layout);
  auto* top = new QWidget(box);
  auto* tl = new QHBoxLayout(top);
  tl->setContentsMargins(0, 0, 0, 0);
  camera_backend_ = new QComboBox(top);
  camera_backend_->setObjectName("cameraBackend");
  camera_backend_->addItem(tr("Virtual rig"), "virtual");
  camera_backend_->addItem(tr("Aravis (GigE Vision, USB3 Vision)"), "aravis");
  camera_backend_->addItem(tr("V4L2"), "v4l2");
  camera_backend_->addItem(tr("Image folder"), "folder");
  find_ = new QPushButton(tr("Find cameras"), top);
  find_->setObjectName("findCameras");
  tl->addWidget(camera_backend_, 1);
  tl->addWidget(find_);
  top_form->addRow(tr("Backend"), top);
  camera_info_ = infoLabel(tr("The virtual rig's camera renders the scene in process."));
  layout->addWidget(camera_info_);
  find_status_ = new QLabel(box);
  find_status_->setWordWrap(true);
  layout->addWidget(find_status_);

  QFormLayout* af = section(aravis_section_, layout);
  aravis_found_ = new QComboBox(box);
  aravis_id_ = new QLineEdit(box);
  aravis_id_->setObjectName("aravisId");
  aravis_id_->setPlaceholderText(tr("device id, IP address or serial number"));
  trigger_ = new QComboBox(box);
  trigger_->addItem(tr("Software trigger"), "software");
  trigger_->addItem(tr("Free run"), "free run");
  packet_size_ = new QSpinBox(box);
  packet_size_->setRange(0, 16000);
  packet_size_->setSingleStep(500);
  packet_size_->setSpecialValueText(tr("auto"));
  packet_size_->setSuffix(tr(" bytes"));
  packet_size_->setToolTip(tr("GigE packet size; 0 = negotiated with the camera (auto)."));
  packet_resend_ = new QCheckBox(tr("Ask the camera to resend lost packets"), box);
  buffers_ = new QSpinBox(box);
  buffers_->setRange(2, 256);
  af->addRow(tr("Found"), aravis_found_);
  af->addRow(tr("Camera id"), aravis_id_);
  af->addRow(tr("Trigger"), trigger_);
  af->addRow(tr("Packet size"), packet_size_);
  af->addRow(packet_resend_);
  af->addRow(tr("Buffers"), buffers_);

  QFormLayout* vf = section(v4l2_section_, layout);
  v4l2_found_ = new QComboBox(box);
  v4l2_id_ = new QLineEdit(box);
  v4l2_id_->setObjectName("v4l2Id");
  v4l2_id_->setPlaceholderText("/dev/video0");
  vf->addRow(tr("Found"), v4l2_found_);
  vf->addRow(tr("Device"), v4l2_id_);

  QFormLayout* ff_form = section(folder_section_, layout);
  auto* folder_row = new QWidget(box);
  auto* ff = new QHBoxLayout(folder_row);
  ff->setContentsMargins(0, 0, 0, 0);
  folder_ = new QLineEdit(folder_row);
  folder_->setObjectName("cameraFolder");
  folder_->setMinimumWidth(260);
  folder_->setPlaceholderText(tr("folder of images (played back in name order)"));
  browse_ = new QPushButton(tr("Browse..."), folder_row);
  ff->addWidget(folder_, 1);
  ff->addWidget(browse_);
  ff_form->addRow(tr("Folder"), folder_row);

  auto pick = [](QComboBox* found, QLineEdit* id, const QString& scheme) {
    const QString value = found->currentData().toString();
    if (!value.isEmpty()) id->setText(value.mid(scheme.size()));
  };
  connect(aravis_found_, QOverload<int>::of(&QComboBox::activated), this,
          [this, pick] { pick(aravis_found_, aravis_id_, "aravis:"); });
  connect(v4l2_found_, QOverload<int>::of(&QComboBox::activated), this,
          [this, pick] { pick(v4l2_found_, v4l2_id_, "v4l2:"); });
  connect(find_, &QPushButton::clicked, this, &DeviceSettingsDialog::findCameras);
  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Image folder"), folder_->text());
    if (!dir.isEmpty()) folder_->setText(dir);
  });
  connect(camera_backend_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &DeviceSettingsDialog::updateVisibility);
  alignLabels(box);
  return box;
}

QWidget* DeviceSettingsDialog::buildGalvo() {
  auto* box = new QGroupBox(tr("Galvo + laser"), this);
  auto* layout = new QVBoxLayout(box);
  QWidget* top_section = nullptr;
  QFormLayout* top_form = section(top_section, layout);
  galvo_mode_ = new QComboBox(box);
  galvo_mode_->setObjectName("galvoMode");
  galvo_mode_->addItem(tr("Virtual rig"), "virtual");
  galvo_mode_->addItem(tr("None"), "none");
  galvo_mode_->addItem(tr("TCP"), "tcp");
  galvo_mode_->addItem(tr("Serial"), "serial");
  top_form->addRow(tr("Connection"), galvo_mode_);
  galvo_info_ = infoLabel({});
  layout->addWidget(galvo_info_);
  QFormLayout* tf = section(tcp_section_, layout);
  galvo_host_ = new QLineEdit(box);
  galvo_host_->setObjectName("galvoHost");
  galvo_port_ = new QSpinBox(box);
  galvo_port_->setObjectName("galvoPort");
  galvo_port_->setRange(1, 65535);
  tf->addRow(tr("Host"), galvo_host_);
  tf->addRow(tr("Port"), galvo_port_);
  QFormLayout* sf = section(serial_section_, layout);
  serial_device_ = new QLineEdit(box);
  serial_device_->setObjectName("serialDevice");
  serial_device_->setPlaceholderText("/dev/ttyUSB0");
  baud_ = new QComboBox(box);
  for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600})
    baud_->addItem(QString::number(b), b);
  sf->addRow(tr("Device"), serial_device_);
  sf->addRow(tr("Baud"), baud_);
  QFormLayout* of = section(board_section_, layout);

  timeout_ = new QSpinBox(box);
  timeout_->setRange(10, 60000);
  timeout_->setSuffix(tr(" ms"));
  timeout_->setToolTip(tr("Per attempt: the request written and its reply read."));
  retries_ = new QSpinBox(box);
  retries_->setRange(0, 10);
  settle_ = new QDoubleSpinBox(box);
  settle_->setRange(0, 10000);
  settle_->setDecimals(1);
  settle_->setSuffix(tr(" ms"));
  settle_->setToolTip(tr("Wait after the board acknowledges a voltage, before it counts as set."));
  auto* voltage_row = new QWidget(box);
  auto* range = new QHBoxLayout(voltage_row);
  range->setContentsMargins(0, 0, 0, 0);
  vmin_ = new QDoubleSpinBox(voltage_row);
  vmax_ = new QDoubleSpinBox(voltage_row);
  for (QDoubleSpinBox* v : {vmin_, vmax_}) {
    v->setRange(-100, 100);
    v->setDecimals(3);
    v->setSuffix(tr(" V"));
  }
  range->addWidget(vmin_, 1);
  range->addWidget(new QLabel("..", voltage_row));
  range->addWidget(vmax_, 1);
  voltage_row->setToolTip(
      tr("Stria's limits; the range used is their overlap with the "
         "board's own range."));
  of->addRow(tr("Timeout"), timeout_);
  of->addRow(tr("Retries"), retries_);
  of->addRow(tr("Settle time"), settle_);
  of->addRow(tr("Voltage range"), voltage_row);
  connect(galvo_mode_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &DeviceSettingsDialog::updateVisibility);
  alignLabels(box);
  return box;
}

QWidget* DeviceSettingsDialog::buildRobot() {
  auto* box = new QGroupBox(tr("Robot"), this);
  auto* layout = new QVBoxLayout(box);
  QWidget* top_section = nullptr;
  QFormLayout* top_form = section(top_section, layout);
  robot_mode_ = new QComboBox(box);
  robot_mode_->setObjectName("robotMode");
  robot_mode_->addItem(tr("Virtual rig"), "virtual");
  robot_mode_->addItem(tr("None"), "none");
  robot_mode_->addItem(tr("Universal Robots"), "ur");
  top_form->addRow(tr("Connection"), robot_mode_);
  robot_info_ = infoLabel({});
  layout->addWidget(robot_info_);
  QFormLayout* uf = section(ur_section_, layout);
  ur_host_ = new QLineEdit(box);
  ur_host_->setObjectName("urHost");
  ur_host_->setPlaceholderText(tr("controller IP address or host name"));
  rtde_port_ = new QSpinBox(box);
  rtde_port_->setObjectName("rtdePort");
  secondary_port_ = new QSpinBox(box);
  secondary_port_->setObjectName("secondaryPort");
  for (QSpinBox* p : {rtde_port_, secondary_port_}) p->setRange(1, 65535);
  // The arm's description: only used when the controller sends no kinematics of its own, and
  // checked against them when it does (docs/robots.md). A file path may be typed.
  robot_model_ = new QComboBox(box);
  robot_model_->setObjectName("robotModel");
  robot_model_->setEditable(true);
  robot_model_->addItem(tr("From the controller"), QString());
  for (const std::string& name : builtinRobotModelNames())
    if (builtinRobotModel(name).vendor == "universal-robots")
      robot_model_->addItem(q(name), q(name));
  robot_model_->setToolTip(
      tr("Stria plans with the kinematics the controller reports (its calibrated DH table). "
         "A model chosen here is checked against them, and used only when the controller "
         "sends none (UR software before 3.6). A robot description file may be given by path."));
  uf->addRow(tr("Host"), ur_host_);
  uf->addRow(tr("RTDE port"), rtde_port_);
  uf->addRow(tr("Secondary port"), secondary_port_);
  uf->addRow(tr("Robot model"), robot_model_);

  // Speed limits: lower than the reduced-speed defaults only (the spin boxes stop there).
  const devices::SpeedLimits cap;
  max_linear_ = new QDoubleSpinBox(box);
  max_linear_->setObjectName("maxLinear");
  max_linear_->setRange(1, cap.max_linear_mm_s);
  max_linear_->setDecimals(0);
  max_linear_->setSuffix(tr(" mm/s"));
  max_joint_ = new QDoubleSpinBox(box);
  max_joint_->setObjectName("maxJoint");
  max_joint_->setRange(1, cap.max_joint_deg_s);
  max_joint_->setDecimals(1);
  max_joint_->setSuffix(tr(" deg/s"));
  speed_note_ = new QLabel(tr("Reduced speed, at most %1 mm/s and %2 deg/s; Stria is not a "
                              "safety controller: the robot's own safety system must stop it.")
                               .arg(cap.max_linear_mm_s)
                               .arg(cap.max_joint_deg_s),
                           box);
  speed_note_->setWordWrap(true);
  speed_note_->setStyleSheet("color: #8a6d00;");
  uf->addRow(tr("Max linear speed"), max_linear_);
  uf->addRow(tr("Max joint speed"), max_joint_);
  uf->addRow(speed_note_);
  limit_workspace_ = new QCheckBox(tr("Limit the workspace (box in the base frame)"), box);
  limit_workspace_->setObjectName("limitWorkspace");
  uf->addRow(limit_workspace_);
  workspace_box_ = new QWidget(box);
  auto* grid = new QGridLayout(workspace_box_);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->addWidget(new QLabel("x"), 0, 1, Qt::AlignCenter);
  grid->addWidget(new QLabel("y"), 0, 2, Qt::AlignCenter);
  grid->addWidget(new QLabel("z"), 0, 3, Qt::AlignCenter);
  grid->addWidget(new QLabel(tr("min")), 1, 0);
  grid->addWidget(new QLabel(tr("max")), 2, 0);
  for (int i = 0; i < 6; ++i) {
    workspace_[i] = new QDoubleSpinBox(workspace_box_);
    workspace_[i]->setRange(-5000, 5000);
    workspace_[i]->setDecimals(0);
    workspace_[i]->setSuffix(tr(" mm"));
    workspace_[i]->setSingleStep(50);
    grid->addWidget(workspace_[i], 1 + i / 3, 1 + i % 3);
  }
  uf->addRow(workspace_box_);
  keep_out_declared_ = new QCheckBox(
      tr("Keep-out volumes declared (planned moves keep the board out of them)"), box);
  keep_out_declared_->setObjectName("keepOutDeclared");
  keep_out_declared_->setToolTip(
      tr("The table, fixtures and stands near the robot, as boxes in the robot base frame. The "
         "camera and hand-eye pose plans refuse to plan for a real robot until they are "
         "declared; declared and empty means nothing is near."));
  uf->addRow(keep_out_declared_);
  keep_out_ = new QPlainTextEdit(box);
  keep_out_->setObjectName("keepOut");
  keep_out_->setPlaceholderText(
      tr("one box per line, mm in the base frame, e.g.\n"
         "table:0,-600,-100,1500,600,0"));
  keep_out_->setFixedHeight(keep_out_->fontMetrics().lineSpacing() * 4 + 12);
  uf->addRow(tr("Keep-out boxes"), keep_out_);
  keep_out_clearance_ = new QDoubleSpinBox(box);
  keep_out_clearance_->setObjectName("keepOutClearance");
  keep_out_clearance_->setRange(0, 500);
  keep_out_clearance_->setDecimals(0);
  keep_out_clearance_->setSuffix(tr(" mm"));
  uf->addRow(tr("Clearance"), keep_out_clearance_);
  connect(robot_mode_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &DeviceSettingsDialog::updateVisibility);
  connect(limit_workspace_, &QCheckBox::toggled, this, &DeviceSettingsDialog::updateVisibility);
  alignLabels(box);
  return box;
}

void DeviceSettingsDialog::updateVisibility() {
  const QString camera = camera_backend_->currentData().toString();
  const bool aravis = camera == "aravis", v4l2 = camera == "v4l2";
  find_->setVisible(aravis || v4l2);
  find_status_->setVisible((aravis || v4l2) && !find_status_->text().isEmpty());
  camera_info_->setVisible(camera == "virtual");
  aravis_section_->setVisible(aravis);
  v4l2_section_->setVisible(v4l2);
  folder_section_->setVisible(camera == "folder");

  const QString galvo = galvo_mode_->currentData().toString();
  const bool board = galvo == "tcp" || galvo == "serial";
  galvo_info_->setText(galvo == "virtual" ? tr("The virtual rig's galvo and laser.")
                                          : tr("No galvo/laser board: no scans, no galvo "
                                               "calibration."));
  galvo_info_->setVisible(!board);
  tcp_section_->setVisible(galvo == "tcp");
  serial_section_->setVisible(galvo == "serial");
  board_section_->setVisible(board);

  const QString robot = robot_mode_->currentData().toString();
  const bool ur = robot == "ur";
  robot_info_->setText(robot == "virtual"
                           ? tr("The virtual rig's robot.")
                           : tr("No robot: the camera and the galvo work on their own."));
  robot_info_->setVisible(!ur);
  ur_section_->setVisible(ur);
  workspace_box_->setEnabled(limit_workspace_->isChecked());
}

devices::DeviceConfig DeviceSettingsDialog::config() const {
  devices::DeviceConfig c;
  const QString camera = camera_backend_->currentData().toString();
  if (camera == "aravis")
    c.camera = "aravis:" + s(aravis_id_->text());
  else if (camera == "v4l2")
    c.camera = "v4l2:" + s(v4l2_id_->text());
  else if (camera == "folder")
    c.camera = "folder:" + s(folder_->text());
  c.aravis.trigger = trigger_->currentData().toString() == "free run"
                         ? devices::TriggerMode::FreeRun
                         : devices::TriggerMode::Software;
  c.aravis.packet_size = packet_size_->value();
  c.aravis.packet_resend = packet_resend_->isChecked();
  c.aravis.buffers = buffers_->value();

  const QString galvo = galvo_mode_->currentData().toString();
  if (galvo == "none")
    c.galvo = "none";
  else if (galvo == "tcp")
    c.galvo = "tcp://" + s(galvo_host_->text()) + ":" + std::to_string(galvo_port_->value());
  else if (galvo == "serial")
    c.galvo = "serial://" + s(serial_device_->text()) + "?baud=" + s(baud_->currentText());
  c.galvo_options.timeout_ms = timeout_->value();
  c.galvo_options.retries = retries_->value();
  c.galvo_options.settle_ms = settle_->value();
  c.galvo_options.voltage_range = {vmin_->value(), vmax_->value()};

  const QString robot = robot_mode_->currentData().toString();
  if (robot == "none")
    c.robot = "none";
  else if (robot == "ur")
    c.robot = "ur://" + s(ur_host_->text()) + ":" + std::to_string(rtde_port_->value()) + ":" +
              std::to_string(secondary_port_->value());
  if (robot == "ur") {
    // The typed text when it is not one of the items (a file path); "" = from the controller.
    const int i = robot_model_->findText(robot_model_->currentText());
    c.robot_model =
        i >= 0 ? s(robot_model_->itemData(i).toString()) : s(robot_model_->currentText());
  }
  c.ur.speed_limits.max_linear_mm_s = max_linear_->value();
  c.ur.speed_limits.max_joint_deg_s = max_joint_->value();
  if (limit_workspace_->isChecked())
    for (int i = 0; i < 3; ++i) {
      c.ur.workspace.min[i] = workspace_[i]->value();
      c.ur.workspace.max[i] = workspace_[3 + i]->value();
    }
  KeepOut& k = c.ur.workspace.keep_out;
  k.declared = keep_out_declared_->isChecked();
  k.clearance_mm = keep_out_clearance_->value();
  if (k.declared) k.boxes = parseKeepOutText(keep_out_->toPlainText());  // throws naming the line
  return c;
}

void DeviceSettingsDialog::setConfig(const devices::DeviceConfig& c) {
  auto select = [](QComboBox* combo, const QVariant& data) {
    combo->setCurrentIndex(std::max(0, combo->findData(data)));
  };
  const QString camera = q(c.camera);
  if (camera == "virtual") {
    select(camera_backend_, "virtual");
  } else if (camera.startsWith("v4l2:")) {
    select(camera_backend_, "v4l2");
    v4l2_id_->setText(camera.mid(5));
  } else if (camera.startsWith("folder:")) {
    select(camera_backend_, "folder");
    folder_->setText(camera.mid(7));
  } else {
    select(camera_backend_, "aravis");
    aravis_id_->setText(camera.startsWith("aravis:") ? camera.mid(7) : camera);
  }
  select(trigger_, c.aravis.trigger == devices::TriggerMode::FreeRun ? "free run" : "software");
  packet_size_->setValue(c.aravis.packet_size);
  packet_resend_->setChecked(c.aravis.packet_resend);
  buffers_->setValue(c.aravis.buffers);

  galvo_host_->setText("127.0.0.1");
  galvo_port_->setValue(5020);
  select(baud_, 115200);
  if (c.galvo == "virtual" || c.galvo == "none") {
    select(galvo_mode_, q(c.galvo));
  } else if (startsWith(c.galvo, "tcp://")) {
    select(galvo_mode_, "tcp");
    const QString rest = q(c.galvo.substr(6));
    const int colon = rest.lastIndexOf(':');
    galvo_host_->setText(colon < 0 ? rest : rest.left(colon));
    if (colon >= 0) galvo_port_->setValue(rest.mid(colon + 1).toInt());
  } else {
    select(galvo_mode_, "serial");
    QString rest = q(startsWith(c.galvo, "serial://") ? c.galvo.substr(9) : c.galvo);
    const int query = rest.indexOf("?baud=");
    if (query >= 0) {
      select(baud_, rest.mid(query + 6).toInt());
      rest = rest.left(query);
    }
    serial_device_->setText(rest);
  }
  timeout_->setValue(c.galvo_options.timeout_ms);
  retries_->setValue(c.galvo_options.retries);
  settle_->setValue(c.galvo_options.settle_ms);
  vmin_->setValue(c.galvo_options.voltage_range.first);
  vmax_->setValue(c.galvo_options.voltage_range.second);

  const devices::UrAddress defaults;
  rtde_port_->setValue(defaults.rtde_port);
  secondary_port_->setValue(defaults.secondary_port);
  if (c.robot == "virtual" || c.robot == "none") {
    select(robot_mode_, q(c.robot));
  } else {
    select(robot_mode_, "ur");
    try {
      const devices::UrAddress a = devices::parseUrAddress(c.robot);
      ur_host_->setText(q(a.host));
      rtde_port_->setValue(a.rtde_port);
      secondary_port_->setValue(a.secondary_port);
    } catch (const std::exception&) {
      ur_host_->setText(q(c.robot));  // shown as is; check() names what is wrong
    }
  }
  if (c.robot_model.empty()) {
    robot_model_->setCurrentIndex(0);
  } else if (const int i = robot_model_->findData(q(c.robot_model)); i >= 0) {
    robot_model_->setCurrentIndex(i);
  } else {
    robot_model_->setEditText(q(c.robot_model));
  }
  max_linear_->setValue(c.ur.speed_limits.max_linear_mm_s);
  max_joint_->setValue(c.ur.speed_limits.max_joint_deg_s);
  const auto& w = c.ur.workspace;
  const bool limited =
      w.min.cwiseAbs().maxCoeff() < kUnbounded && w.max.cwiseAbs().maxCoeff() < kUnbounded;
  limit_workspace_->setChecked(limited);
  for (int i = 0; i < 3; ++i) {
    workspace_[i]->setValue(limited ? w.min[i] : -1000);
    workspace_[3 + i]->setValue(limited ? w.max[i] : 1000);
  }
  keep_out_declared_->setChecked(w.keep_out.declared);
  keep_out_->setPlainText(keepOutText(w.keep_out));
  keep_out_clearance_->setValue(w.keep_out.clearance_mm);
  updateVisibility();
}

bool DeviceSettingsDialog::busy() const { return busy_; }

QString DeviceSettingsDialog::statusText() const {
  QTextDocument doc;
  doc.setHtml(status_->text());
  return doc.toPlainText();
}

sim::Rig DeviceSettingsDialog::rig() const {
  return workbench_.rig() ? *workbench_.rig() : sim::builtinPaperRig();
}

void DeviceSettingsDialog::setBusy(bool busy, const QString& what) {
  busy_ = busy;
  for (QWidget* w : std::initializer_list<QWidget*>{test_, reset_, ok_, find_, save_, load_})
    w->setEnabled(!busy);
  if (busy) {
    showStatus(what.toHtmlEscaped(), false);
    QApplication::setOverrideCursor(Qt::BusyCursor);
  } else {
    QApplication::restoreOverrideCursor();
  }
}

void DeviceSettingsDialog::showStatus(const QString& html, bool error) {
  status_->setStyleSheet(error ? "color: #c62828;" : QString());
  status_->setText(html);
}

void DeviceSettingsDialog::run(std::function<void()> work,
                               std::function<void(bool, const QString&)> done) {
  on_done_ = std::move(done);
  task_->start([work = std::move(work)](const Progress&) { work(); });
}

void DeviceSettingsDialog::findCameras() {
  if (busy_) return;
  auto found = std::make_shared<std::vector<devices::CameraInfo>>();
  setBusy(true, tr("Looking for cameras..."));
  run([found] { *found = devices::listCameras(); },
      [this, found](bool ok, const QString& error) {
        aravis_found_->clear();
        v4l2_found_->clear();
        for (const devices::CameraInfo& c : *found) {
          QString text = q(c.vendor + " " + c.model).trimmed();
          if (!c.serial.empty()) text += tr(", serial %1").arg(q(c.serial));
          if (!c.address.empty()) text += " (" + q(c.address) + ")";
          (c.backend == "v4l2" ? v4l2_found_ : aravis_found_)->addItem(text, q(c.id));
        }
        // The first camera found fills an empty id (the common one-camera case).
        if (aravis_id_->text().isEmpty() && aravis_found_->count() > 0)
          aravis_id_->setText(aravis_found_->itemData(0).toString().mid(7));
        if (v4l2_id_->text().isEmpty() && v4l2_found_->count() > 0)
          v4l2_id_->setText(v4l2_found_->itemData(0).toString().mid(5));
        const QString text = ok ? tr("%1 camera(s) found").arg(found->size())
                                : tr("Camera search failed: %1").arg(error);
        find_status_->setText(text);
        showStatus(text.toHtmlEscaped(), !ok);
        updateVisibility();
        emit camerasFound(static_cast<int>(found->size()));
      });
}

void DeviceSettingsDialog::testConnection() {
  if (busy_) return;
  devices::DeviceConfig c;
  try {
    c = config();
    c.check();
  } catch (const std::exception& e) {
    showStatus(q(e.what()).toHtmlEscaped(), true);
    emit testFinished(false);
    return;
  }
  // Devices open now that take one client answer through the workbench, not a second open.
  DeviceTestSkip skip;
  const devices::DeviceConfig& now = workbench_.deviceConfig();
  if (workbench_.hasDevices()) {
    devices::DeviceConfig camera_only = c, galvo_only = c;
    camera_only.galvo = "none";
    galvo_only.camera = "virtual";
    skip.camera = sharesExclusiveDevice(now, camera_only);
    skip.galvo = sharesExclusiveDevice(now, galvo_only);
  }
  auto results = std::make_shared<std::vector<DeviceTestResult>>();
  setBusy(true, tr("Testing the connections..."));
  run([results, c, rig = rig(), skip] { *results = testDevices(c, rig, skip); },
      [this, results](bool ok, const QString& error) {
        bool all_ok = ok;
        QStringList lines;
        for (const DeviceTestResult& r : *results) {
          all_ok = all_ok && r.ok;
          lines << QString("<b>%1</b>: <span style='color:%2'>%3</span>")
                       .arg(r.device.toHtmlEscaped(), r.ok ? "#2e7d32" : "#c62828",
                            r.message.toHtmlEscaped());
        }
        if (!ok) lines << error.toHtmlEscaped();
        showStatus(lines.join("<br>"), false);
        workbench_.log(all_ok ? LogLevel::Info : LogLevel::Warning,
                       tr("Device test: %1").arg(statusText().replace('\n', "; ")));
        emit testFinished(all_ok);
      });
}

void DeviceSettingsDialog::resetToVirtualRig() {
  if (busy_) return;
  const devices::DeviceConfig defaults;
  setConfig(defaults);
  try {
    workbench_.useDevices(defaults, rig(), workbench_.virtualOptions());
    applied(defaults);
    showStatus(tr("In use: %1").arg(workbench_.backendName().toHtmlEscaped()), false);
  } catch (const std::exception& e) {  // the virtual rig does not fail, but never crash here
    showStatus(q(e.what()).toHtmlEscaped(), true);
  }
}

void DeviceSettingsDialog::accept() {
  if (busy_) return;
  devices::DeviceConfig c;
  try {
    c = config();
    c.check();
  } catch (const std::exception& e) {
    showStatus(q(e.what()).toHtmlEscaped(), true);
    return;
  }
  if (workbench_.hasDevices() && toMap(c) == toMap(workbench_.deviceConfig())) {
    saveDeviceConfig(c);
    QDialog::accept();  // nothing changed: keep the open devices
    return;
  }
  const sim::Rig r = rig();
  const sim::VirtualCellOptions options = workbench_.virtualOptions();
  auto fail = [this](const QString& error) {
    workbench_.log(LogLevel::Error, tr("Device settings not applied: %1").arg(error));
    showStatus(tr("Not applied (the previous devices stay in use): %1").arg(error.toHtmlEscaped()),
               true);
  };
  if (sharesExclusiveDevice(workbench_.deviceConfig(), c)) {
    // A device open now takes one client: the workbench releases it and reopens it on failure
    // (on this thread, as the devices in use are released).
    setBusy(true, tr("Opening the devices..."));
    QCoreApplication::processEvents();
    try {
      workbench_.useDevices(c, r, options);
    } catch (const std::exception& e) {
      setBusy(false);
      return fail(q(e.what()));
    }
    setBusy(false);
    applied(c);
    QDialog::accept();
    return;
  }
  auto opened = std::make_shared<std::unique_ptr<devices::DeviceSet>>();
  setBusy(true, tr("Opening the devices..."));
  run(
      [opened, c, r, options] {
        *opened = std::make_unique<devices::DeviceSet>(c, sim::virtualRigFactory(r, options));
      },
      [this, opened, c, r, options, fail](bool ok, const QString& error) {
        if (!ok) return fail(error);
        workbench_.adoptDevices(std::move(*opened), r, options);
        applied(c);
        QDialog::accept();
      });
}

namespace {
// The devices file reader's and writer's "FILE: what" without "FILE: " (the message names it).
QString withoutFile(const std::string& what, const QString& file) {
  const QString text = q(what), prefix = file + ": ";
  return text.startsWith(prefix) ? text.mid(prefix.size()) : text;
}
}  // namespace

void DeviceSettingsDialog::chooseDevicesFile(bool save) {
  if (busy_) return;
  QSettings settings;
  const QString last =
      settings.value("deviceSettings/lastFile", QDir::home().filePath("devices.yaml")).toString();
  const QString filter = tr("Devices files (*.yaml *.yml);;All files (*)");
  const QString file =
      save ? QFileDialog::getSaveFileName(this, tr("Save the devices"), last, filter)
           : QFileDialog::getOpenFileName(this, tr("Load devices"), last, filter);
  if (file.isEmpty()) return;
  settings.setValue("deviceSettings/lastFile", file);
  if (save)
    saveDevicesFile(file);
  else
    loadDevicesFile(file);
}

bool DeviceSettingsDialog::saveDevicesFile(const QString& file) {
  if (busy_) return false;
  try {
    devices::writeDeviceConfig(file.toStdString(), config());
  } catch (const std::exception& e) {
    showStatus(tr("The devices were not saved to '%1': %2")
                   .arg(file, withoutFile(e.what(), file))
                   .toHtmlEscaped(),
               true);
    return false;
  }
  showStatus(tr("Saved the devices to '%1'.").arg(file).toHtmlEscaped(), false);
  workbench_.log(LogLevel::Info, tr("Devices saved to '%1'").arg(file));
  return true;
}

bool DeviceSettingsDialog::loadDevicesFile(const QString& file) {
  if (busy_) return false;
  devices::DeviceConfig loaded;
  try {
    loaded = devices::readDeviceConfig(file.toStdString());
  } catch (const std::exception& e) {
    showStatus(tr("The devices file '%1' was not loaded: %2")
                   .arg(file, withoutFile(e.what(), file))
                   .toHtmlEscaped(),
               true);
    return false;
  }
  // What a devices file holds replaces the form's; its other options stay.
  devices::DeviceConfig c;
  try {
    c = config();
  } catch (const std::exception&) {
    c.ur.workspace = {};  // the form's keep-out text is replaced below anyway
  }
  c.camera = loaded.camera;
  c.galvo = loaded.galvo;
  c.robot = loaded.robot;
  c.robot_model = loaded.robot_model;
  c.ur.speed_limits = loaded.ur.speed_limits;
  c.ur.data_timeout_s = loaded.ur.data_timeout_s;
  c.ur.workspace.keep_out = loaded.ur.workspace.keep_out;
  setConfig(c);
  showStatus(tr("Loaded the devices from '%1'; OK opens them.").arg(file).toHtmlEscaped(), false);
  return true;
}

void DeviceSettingsDialog::applied(const devices::DeviceConfig& config) {
  saveDeviceConfig(config);
  workbench_.log(LogLevel::Info, tr("Device settings saved: %1").arg(workbench_.backendName()));
}

}  // namespace stria::gui
