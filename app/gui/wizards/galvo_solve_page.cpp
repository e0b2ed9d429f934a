#include "app/gui/wizards/galvo_solve_page.h"

#include <QColor>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <memory>

#include "app/gui/progress_panel.h"
#include "app/gui/task.h"
#include "app/gui/wizards/galvo_scene.h"
#include "app/gui/workbench.h"
#include "core/io/session.h"

namespace stria::gui {
namespace fs = std::filesystem;

GalvoSolvePage::GalvoSolvePage(Workbench& workbench, GalvoWizardState& state, QWidget* parent)
    : QWizardPage(parent), workbench_(workbench), state_(state) {
  setTitle(tr("Galvo calibration: solve"));
  setSubTitle(
      tr("Board pose from every laser-off image, stripe centres on the board from every "
         "laser image, one plane per voltage, then the galvo model. Runs from the files "
         "in the session, so it can be repeated at any time."));
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  progress_ = new ProgressPanel(this);
  again_ = new QPushButton(tr("Solve again"), this);
  row->addWidget(progress_, 1);
  row->addWidget(again_);
  layout->addLayout(row);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  images_ = new QTableWidget(0, 5, this);
  images_->setHorizontalHeaderLabels(
      {tr("Pose"), tr("Image"), tr("Voltage (V)"), tr("Stripe points on the board"), tr("Used")});
  images_->horizontalHeader()->setStretchLastSection(true);
  images_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  images_->verticalHeader()->setVisible(false);
  images_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
  layout->addWidget(images_, 1);
  connect(again_, &QPushButton::clicked, this, &GalvoSolvePage::solve);
}

void GalvoSolvePage::initializePage() { solve(); }

bool GalvoSolvePage::solving() const { return task_ && task_->running(); }
bool GalvoSolvePage::isComplete() const { return state_.result.has_value() && !solving(); }
QString GalvoSolvePage::statusText() const { return status_->text(); }

void GalvoSolvePage::solve() {
  if (solving()) return;
  const auto& calib = workbench_.calibration();
  if (!calib || !calib->camera) {
    status_->setText(tr("No camera calibration: calibrate the camera first."));
    return;
  }
  ops::GalvoSolveParams params;
  state_.settings.applyTo(params);
  const std::filesystem::path session = workbench_.sessionDir();
  const CameraSection camera = *calib->camera;
  state_.result.reset();
  state_.display_boards.clear();
  state_.saved = false;
  images_->setRowCount(0);
  emit completeChanged();

  auto out = std::make_shared<ops::CalibrateGalvoResult>();
  if (task_) task_->deleteLater();
  task_ = new Task(this);
  connect(task_, &Task::finished, this,
          [this, out, camera](bool ok, bool cancelled, const QString& e) {
            if (ok) {
              state_.result = *out;
              state_.camera = camera;
              state_.display_boards = out->board_poses;
            }
            solveFinished(ok, cancelled, e);
          });
  progress_->track(task_);
  again_->setEnabled(false);
  status_->setStyleSheet(QString());
  status_->setText(tr("Solving from '%1'...").arg(QString::fromStdString(session.string())));
  workbench_.log(
      LogLevel::Info,
      tr("Galvo calibration: solving from %1").arg(QString::fromStdString(session.string())));
  task_->start([session, params, camera, out](const Progress& progress) {
    *out = ops::solveGalvo(ops::readGalvoSession(session), camera.model, sessionBoard(session),
                           params, progress);
  });
}

void GalvoSolvePage::cancel() {
  if (task_) task_->cancel();
}

void GalvoSolvePage::solveFinished(bool ok, bool cancelled, const QString& error) {
  again_->setEnabled(true);
  if (ok) {
    const auto& r = *state_.result;
    status_->setText(tr("Solved in %1 s: %2 model, %3 voltages from %4 board poses, RMS %5 mm. "
                        "Next shows the results.")
                         .arg(number(r.seconds, 1))
                         .arg(QString::fromLatin1(toString(r.calibration.model.type)))
                         .arg(r.calibration.planes.size())
                         .arg(r.poses_used)
                         .arg(number(r.calibration.rms_mm, 4)));
    workbench_.log(LogLevel::Info, status_->text());
    showImages();
  } else {
    status_->setStyleSheet(cancelled ? QString() : QStringLiteral("color:#c0392b"));
    status_->setText(cancelled ? tr("Solve cancelled.") : tr("Solve failed: %1").arg(error));
    if (!cancelled) workbench_.log(LogLevel::Error, tr("Galvo calibration failed: %1").arg(error));
  }
  emit completeChanged();
  emit solved(ok);
}

void GalvoSolvePage::showImages() {
  const auto& images = state_.result->images;
  images_->setRowCount(static_cast<int>(images.size()));
  for (int i = 0; i < static_cast<int>(images.size()); ++i) {
    const auto& im = images[i];
    const QStringList cells{
        QString::fromStdString(im.pose), QString::fromStdString(im.file), number(im.voltage, 4),
        QString::number(im.points),
        im.skipped.empty() ? tr("yes") : tr("no: %1").arg(QString::fromStdString(im.skipped))};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (!im.skipped.empty()) item->setBackground(QColor(250, 225, 220));
      images_->setItem(i, c, item);
    }
  }
  images_->resizeColumnsToContents();
}

}  // namespace stria::gui
