#include "app/gui/teach_panel.h"

#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <stdexcept>

#include "app/gui/robot_panel.h"
#include "app/gui/targets_file.h"
#include "core/ops/locate.h"
#include "core/target/picked_point.h"

namespace stria::gui {
namespace {

// Messages of the free teach functions, in the TeachPanel context.
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(stria::gui::TeachPanel)
};

enum Column { kName, kFrame, kPosition, kSource, kColumns };

}  // namespace

TaughtTarget targetFromPick(const OrganizedCloud& cloud, int organized_index,
                            const std::optional<Pose>& T_base_cam, double radius_mm) {
  if (organized_index < 0 || static_cast<size_t>(organized_index) >= cloud.size())
    throw std::invalid_argument(Tr::tr("point %1 is outside the cloud (%2 x %3 points)")
                                    .arg(organized_index)
                                    .arg(cloud.width)
                                    .arg(cloud.height)
                                    .toStdString());
  if (!cloud.valid(static_cast<size_t>(organized_index)))
    throw std::invalid_argument(Tr::tr("point %1 of the cloud is not valid (no measurement there)")
                                    .arg(organized_index)
                                    .toStdString());
  // The frame logic is the locate operation's (the same as `stria locate --target point`).
  ops::LocateParams params;
  params.target = ops::LocateTargetKind::Point;
  params.point = cloud.xyz[organized_index].cast<double>();
  params.radius_mm = radius_mm;
  const ops::LocateResult located = ops::locateInCloud(cloud, T_base_cam, params);
  const PickedTarget& fit = *located.picked;

  TaughtTarget t;
  t.frame = located.T_base_target ? "base" : "cam";
  t.T_target = located.T_base_target.value_or(located.T_cam_target);
  t.source = Tr::tr("pick (%1 points, rms %2 mm)").arg(fit.inliers).arg(number(fit.rms_mm, 3));
  return t;
}

std::optional<int> cloudIndexForPixel(const OrganizedCloud& cloud, const CameraModel& camera,
                                      double u, double v) {
  if (cloud.frame != "cam")
    throw std::invalid_argument(
        Tr::tr("cloudIndexForPixel: the cloud is in frame '%1'; expected cam")
            .arg(QString::fromStdString(cloud.frame))
            .toStdString());
  const Eigen::Vector2d clicked(u, v);
  double best = kPixelPickTolerance * kPixelPickTolerance;
  std::optional<int> found;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.valid(i)) continue;
    const Eigen::Vector3d p = cloud.xyz[i].cast<double>();
    if (!(p.z() > 0)) continue;  // behind the camera: not in the image
    const double d2 = (camera.project(p) - clicked).squaredNorm();
    if (d2 <= best) {
      best = d2;
      found = static_cast<int>(i);
    }
  }
  return found;
}

TeachPanel::TeachPanel(Workbench& workbench, QWidget* parent)
    : QWidget(parent), workbench_(workbench) {
  auto* layout = new QVBoxLayout(this);
  auto* hint = new QLabel(
      tr("Click a point on the cloud in the 3D view (pick mode \"Teach target\") or on the live "
         "image: the target is the point with its local surface normal."),
      this);
  hint->setWordWrap(true);
  layout->addWidget(hint);

  auto* form = new QFormLayout;
  radius_ = new QDoubleSpinBox(this);
  radius_->setObjectName("teachRadius");
  radius_->setRange(0.5, 100);
  radius_->setDecimals(1);
  radius_->setValue(5);
  radius_->setSuffix(tr(" mm"));
  radius_->setToolTip(tr("Neighbourhood of the local plane fit that gives the surface normal"));
  form->addRow(tr("Surface fit radius:"), radius_);
  layout->addLayout(form);

  table_ = new QTableWidget(0, kColumns, this);
  table_->setObjectName("taughtTargets");
  table_->setHorizontalHeaderLabels({tr("Name"), tr("Frame"), tr("Position (mm)"), tr("Source")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                          QAbstractItemView::SelectedClicked);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setVisible(false);
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (rebuilding_ || item->column() != kName) return;
    const QString name = item->text().trimmed();
    if (name.isEmpty()) {
      fail(tr("A target needs a name"));
      rebuildTable();
      return;
    }
    workbench_.renameTarget(item->row(), name);
  });
  layout->addWidget(table_, 1);

  auto* buttons = new QHBoxLayout;
  move_ = new QPushButton(tr("Move there..."), this);
  move_->setToolTip(tr("Plan, preview and (after your Yes) move the tool to the selected target"));
  delete_ = new QPushButton(tr("Delete"), this);
  save_ = new QPushButton(tr("Save..."), this);
  load_ = new QPushButton(tr("Load..."), this);
  for (QPushButton* b : {move_, delete_, save_, load_}) buttons->addWidget(b);
  layout->addLayout(buttons);
  connect(move_, &QPushButton::clicked, this, [this] { moveToTarget(selectedRow()); });
  connect(delete_, &QPushButton::clicked, this, [this] { removeTarget(selectedRow()); });
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getSaveFileName(
        this, tr("Save taught targets"), QString::fromStdString(workbench_.sessionDir().string()),
        tr("Targets (*.json)"));
    if (!file.isEmpty()) saveTargets(file);
  });
  connect(load_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Load taught targets"), QString::fromStdString(workbench_.sessionDir().string()),
        tr("Targets (*.json)"));
    if (!file.isEmpty()) loadTargets(file);
  });

  message_ = new QLabel(this);
  message_->setWordWrap(true);
  layout->addWidget(message_);

  connect(&workbench_, &Workbench::targetsChanged, this, &TeachPanel::rebuildTable);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    move_->setEnabled(robot_ && selectedRow() >= 0);
    delete_->setEnabled(selectedRow() >= 0);
  });
  rebuildTable();
}

void TeachPanel::setRobotPanel(RobotPanel* robot) {
  robot_ = robot;
  move_->setEnabled(robot_ && selectedRow() >= 0);
}

QString TeachPanel::lastMessage() const { return message_->text(); }

void TeachPanel::fail(const QString& why) {
  message_->setStyleSheet("color: #c62828;");
  message_->setText(why);
  workbench_.log(LogLevel::Error, tr("Teach: %1").arg(why));
}

void TeachPanel::report(const QString& what) {
  message_->setStyleSheet(QString());
  message_->setText(what);
  workbench_.log(LogLevel::Info, tr("Teach: %1").arg(what));
}

int TeachPanel::selectedRow() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void TeachPanel::rebuildTable() {
  rebuilding_ = true;
  const int selected = selectedRow();
  const auto& targets = workbench_.targets();
  table_->setRowCount(static_cast<int>(targets.size()));
  for (int row = 0; row < static_cast<int>(targets.size()); ++row) {
    const TaughtTarget& t = targets[row];
    const Eigen::Vector3d p = t.T_target.translation();
    auto* name = new QTableWidgetItem(t.name);
    name->setToolTip(tr("Double-click to rename"));
    table_->setItem(row, kName, name);
    const QString cells[] = {
        QString::fromStdString(t.frame),
        QString("%1, %2, %3").arg(number(p.x(), 1), number(p.y(), 1), number(p.z(), 1)), t.source};
    for (int col = kFrame; col < kColumns; ++col) {
      auto* item = new QTableWidgetItem(cells[col - kFrame]);
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      item->setToolTip(item->text());  // the source is often wider than the dock
      table_->setItem(row, col, item);
    }
  }
  table_->resizeColumnsToContents();
  if (selected >= 0 && selected < table_->rowCount()) table_->selectRow(selected);
  move_->setEnabled(robot_ && selectedRow() >= 0);
  delete_->setEnabled(selectedRow() >= 0);
  rebuilding_ = false;
}

QString TeachPanel::nextName() const {
  const auto& targets = workbench_.targets();
  for (int n = static_cast<int>(targets.size()) + 1;; ++n) {
    const QString name = QString("target_%1").arg(n);
    if (std::none_of(targets.begin(), targets.end(),
                     [&](const TaughtTarget& t) { return t.name == name; }))
      return name;
  }
}

std::optional<Pose> TeachPanel::baseFromCam() const {
  const auto& calib = workbench_.calibration();
  if (calib && calib->handeye && calib->handeye->eyeToHand()) return calib->handeye->X;
  return std::nullopt;
}

bool TeachPanel::teach(int index, const QString& where) {
  const OrganizedCloud* cloud = workbench_.cloud();
  try {
    TaughtTarget t = targetFromPick(*cloud, index, baseFromCam(), radius_->value());
    t.name = nextName();
    t.source += tr(" on %1").arg(where);
    workbench_.addTarget(t);
    const int added = static_cast<int>(workbench_.targets().size()) - 1;
    table_->selectRow(added);
    report(t.frame == "base"
               ? tr("Taught %1 (%2)").arg(t.name, t.source)
               : tr("Taught %1 in the camera frame (no hand-eye calibration: the robot cannot go "
                    "there yet)")
                     .arg(t.name));
    emit targetTaught(added);
    return true;
  } catch (const std::exception& e) {
    fail(tr("Cannot teach there: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

bool TeachPanel::teachFromPick(QString cloud, int index, Eigen::Vector3d point) {
  (void)point;  // the scene may show the cloud in another frame; the organized index is exact
  if (!workbench_.cloud()) {
    fail(tr("No cloud: scan or open one first"));
    return false;
  }
  const QString file = QString::fromStdString(workbench_.cloudFile().filename().string());
  return teach(index, file.isEmpty() ? cloud : file);
}

bool TeachPanel::teachFromPixel(double u, double v) {
  const OrganizedCloud* cloud = workbench_.cloud();
  const auto& calib = workbench_.calibration();
  if (!cloud) {
    fail(tr("No cloud: scan or open one first"));
    return false;
  }
  if (!calib || !calib->camera) {
    fail(tr("No camera calibration: an image pixel cannot be related to the cloud"));
    return false;
  }
  const std::optional<Pose> T_base_cam = baseFromCam();
  if (cloud->frame != "cam" && !T_base_cam) {
    fail(tr("The cloud is in the '%1' frame and there is no hand-eye calibration")
             .arg(QString::fromStdString(cloud->frame)));
    return false;
  }
  std::optional<int> index;
  try {
    index = cloud->frame == "cam"
                ? cloudIndexForPixel(*cloud, calib->camera->model, u, v)
                : cloudIndexForPixel(transformCloud(*cloud, T_base_cam->inverse(), "cam"),
                                     calib->camera->model, u, v);
  } catch (const std::exception& e) {
    fail(QString::fromStdString(e.what()));
    return false;
  }
  if (!index) {
    fail(tr("No cloud point within %1 px of pixel (%2, %3)")
             .arg(kPixelPickTolerance)
             .arg(number(u, 1), number(v, 1)));
    return false;
  }
  return teach(*index, tr("pixel (%1, %2)").arg(number(u, 1), number(v, 1)));
}

bool TeachPanel::moveToTarget(int index) {
  const auto& targets = workbench_.targets();
  if (index < 0 || index >= static_cast<int>(targets.size())) {
    fail(tr("Select a target first"));
    return false;
  }
  const TaughtTarget& t = targets[index];
  if (t.frame != "base") {
    fail(tr("%1 is in the camera frame: a hand-eye calibration is needed to move there")
             .arg(t.name));
    return false;
  }
  if (!robot_) {
    fail(tr("No robot panel"));
    return false;
  }
  const bool moved = robot_->moveToTarget(t.T_target);
  if (moved) report(tr("Moving to %1").arg(t.name));
  return moved;
}

void TeachPanel::removeTarget(int index) {
  if (index < 0 || index >= static_cast<int>(workbench_.targets().size())) {
    fail(tr("Select a target first"));
    return;
  }
  const QString name = workbench_.targets()[index].name;
  workbench_.removeTarget(index);
  report(tr("Deleted %1").arg(name));
}

bool TeachPanel::saveTargets(const QString& file) {
  try {
    writeTargetsFile(file.toStdString(), workbench_.targets());
  } catch (const std::exception& e) {
    fail(QString::fromStdString(e.what()));
    return false;
  }
  report(tr("Saved %1 targets to %2").arg(workbench_.targets().size()).arg(file));
  return true;
}

bool TeachPanel::loadTargets(const QString& file) {
  try {
    workbench_.setTargets(readTargetsFile(file.toStdString()));
  } catch (const std::exception& e) {
    fail(QString::fromStdString(e.what()));
    return false;
  }
  report(tr("Loaded %1 targets from %2").arg(workbench_.targets().size()).arg(file));
  return true;
}

}  // namespace stria::gui
