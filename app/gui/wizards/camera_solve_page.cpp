#include "app/gui/wizards/camera_solve_page.h"
#include "core/io/session.h"
#include "core/io/session_trash.h"

#include <QCheckBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/gui/progress_panel.h"
#include "app/gui/task.h"
#include "app/gui/wizards/camera_wizard.h"
#include "app/gui/workbench.h"

namespace stria::gui {

CameraSolvePage::CameraSolvePage(CameraWizard& wizard) : wizard_(wizard) {
  setTitle(tr("Solve"));
  setSubTitle(
      tr("Detects the board in every view on disk and solves the camera model (Zhang's "
         "method): focal lengths, principal point and distortion, with standard "
         "deviations and per-view errors."));
  auto* model_box = new QGroupBox(tr("Camera model"), this);
  auto* model_layout = new QVBoxLayout(model_box);
  fix_aspect_ = new QCheckBox(tr("Fix the aspect ratio (fx = fy)"), model_box);
  zero_tangent_ = new QCheckBox(tr("No tangential distortion (p1 = p2 = 0)"), model_box);
  k3_ = new QCheckBox(tr("Estimate k3 (strong or wide-angle distortion)"), model_box);
  for (QCheckBox* b : {fix_aspect_, zero_tangent_, k3_}) model_layout->addWidget(b);
  auto* check_box = new QGroupBox(tr("Checks"), this);
  auto* check_layout = new QVBoxLayout(check_box);
  cross_validate_ =
      new QCheckBox(tr("Leave-one-out cross-validation (solves once per view: slower)"), check_box);
  exclude_outliers_ = new QCheckBox(
      tr("Exclude outlier views (RMS over 3× the median) and solve again"), check_box);
  check_layout->addWidget(cross_validate_);
  check_layout->addWidget(exclude_outliers_);
  views_ = new QLabel(this);
  solve_ = new QPushButton(tr("Solve"), this);
  solve_->setDefault(true);
  progress_ = new ProgressPanel(this);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(model_box);
  layout->addWidget(check_box);
  layout->addWidget(views_);
  auto* solve_row = new QHBoxLayout;
  solve_row->addWidget(solve_);
  solve_row->addWidget(progress_, 1);
  layout->addLayout(solve_row);
  layout->addWidget(status_);
  layout->addStretch();

  connect(solve_, &QPushButton::clicked, this, &CameraSolvePage::solve);
  connect(&wizard_, &CameraWizard::resultChanged, this, &CameraSolvePage::completeChanged);
}

CameraSolvePage::~CameraSolvePage() = default;

void CameraSolvePage::initializePage() {
  const auto images = imagesIn(wizard_.sessionDir() / session_files::kCameraDir);
  views_->setText(tr("%n view(s) in %1", "", static_cast<int>(images.size()))
                      .arg(QString::fromStdString(wizard_.cameraDir().string())));
  if (!wizard_.lastResult()) showStatus(tr("Press Solve."), false);
}

bool CameraSolvePage::isComplete() const { return wizard_.lastResult().has_value() && !solving(); }

bool CameraSolvePage::solving() const { return task_ && task_->running(); }

QString CameraSolvePage::statusText() const { return status_->text(); }

ops::CalibrateCameraOptions CameraSolvePage::options() const {
  ops::CalibrateCameraOptions o;
  o.board = wizard_.board();
  o.images = imagesIn(wizard_.sessionDir() / session_files::kCameraDir);
  o.detector = wizard_.detector();
  o.flags.fix_aspect_ratio = fix_aspect_->isChecked();
  o.flags.zero_tangent = zero_tangent_->isChecked();
  o.flags.use_k3 = k3_->isChecked();
  o.cross_validate = cross_validate_->isChecked();
  o.exclude_outliers = exclude_outliers_->isChecked();
  return o;  // no `out`: the results page saves, after the user has seen the numbers
}

void CameraSolvePage::solve() {
  if (solving()) return;
  const ops::CalibrateCameraOptions o = options();
  try {
    o.check();
  } catch (const std::exception& e) {
    showStatus(QString::fromStdString(e.what()), true);
    wizard_.workbench().log(LogLevel::Error, QString::fromStdString(e.what()));
    return;
  }
  wizard_.setResult(std::nullopt);
  task_ = std::make_unique<Task>();
  pending_ = std::make_shared<ops::CalibrateCameraResult>();
  progress_->track(task_.get());
  connect(task_.get(), &Task::finished, this, &CameraSolvePage::finished);
  auto result = pending_;
  task_->start([o, result](const Progress& progress) {
    *result = ops::calibrateCameraFromImages(o, progress);
  });
  solve_->setEnabled(false);
  showStatus(tr("Solving %n view(s)...", "", static_cast<int>(o.images.size())), false);
  emit completeChanged();
}

void CameraSolvePage::cancel() {
  if (task_) task_->cancel();
}

void CameraSolvePage::finished(bool ok, bool cancelled, const QString& error) {
  solve_->setEnabled(true);
  Workbench& wb = wizard_.workbench();
  if (ok) {
    const auto& r = *pending_;
    const QString text = tr("Solved from %1 view(s) (%2 rejected): RMS %3 px, fx %4, fy %5 px")
                             .arg(r.used_files.size())
                             .arg(r.rejected.size())
                             .arg(r.calibration.rms_px, 0, 'f', 3)
                             .arg(r.calibration.model.fx, 0, 'f', 2)
                             .arg(r.calibration.model.fy, 0, 'f', 2);
    showStatus(text, false);
    wb.log(LogLevel::Info, tr("Camera calibration: %1").arg(text));
    wizard_.setResult(*pending_);
  } else if (cancelled) {
    showStatus(tr("Cancelled."), false);
    wb.log(LogLevel::Warning, tr("Camera calibration cancelled"));
  } else {
    showStatus(error, true);
    wb.log(LogLevel::Error, tr("Camera calibration failed: %1").arg(error));
  }
  emit completeChanged();
}

void CameraSolvePage::showStatus(const QString& text, bool error) {
  status_->setStyleSheet(error ? QStringLiteral("color: #c0392b;") : QString());
  status_->setText(text);
}

}  // namespace stria::gui
