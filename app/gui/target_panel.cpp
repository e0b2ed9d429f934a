#include "app/gui/target_panel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <memory>

#include "app/gui/progress_panel.h"
#include "app/gui/task.h"
#include "core/target/picked_point.h"

namespace stria::gui {

TargetPanel::TargetPanel(Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench) {
  auto* layout = new QVBoxLayout(this);
  auto* locate_box = new QGroupBox(tr("Locate prism"), this);
  auto* lf = new QFormLayout(locate_box);
  prism_ = new QLineEdit("60x40x80", locate_box);
  prism_->setToolTip(tr("Prism width x height x length in mm (the drawing's dimensions)."));
  lf->addRow(tr("Prism W x H x L (mm)"), prism_);
  locate_ = new QPushButton(tr("Locate prism in the current cloud"), locate_box);
  lf->addRow(locate_);
  progress_ = new ProgressPanel(locate_box);
  lf->addRow(progress_);
  result_ = new QLabel(tr("No target located yet."), locate_box);
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  result_->setMinimumHeight(4 * result_->fontMetrics().lineSpacing());
  result_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  lf->addRow(result_);
  layout->addWidget(locate_box);

  auto* inspect_box = new QGroupBox(tr("Inspect (click points in the 3D view)"), this);
  auto* iv = new QVBoxLayout(inspect_box);
  auto* rf = new QFormLayout;
  radius_ = new QDoubleSpinBox(inspect_box);
  radius_->setRange(0.5, 100);
  radius_->setValue(5);
  radius_->setSuffix(tr(" mm"));
  rf->addRow(tr("Plane fit radius"), radius_);
  iv->addLayout(rf);
  picks_ = new QTableWidget(0, 4, inspect_box);
  picks_->setHorizontalHeaderLabels(
      {tr("#"), tr("cloud frame (mm)"), tr("base (mm)"), tr("index")});
  picks_->horizontalHeader()->setStretchLastSection(true);
  picks_->verticalHeader()->hide();
  picks_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  iv->addWidget(picks_);
  inspect_ = new QLabel(inspect_box);
  inspect_->setWordWrap(true);
  inspect_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  iv->addWidget(inspect_);
  auto* clear = new QPushButton(tr("Clear picks"), inspect_box);
  iv->addWidget(clear);
  layout->addWidget(inspect_box, 1);

  connect(locate_, &QPushButton::clicked, this, &TargetPanel::locatePrism);
  connect(clear, &QPushButton::clicked, this, [this] {
    picked_.clear();
    picks_->setRowCount(0);
    inspect_->clear();
  });
}

std::optional<Pose> TargetPanel::baseFromCloud() const {
  const auto* cloud = workbench_.cloud();
  if (!cloud) return std::nullopt;
  if (cloud->frame == "base") return Pose::Identity();
  const auto& c = workbench_.calibration();
  if (c && c->handeye && c->handeye->eyeToHand()) return c->handeye->X;
  return std::nullopt;
}

void TargetPanel::locatePrism() {
  if (task_ && task_->running()) return;
  const auto* shown = workbench_.cloud();
  if (!shown) {
    result_->setText(tr("No cloud: scan first or open a cloud file (File > Open cloud)."));
    return;
  }
  ops::LocateParams params;
  params.target = ops::LocateTargetKind::Prism;
  try {
    params.prism.prism = parsePrismSpec(prism_->text().toStdString());
  } catch (const std::exception& e) {
    result_->setText(tr("Prism size: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  // The cloud and the calibration on show, in memory (copied: the task runs on another thread
  // while the user may open another cloud).
  auto cloud = std::make_shared<const OrganizedCloud>(*shown);
  std::optional<Pose> T_base_cam;
  if (const auto& c = workbench_.calibration(); c && c->handeye && c->handeye->eyeToHand())
    T_base_cam = c->handeye->X;
  delete task_;
  task_ = new Task(this);
  progress_->track(task_);
  auto result = std::make_shared<ops::LocateResult>();
  connect(task_, &Task::finished, this, [this, result](bool ok, bool, const QString& error) {
    if (!ok) {
      result_->setText(tr("Locate failed: %1").arg(error));
      workbench_.log(LogLevel::Error, tr("Locate failed: %1").arg(error));
      return;
    }
    location_ = *result;
    const Eigen::Vector3d v = result->prism->vertex;
    QString text = tr("Vertex (%1): %2, %3, %4 mm; ridge %5 mm")
                       .arg(QString::fromStdString(result->cloud_frame))
                       .arg(number(v.x()), number(v.y()), number(v.z()))
                       .arg(number(result->prism->ridge_length_mm, 2));
    if (result->T_base_target) {
      const Eigen::Vector3d b = result->T_base_target->translation();
      text += tr("\nIn base: %1, %2, %3 mm").arg(number(b.x()), number(b.y()), number(b.z()));
    }
    for (const auto& w : result->warnings)
      text += "\n" + tr("Warning: %1").arg(QString::fromStdString(w));
    result_->setText(text);
    workbench_.log(LogLevel::Info, text);
    const Pose T_cloud_target = result->prism->T_frame_target;
    emit targetLocated(T_cloud_target, result->T_base_target.value_or(Pose::Identity()),
                       result->T_base_target.has_value());
  });
  task_->start([cloud, T_base_cam, params, result](const Progress& p) {
    *result = ops::locateInCloud(*cloud, T_base_cam, params, p);
  });
}

void TargetPanel::inspectPick(const QString& /*cloud*/, int index, const Eigen::Vector3d& point) {
  picked_.push_back(point);
  const int row = picks_->rowCount();
  picks_->insertRow(row);
  const auto base = baseFromCloud();
  auto xyz = [](const Eigen::Vector3d& p) {
    return QString("%1, %2, %3").arg(number(p.x(), 2), number(p.y(), 2), number(p.z(), 2));
  };
  picks_->setItem(row, 0, new QTableWidgetItem(QString::number(row + 1)));
  picks_->setItem(row, 1, new QTableWidgetItem(xyz(point)));
  picks_->setItem(row, 2, new QTableWidgetItem(base ? xyz(*base * point) : tr("no hand-eye")));
  picks_->setItem(row, 3, new QTableWidgetItem(QString::number(index)));
  QStringList lines;
  if (picked_.size() >= 2)
    lines << tr("Distance #%1-#%2: %3 mm")
                 .arg(row)
                 .arg(row + 1)
                 .arg(number((picked_[row] - picked_[row - 1]).norm(), 3));
  if (const auto* cloud = workbench_.cloud()) {
    try {
      // Viewpoint: the camera centre in the cloud's frame (the side the sensor saw).
      Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
      if (cloud->frame == "base" && base) {
        const auto& c = workbench_.calibration();
        if (c && c->handeye) viewpoint = c->handeye->X.translation();
      }
      const PickedTarget fit =
          pickedPointTarget(cloud->validPoints(), point, viewpoint, radius_->value());
      lines << tr("Plane fit within %1 mm: normal %2, %3, %4; RMS %5 mm over %6 points")
                   .arg(number(radius_->value(), 1))
                   .arg(number(fit.normal.x(), 4), number(fit.normal.y(), 4),
                        number(fit.normal.z(), 4))
                   .arg(number(fit.rms_mm, 4))
                   .arg(fit.inliers);
      emit planeFitted(fit.point, fit.normal);
    } catch (const std::exception& e) {
      lines << tr("Plane fit: %1").arg(QString::fromStdString(e.what()));
    }
  }
  inspect_->setText(lines.join("\n"));
}

QString TargetPanel::inspectText() const { return inspect_->text(); }

}  // namespace stria::gui
