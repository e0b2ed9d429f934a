#include "app/gui/wizards/handeye_solve_page.h"

#include <QButtonGroup>
#include <QCoreApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/gui/progress_panel.h"
#include "app/gui/task.h"
#include "app/gui/workbench.h"
#include "core/robot/positioning.h"

namespace stria::gui {
namespace {

// The table's columns are the method table's entries, in order.
int methodCount() { return static_cast<int>(handeye::methods().size()); }
int methodColumn(const std::string& name) {
  for (int c = 0; c < methodCount(); ++c)
    if (name == handeye::methods()[c].name) return c;
  return -1;
}
RotationConvention robotConvention(const Workbench& workbench) {
  const auto d = workbench.devices();
  try {
    if (d.robot) return parseRotationConvention(d.robot->convention());
  } catch (const std::exception&) {
  }
  return RotationConvention::KukaABC;
}
}  // namespace

HandEyeSolvePage::HandEyeSolvePage(Workbench& workbench, HandEyeWizardState& state, QWidget* parent)
    : QWizardPage(parent), workbench_(workbench), state_(state) {
  setTitle(tr("Hand-eye and tool: solve"));
  setSubTitle(
      tr("Every method on the same captures. Choose the one to save; the refined "
         "solution (corner reprojection over all views) is usually the best."));
  auto* layout = new QVBoxLayout(this);
  table_ = new QTableWidget(6, methodCount(), this);
  QStringList headers;
  for (const auto& m : handeye::methods())
    headers << QCoreApplication::translate("stria::handeye::Method", m.label);
  table_->setHorizontalHeaderLabels(headers);
  table_->setVerticalHeaderLabels({tr("Save"), tr("Rotation residual RMS [deg]"),
                                   tr("Translation residual RMS [mm]"), tr("Reprojection RMS [px]"),
                                   tr("X"), tr("Y")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setWordWrap(true);
  choice_ = new QButtonGroup(this);
  for (int c = 0; c < methodCount(); ++c) {
    auto* cell = new QWidget(table_);
    auto* h = new QHBoxLayout(cell);
    h->setContentsMargins(0, 0, 0, 0);
    auto* radio = new QRadioButton(cell);
    h->addStretch();
    h->addWidget(radio);
    h->addStretch();
    choice_->addButton(radio, c);
    table_->setCellWidget(0, c, cell);
  }
  choice_->button(methodColumn(state_.method))->setChecked(true);
  layout->addWidget(table_);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  auto* row = new QHBoxLayout;
  progress_ = new ProgressPanel(this);
  auto* again = new QPushButton(tr("Solve again"), this);
  row->addWidget(progress_, 1);
  row->addWidget(again);
  layout->addLayout(row);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addStretch(1);
  connect(again, &QPushButton::clicked, this, &HandEyeSolvePage::solve);
  connect(choice_, &QButtonGroup::idClicked, this,
          [this](int id) { setMethod(handeye::methods()[id].name); });
}

HandEyeSolvePage::~HandEyeSolvePage() = default;

void HandEyeSolvePage::initializePage() { solve(); }

bool HandEyeSolvePage::isSolving() const { return task_ && task_->running(); }

bool HandEyeSolvePage::isComplete() const {
  return !isSolving() && state_.result && state_.result->method == state_.method;
}

QString HandEyeSolvePage::statusText() const { return status_->text(); }

void HandEyeSolvePage::setMethod(const std::string& method) {
  const int column = methodColumn(method);
  if (column < 0) return;  // not a method of the table
  choice_->button(column)->setChecked(true);
  if (state_.method == method && state_.result && state_.result->method == method) return;
  state_.method = method;
  solve();
}

void HandEyeSolvePage::solve() {
  if (isSolving()) return;
  const auto& calib = workbench_.calibration();
  if (!calib || !calib->camera) {
    status_->setStyleSheet("color: #b00020;");
    status_->setText(tr("No camera calibration: calibrate the camera first."));
    return;
  }
  state_.result.reset();
  state_.saved = false;
  for (const auto& c : state_.captures)
    if (!c.board_found) {
      // The solve's automatic detector falls back to the classic one, which can take minutes on
      // an image without a board.
      status_->setStyleSheet("color: #b00020;");
      status_->setText(tr("%1 shows no board: delete it on the previous page before solving.")
                           .arg(QString::fromStdString(c.name)));
      showResult();
      emit completeChanged();
      return;
    }
  // What the solve reads, copied: it runs on another thread.
  const std::filesystem::path session = state_.session, tool_board = state_.tool_board;
  const CameraModel camera = calib->camera->model;
  ops::HandEyeParams params;
  params.setup = state_.setup;
  params.method = handeye::parseMethod(state_.method);
  auto out = std::make_shared<ops::CalibrateHandEyeResult>();
  task_ = std::make_unique<Task>();
  progress_->track(task_.get());
  connect(
      task_.get(), &Task::finished, this,
      [this, out](bool ok, bool cancelled, const QString& error) {
        if (ok) {
          state_.result = *out;
          status_->setStyleSheet("");
          status_->setText(tr("Solved with %1 poses in %2 s.")
                               .arg(out->poses_used)
                               .arg(number(out->seconds, 1)));
        } else {
          status_->setStyleSheet("color: #b00020;");
          status_->setText(cancelled ? tr("Solve cancelled.") : tr("Solve failed: %1").arg(error));
          if (!cancelled)
            workbench_.log(LogLevel::Error, tr("Hand-eye solve failed: %1").arg(error));
        }
        showResult();
        emit completeChanged();
      });
  status_->setStyleSheet("");
  status_->setText(tr("Solving (%1 saved)...").arg(QString::fromStdString(state_.method)));
  task_->start([out, session, tool_board, camera, params](const Progress& progress) {
    const ops::HandEyeData data =
        ops::readHandEyeSession(session, camera, tool_board, scaledProgress(progress, 0, 0.6));
    *out = ops::solveHandEye(data, params, scaledProgress(progress, 0.6, 1.0));
  });
  showResult();
  emit completeChanged();
}

void HandEyeSolvePage::fitTable() {
  table_->resizeRowsToContents();
  int h = table_->horizontalHeader()->sizeHint().height() + 2 * table_->frameWidth();
  for (int r = 0; r < table_->rowCount(); ++r) h += table_->rowHeight(r);
  table_->setFixedHeight(h);
}

void HandEyeSolvePage::showResult() {
  for (int r = 1; r < table_->rowCount(); ++r)
    for (int c = 0; c < methodCount(); ++c) table_->setItem(r, c, new QTableWidgetItem("-"));
  fitTable();
  if (!state_.result) {
    summary_->clear();
    return;
  }
  const auto& res = *state_.result;
  const RotationConvention conv = robotConvention(workbench_);
  for (const auto& m : res.methods) {
    const int c = methodColumn(m.method);
    if (c < 0) continue;
    const QStringList cells = {
        number(m.rms.rot_deg, 4), number(m.rms.trans_mm, 3),
        m.method == "refined" && res.rms_reproj_px >= 0 ? number(res.rms_reproj_px, 3) : "-",
        QString::fromStdString(formatPose(m.solution.X, conv)),
        QString::fromStdString(formatPose(m.solution.Y, conv))};
    for (int r = 0; r < cells.size(); ++r) {
      auto* item = new QTableWidgetItem(cells[r]);
      item->setTextAlignment(Qt::AlignCenter);
      if (m.method == res.method) item->setBackground(QColor(0xe3, 0xf2, 0xfd));
      table_->setItem(r + 1, c, item);
    }
  }
  const bool e2h = res.setup == "eye-to-hand";
  QString text = e2h ? tr("Eye-to-hand: X = T_base_cam, Y = T_flange_board.")
                     : tr("Eye-in-hand: X = T_flange_cam, Y = T_base_board.");
  text += " " + tr("%1 poses used.").arg(res.poses_used);
  if (!res.skipped_views.empty()) {
    QStringList s;
    for (const auto& v : res.skipped_views) s << QString::fromStdString(v);
    text += " " + tr("Skipped: %1.").arg(s.join("; "));
  }
  if (!res.inconsistent_poses.empty()) {
    QStringList s;
    for (const auto& v : res.inconsistent_poses) s << QString::fromStdString(v);
    text +=
        " " +
        tr("Inconsistent poses: %1 (consider deleting them and solving again).").arg(s.join(", "));
  }
  text += " " + (res.T_flange_tool ? tr("The tool frame is computed from the mount drawing.")
                                   : tr("No tool frame (no mount drawing)."));
  summary_->setText(text);
  fitTable();
}

}  // namespace stria::gui
