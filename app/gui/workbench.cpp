#include "app/gui/workbench.h"

namespace stria::gui {

Workbench::Workbench(QObject* parent) : QObject(parent) {
  qRegisterMetaType<stria::gui::LogLevel>("stria::gui::LogLevel");
}
Workbench::~Workbench() = default;

void Workbench::useVirtualRig(const sim::Rig& rig, const devices::VirtualCellOptions& options) {
  rig_ = rig;
  cell_ = std::make_unique<devices::VirtualCell>(rig, options);
  if (board_spec_.empty()) board_spec_ = rig.board.spec.toString();
  log(LogLevel::Info,
      tr("Devices: virtual rig '%1' (%2)")
          .arg(QString::fromStdString(rig.name), QString::fromStdString(rig.source)));
  emit devicesChanged();
}

ops::CaptureDevices Workbench::devices() const {
  ops::CaptureDevices d;
  if (!cell_) return d;
  d.camera = &cell_->camera();
  d.galvo = &cell_->galvo();
  d.laser = &cell_->laser();
  d.robot = &cell_->robot();
  return d;
}

QString Workbench::backendName() const {
  return cell_ ? tr("virtual rig '%1'").arg(QString::fromStdString(cell_->rigName()))
               : tr("no devices");
}

void Workbench::setSessionDir(const std::filesystem::path& dir) {
  session_ = dir;
  log(LogLevel::Info, tr("Session folder: %1").arg(QString::fromStdString(dir.string())));
  emit projectChanged();
}

void Workbench::setCalibrationFile(const std::filesystem::path& file) {
  calib_ = file;
  emit projectChanged();
  reloadCalibration();
}

void Workbench::setBoardSpec(const std::string& spec) {
  board_spec_ = spec;
  emit projectChanged();
}

void Workbench::reloadCalibration() {
  calibration_.reset();
  if (!calib_.empty() && std::filesystem::exists(calib_)) {
    try {
      calibration_ = readCalibration(calib_);
    } catch (const std::exception& e) {
      log(LogLevel::Error, QString::fromStdString(e.what()));
    }
  }
  emit calibrationChanged();
}

void Workbench::setCloud(const OrganizedCloud& cloud, const std::filesystem::path& file) {
  cloud_ = cloud;
  cloud_file_ = file;
  emit cloudChanged();
}

void Workbench::addTarget(const TaughtTarget& target) {
  targets_.push_back(target);
  emit targetsChanged();
}
void Workbench::renameTarget(int index, const QString& name) {
  if (index < 0 || index >= static_cast<int>(targets_.size())) return;
  targets_[index].name = name;
  emit targetsChanged();
}
void Workbench::removeTarget(int index) {
  if (index < 0 || index >= static_cast<int>(targets_.size())) return;
  targets_.erase(targets_.begin() + index);
  emit targetsChanged();
}
void Workbench::setTargets(std::vector<TaughtTarget> targets) {
  targets_ = std::move(targets);
  emit targetsChanged();
}

void Workbench::log(LogLevel level, const QString& text) {
  if (log_history_.size() > 5000)
    log_history_.erase(log_history_.begin(), log_history_.begin() + 1000);
  log_history_.emplace_back(level, text);
  emit logMessage(level, text);
}

QString number(double value, int decimals) { return QString::number(value, 'f', decimals); }

}  // namespace stria::gui
