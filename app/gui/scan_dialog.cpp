#include "app/gui/scan_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMetaObject>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <mutex>

#include "app/gui/progress_panel.h"
#include "app/gui/task.h"
#include "core/ops/capture.h"
#include "core/ops/live_scan.h"
#include "core/ops/scan.h"
#include "core/scan/cloud_io.h"

namespace stria::gui {
namespace fs = std::filesystem;

// What one run shares between the worker and the GUI thread.
struct ScanDialog::Run {
  std::mutex mutex;
  std::optional<ops::LiveScan> live;
  ops::ScanResult result;
  fs::path sweep_dir, cloud_file;
};

ScanDialog::ScanDialog(Workbench& workbench, QWidget* parent)
    : QDialog(parent), workbench_(workbench) {
  setWindowTitle(tr("Scan"));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  from_ = new QDoubleSpinBox(this);
  to_ = new QDoubleSpinBox(this);
  for (auto* s : {from_, to_}) {
    s->setDecimals(3);
    s->setSuffix(tr(" V"));
    s->setSingleStep(0.1);
  }
  const auto d = workbench.devices();
  const auto range = d.galvo ? d.galvo->voltageRange() : std::pair<double, double>{-5, 5};
  from_->setRange(range.first, range.second);
  to_->setRange(range.first, range.second);
  from_->setValue(range.first);
  to_->setValue(range.second);
  steps_ = new QSpinBox(this);
  steps_->setRange(2, 5000);
  steps_->setValue(400);
  exposure_ = new QDoubleSpinBox(this);
  exposure_->setRange(0.01, 10);
  exposure_->setValue(0.5);
  exposure_->setSingleStep(0.1);
  exposure_->setToolTip(tr("Exposure of the laser frames relative to the camera's exposure."));
  auto_exposure_ = new QCheckBox(tr("Auto exposure for the surface (starts at the factor)"), this);
  auto_exposure_->setChecked(true);
  auto_exposure_->setToolTip(
      tr("Takes test frames at a few voltages first and scales the exposure until the stripe's "
         "bright end is at 80% of full scale: dark surfaces get a clear stripe, bright ones do "
         "not clip. The factor used is stored in scan.yaml."));
  laser_off_ = new QCheckBox(tr("Take a laser-off background frame first"), this);
  laser_off_->setChecked(true);
  frame_ = new QComboBox(this);
  frame_->addItem(tr("cam (camera frame)"), "cam");
  frame_->addItem(tr("base (robot base, needs hand-eye)"), "base");
  name_ = new QLineEdit(this);
  name_->setPlaceholderText(tr("next free scan_NNN"));
  form->addRow(tr("From"), from_);
  form->addRow(tr("To"), to_);
  form->addRow(tr("Steps"), steps_);
  form->addRow(tr("Exposure factor"), exposure_);
  form->addRow(auto_exposure_);
  form->addRow(laser_off_);
  form->addRow(tr("Cloud frame"), frame_);
  form->addRow(tr("Sweep name"), name_);
  layout->addLayout(form);
  progress_ = new ProgressPanel(this);
  layout->addWidget(progress_);
  result_ = new QLabel(this);
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(result_);
  auto* buttons = new QDialogButtonBox(this);
  start_ = buttons->addButton(tr("Start scan"), QDialogButtonBox::AcceptRole);
  close_ = buttons->addButton(QDialogButtonBox::Close);
  layout->addWidget(buttons);
  connect(start_, &QPushButton::clicked, this, &ScanDialog::startScan);
  connect(close_, &QPushButton::clicked, this, &QDialog::close);
  if (const auto& c = workbench.calibration(); c && c->handeye && c->handeye->eyeToHand())
    frame_->setCurrentIndex(1);
}

ScanDialog::~ScanDialog() = default;

bool ScanDialog::running() const { return task_ && task_->running(); }

void ScanDialog::startScan() {
  if (running()) return;
  last_error_.clear();
  const auto& calib = workbench_.calibration();
  QString problem;
  if (!workbench_.hasDevices())
    problem = tr("No devices are connected.");
  else if (workbench_.sessionDir().empty())
    problem = tr("Choose a session folder first (File > Session folder).");
  else if (!calib || !calib->camera || !calib->galvo)
    problem = tr("The calibration file needs the camera and galvo sections; calibrate them first.");
  if (!problem.isEmpty()) {
    last_error_ = problem;
    result_->setText(problem);
    workbench_.log(LogLevel::Error, tr("Scan: %1").arg(problem));
    return;
  }
  ops::ScanSweepPlan plan;
  plan.name = name_->text().trimmed().toStdString();
  plan.from_volts = from_->value();
  plan.to_volts = to_->value();
  plan.steps = steps_->value();
  plan.exposure_factor = exposure_->value();
  plan.auto_exposure = auto_exposure_->isChecked();
  plan.laser_off_frame = laser_off_->isChecked();
  const std::string frame = frame_->currentData().toString().toStdString();
  run_ = std::make_shared<Run>();
  try {
    run_->live.emplace(*calib, plan.steps, frame);
  } catch (const std::exception& e) {
    last_error_ = QString::fromStdString(e.what());
    result_->setText(last_error_);
    return;
  }
  const fs::path session = workbench_.sessionDir();
  const RigCalibration calibration = *calib;  // in memory: the task runs on another thread
  const ops::CaptureDevices devices = workbench_.devices();
  delete task_;
  task_ = new Task(this);
  progress_->track(task_);
  connect(task_, &Task::finished, this, &ScanDialog::finish);
  start_->setEnabled(false);
  result_->setText(tr("Scanning..."));
  auto run = run_;
  QPointer<ScanDialog> self(this);
  task_->start([=](const Progress& progress) {
    int since_update = 0;
    auto on_frame = [&](int i, double u, const cv::Mat& image) {
      std::lock_guard lock(run->mutex);
      run->live->addFrame(i, u, image, plan.exposure_factor);
      if (++since_update >= 10 || i == plan.steps - 1) {
        since_update = 0;
        const OrganizedCloud cloud = run->live->cloud();
        QMetaObject::invokeMethod(
            self,
            [self, cloud] {
              if (self) emit self->cloudUpdated(cloud);
            },
            Qt::QueuedConnection);
      }
    };
    const fs::path dir =
        ops::captureScanSweep(devices, session, plan, scaledProgress(progress, 0, 0.9), on_frame,
                              [&](const cv::Mat& off) {
                                std::lock_guard lock(run->mutex);
                                run->live->setLaserOff(off, plan.exposure_factor);
                              });
    run->sweep_dir = dir;
    // The saved sweep through the same operation as `stria scan` (on the calibration on show),
    // so the cloud equals the CLI's; it is saved in the session.
    const ops::ScanOptions defaults;
    const ops::ScanSweep sweep = ops::readScanSweep(
        session, dir.filename().string(), defaults.channel, calibration.camera->model.width,
        calibration.camera->model.height, scaledProgress(progress, 0.9, 0.95));
    run->result = ops::scanFrames(sweep, calibration, frame, defaults.stripe,
                                  scaledProgress(progress, 0.95, 1.0));
    run->cloud_file = session / "clouds" / (dir.filename().string() + ".ply");
    fs::create_directories(run->cloud_file.parent_path());
    writeCloud(run->cloud_file, run->result.cloud);
  });
}

void ScanDialog::cancelScan() {
  if (task_) task_->cancel();
}

void ScanDialog::finish(bool ok, bool cancelled, const QString& error) {
  start_->setEnabled(true);
  if (ok) {
    const auto& r = run_->result;
    workbench_.setCloud(r.cloud, run_->cloud_file);
    result_->setText(
        tr("%1 frames, %2 valid points of %3; processing %4 frames/s.\nFrames: %5\nCloud: %6")
            .arg(r.frames)
            .arg(r.cloud.validCount())
            .arg(r.cloud.size())
            .arg(number(r.frames_per_second, 0))
            .arg(QString::fromStdString(run_->sweep_dir.string()))
            .arg(QString::fromStdString(run_->cloud_file.string())));
    workbench_.log(LogLevel::Info, tr("Scan saved: %1 (%2 valid points)")
                                       .arg(QString::fromStdString(run_->cloud_file.string()))
                                       .arg(r.cloud.validCount()));
    emit cloudUpdated(r.cloud);
  } else {
    last_error_ = error;
    result_->setText(cancelled ? tr("Scan cancelled; the frames taken so far stay in the session.")
                               : tr("Scan failed: %1").arg(error));
    workbench_.log(cancelled ? LogLevel::Warning : LogLevel::Error,
                   cancelled ? tr("Scan cancelled") : tr("Scan failed: %1").arg(error));
  }
  emit scanFinished(ok);
}

}  // namespace stria::gui
