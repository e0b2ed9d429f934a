#include "app/gui/wizards/galvo_results_page.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTabWidget>
#include <QTextDocumentFragment>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/gui/wizards/galvo_scene.h"
#include "app/gui/workbench.h"
#include "core/io/calibration_file.h"
#include "core/io/session.h"
#include "core/ops/provenance.h"
#include "widgets/plot_widget.h"
#include "widgets/scene_view.h"

namespace stria::gui {
namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 180.0 / M_PI;

QString modelName(GalvoModelType type) {
  return type == GalvoModelType::Mirror ? GalvoResultsPage::tr("mirror")
                                        : GalvoResultsPage::tr("paper");
}
QString ModelName(GalvoModelType type) {  // at the start of a line
  return type == GalvoModelType::Mirror ? GalvoResultsPage::tr("Mirror")
                                        : GalvoResultsPage::tr("Paper");
}

// Held-out RMS when both have one (it judges prediction, not fit), else the training RMS.
bool heldOutComparable(const GalvoCalibration& a, const GalvoCalibration& b) {
  return std::isfinite(a.holdout_rms_mm) && std::isfinite(b.holdout_rms_mm);
}
double score(const GalvoCalibration& c, bool held_out) {
  return held_out ? c.holdout_rms_mm : c.rms_mm;
}

QString mm(double v, int decimals = 4) {
  return std::isfinite(v) ? GalvoResultsPage::tr("%1 mm").arg(number(v, decimals))
                          : GalvoResultsPage::tr("n/a (too few voltages)");
}

QString vec(const Eigen::Vector3d& v, int decimals) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(number(v.x(), decimals), number(v.y(), decimals), number(v.z(), decimals));
}

}  // namespace

GalvoResultsPage::GalvoResultsPage(Workbench& workbench, GalvoWizardState& state, QWidget* parent)
    : QWizardPage(parent), workbench_(workbench), state_(state) {
  setTitle(tr("Galvo calibration: results"));
  setSubTitle(tr("Check the figures, then save the galvo section into the calibration file."));
  auto* layout = new QHBoxLayout(this);
  auto* left = new QVBoxLayout;
  summary_ = new QLabel(this);
  summary_->setTextFormat(Qt::RichText);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  left->addWidget(summary_);
  left->addWidget(new QLabel(tr("Skipped:"), this));
  skipped_ = new QListWidget(this);
  skipped_->setWordWrap(true);
  left->addWidget(skipped_, 1);
  auto* save_row = new QHBoxLayout;
  save_ = new QPushButton(tr("Save to calibration file"), this);
  save_row->addWidget(save_);
  save_row->addStretch(1);
  left->addLayout(save_row);
  save_status_ = new QLabel(this);
  save_status_->setWordWrap(true);
  left->addWidget(save_status_);
  auto* left_widget = new QWidget(this);
  left_widget->setLayout(left);
  left_widget->setFixedWidth(430);
  layout->addWidget(left_widget);

  tabs_ = new QTabWidget(this);
  rms_plot_ = new widgets::PlotWidget(tabs_);
  phi_plot_ = new widgets::PlotWidget(tabs_);
  residual_plot_ = new widgets::PlotWidget(tabs_);
  scene_ = new widgets::SceneView(tabs_);
  tabs_->addTab(rms_plot_, tr("Plane RMS"));
  tabs_->addTab(phi_plot_, tr("Angle phi(U)"));
  tabs_->addTab(residual_plot_, tr("Angle residuals"));
  tabs_->addTab(scene_, tr("3D"));
  layout->addWidget(tabs_, 1);
  connect(save_, &QPushButton::clicked, this, &GalvoResultsPage::save);
}

void GalvoResultsPage::initializePage() {
  save_status_->setText(state_.saved ? tr("Saved.") : tr("Not saved yet."));
  save_->setEnabled(state_.result.has_value());
  if (!state_.result) {
    summary_->setText(tr("No result: solve first."));
    return;
  }
  showSummary();
  showSkipped();
  showPlots();
  BoardSpec board;
  try {
    board = sessionBoard(workbench_.sessionDir());  // the board the poses were captured with
  } catch (const std::exception&) {                 // the 3D view then shows no boards
  }
  std::vector<double> voltages;
  for (const auto& p : state_.result->calibration.planes) voltages.push_back(p.voltage);
  showGalvoScene(*scene_, state_.result->calibration.model, voltages,
                 board.pointCount() > 0 ? state_.display_boards : std::vector<Pose>{}, board);
}

QString GalvoResultsPage::summaryText() const {
  return QTextDocumentFragment::fromHtml(summary_->text()).toPlainText();
}
QString GalvoResultsPage::saveStatus() const { return save_status_->text(); }

void GalvoResultsPage::showSummary() {
  const ops::CalibrateGalvoResult& r = *state_.result;
  const GalvoCalibration& c = r.calibration;
  const GalvoModel& m = c.model;
  QString html = QStringLiteral("<table cellspacing='3'>");
  auto row = [&html](const QString& key, const QString& value) {
    html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(key, value);
  };
  double lo = 0, hi = 0;
  if (!c.planes.empty()) {
    lo = c.planes.front().voltage;
    hi = c.planes.back().voltage;
  }
  row(tr("Model"), ModelName(m.type));
  row(tr("Voltages"),
      tr("%1 calibrated, %2 to %3 V").arg(c.planes.size()).arg(number(lo, 3), number(hi, 3)));
  row(tr("Board poses used"), QString::number(r.poses_used));
  row(tr("RMS"), mm(c.rms_mm));
  row(tr("Held-out RMS"), mm(c.holdout_rms_mm));
  row(tr("%1 model RMS").arg(ModelName(r.other.model.type)), mm(r.other.rms_mm));
  row(tr("%1 model held-out RMS").arg(ModelName(r.other.model.type)), mm(r.other.holdout_rms_mm));
  row(tr("Axis direction (cam)"), vec(m.T_cam_galvo.linear().col(0), 5));
  row(tr("Point on the axis (cam)"), vec(m.T_cam_galvo.translation(), 2) + tr(" mm"));
  row(tr("Reference voltage u0"), tr("%1 V").arg(number(m.u0, 4)));
  QString phi = tr("c0 = %1 deg").arg(number(m.phi_coeffs[0] * kDeg, 5));
  phi += tr(", c1 = %1 deg/V (%2 rad/V)")
             .arg(number(m.phi_coeffs[1] * kDeg, 6), number(m.phi_coeffs[1], 7));
  if (m.phi_coeffs.size() > 2)
    phi += tr(", c2 = %1 deg/V^2").arg(number(m.phi_coeffs[2] * kDeg, 6));
  row(tr("phi(U) = c0 + c1 (U - u0)%1")
          .arg(m.phi_coeffs.size() > 2 ? tr(" + c2 (U - u0)^2") : QString()),
      phi);
  if (m.type == GalvoModelType::Mirror)
    row(tr("Mirror"),
        tr("offset e = %1 mm, incidence beta = %2 deg (held fixed)")
            .arg(number(m.mirror_offset_mm, 3), number(m.mirror_angle_rad * kDeg, 1)));
  // Not the galvo's repeatability alone: board-pose error is in it too, and usually dominates.
  row(tr("Plane angle scatter"),
      tr("%1 mdeg (1 sigma of the plane angles about phi(U): board-pose error and galvo "
         "repeatability together, an upper bound on the galvo's own)")
          .arg(number(c.phi_jitter_rad * kDeg * 1000, 2)));
  row(tr("Solve time"), tr("%1 s").arg(number(r.seconds, 1)));
  html += QStringLiteral("</table>");

  // Which model explains the data better: held-out voltages judge prediction, not fit.
  const bool held = heldOutComparable(c, r.other);
  const bool chosen_better = score(c, held) <= score(r.other, held);
  const GalvoCalibration& better = chosen_better ? c : r.other;
  const GalvoCalibration& worse = chosen_better ? r.other : c;
  QString verdict =
      tr("The %1 model explains the data better: %2 %3 against %4 for the %5 model.")
          .arg(modelName(better.model.type),
               held ? tr("held-out RMS") : tr("RMS (too few voltages to hold out)"),
               mm(score(better, held)), mm(score(worse, held)), modelName(worse.model.type));
  if (!chosen_better)
    verdict +=
        tr(" The %1 model is kept because the setup asked for it.").arg(modelName(c.model.type));
  html += QStringLiteral("<p>%1</p>").arg(verdict);
  summary_->setText(html);
}

void GalvoResultsPage::showSkipped() {
  const ops::CalibrateGalvoResult& r = *state_.result;
  skipped_->clear();
  for (const auto& s : r.skipped_poses)
    skipped_->addItem(tr("Pose %1").arg(QString::fromStdString(s)));
  for (const auto& s : r.skipped_voltages)
    skipped_->addItem(tr("Voltage: %1").arg(QString::fromStdString(s)));
  for (const auto& im : r.images)
    if (!im.skipped.empty())
      skipped_->addItem(tr("Image %1/%2: %3")
                            .arg(QString::fromStdString(im.pose), QString::fromStdString(im.file),
                                 QString::fromStdString(im.skipped)));
  if (skipped_->count() == 0) skipped_->addItem(tr("Nothing: every pose and voltage was used."));
}

void GalvoResultsPage::showPlots() {
  const ops::CalibrateGalvoResult& r = *state_.result;
  const GalvoCalibration& c = r.calibration;
  std::vector<QString> categories;
  for (const auto& p : c.planes) categories.push_back(number(p.voltage, 3));

  rms_plot_->clear();
  rms_plot_->setTitle(tr("Point-to-plane RMS per voltage"));
  rms_plot_->setXLabel(tr("Galvo voltage"), tr("V"));
  rms_plot_->setYLabel(tr("RMS"), tr("mm"));
  rms_plot_->addBars(tr("%1 model").arg(ModelName(c.model.type)), categories, c.plane_rms_mm);
  if (r.other.plane_rms_mm.size() == categories.size())
    rms_plot_->addBars(tr("%1 model").arg(ModelName(r.other.model.type)), categories,
                       r.other.plane_rms_mm);

  // phi(U): the measured plane of each voltage is the model's angle plus its residual.
  phi_plot_->clear();
  phi_plot_->setTitle(tr("Beam angle phi(U)"));
  phi_plot_->setXLabel(tr("Galvo voltage"), tr("V"));
  phi_plot_->setYLabel(tr("phi"), tr("deg"));
  std::vector<QPointF> measured, fitted;
  for (size_t i = 0; i < c.planes.size() && i < c.phi_residuals_rad.size(); ++i) {
    const double u = c.planes[i].voltage;
    measured.emplace_back(u, (c.model.phi(u) + c.phi_residuals_rad[i]) * kDeg);
  }
  if (!c.planes.empty()) {
    const double lo = c.planes.front().voltage, hi = c.planes.back().voltage;
    for (int i = 0; i <= 60; ++i) {
      const double u = lo + (hi - lo) * i / 60.0;
      fitted.emplace_back(u, c.model.phi(u) * kDeg);
    }
  }
  phi_plot_->addLine(tr("Fitted phi(U)"), fitted);
  phi_plot_->addScatter(tr("Measured plane per voltage"), measured, 6);

  residual_plot_->clear();
  residual_plot_->setTitle(tr("Measured plane angle minus fitted phi(U)"));
  residual_plot_->setXLabel(tr("Galvo voltage"), tr("V"));
  residual_plot_->setYLabel(tr("Residual"), tr("mdeg"));
  std::vector<double> residuals;
  for (double e : c.phi_residuals_rad) residuals.push_back(e * kDeg * 1000);
  residual_plot_->addBars(tr("Residual"), categories, residuals);
  residual_plot_->addHorizontalLine(tr("Zero"), 0, Qt::SolidLine, QColor(120, 120, 120));
}

bool GalvoResultsPage::save() {
  auto fail = [this](const QString& why) {
    save_status_->setStyleSheet(QStringLiteral("color:#c0392b"));
    save_status_->setText(why);
    workbench_.log(LogLevel::Error, tr("Galvo calibration not saved: %1").arg(why));
    return false;
  };
  if (!state_.result || !state_.camera) return fail(tr("nothing to save: solve first."));
  const fs::path out = workbench_.calibrationFile();
  if (out.empty()) return fail(tr("no calibration file chosen."));
  try {
    // The file's other sections (hand-eye, tool) stay (the file as it is on disk, else the
    // calibration the workbench holds); the planes go with the camera they were solved with, as
    // ops::calibrateGalvoFromSession writes them.
    const RigCalibration base = fs::exists(out)
                                    ? readCalibration(out)
                                    : workbench_.calibration().value_or(RigCalibration{});
    ops::CalibrateGalvoResult result = *state_.result;  // with the captures it was solved from
    ops::recordSessionCaptures(result.section.provenance, workbench_.sessionDir(), "galvo");
    writeCalibration(out, ops::withGalvoResult(base, *state_.camera, result));
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  state_.saved = true;
  save_status_->setStyleSheet(QString());
  save_status_->setText(
      tr("Saved the galvo section to '%1'.").arg(QString::fromStdString(out.string())));
  workbench_.log(LogLevel::Info, save_status_->text());
  workbench_.reloadCalibration();
  return true;
}

}  // namespace stria::gui
