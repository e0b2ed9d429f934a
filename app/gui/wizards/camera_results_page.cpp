#include "app/gui/wizards/camera_results_page.h"

#include "app/gui/confirm.h"

#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "app/gui/wizards/camera_wizard.h"
#include "app/gui/workbench.h"
#include "core/camera/detect.h"
#include "core/io/calibration_file.h"
#include "core/ops/provenance.h"
#include "widgets/live_view.h"
#include "widgets/plot_widget.h"

namespace stria::gui {
namespace fs = std::filesystem;
namespace {

QString stem(const std::string& file) {
  return QString::fromStdString(fs::path(file).stem().string());
}

QString row(const QString& name, double value, double sigma, const QString& unit, int decimals) {
  return QStringLiteral(
             "<tr><td>%1</td><td align=right>%2</td><td>&plusmn; %3</td><td>%4</td></tr>")
      .arg(name, QString::number(value, 'f', decimals), QString::number(sigma, 'f', decimals),
           unit);
}

CameraSection cameraSection(const ops::CalibrateCameraResult& r, const BoardSpec& board) {
  const CameraCalibrationResult& c = r.calibration;
  CameraSection s;
  s.model = c.model;
  s.rms_px = c.rms_px;
  s.std_fx = c.std_fx;
  s.std_fy = c.std_fy;
  s.std_cx = c.std_cx;
  s.std_cy = c.std_cy;
  s.std_dist = c.std_dist;
  s.views_used = static_cast<int>(r.used_files.size());
  s.board = board.toString();
  s.flags = ops::flagsText(c.flags);
  s.solved_at = utcNowIso8601();
  ops::CalibrateCameraOptions o;  // what the provenance records: the board and the flags
  o.board = board;
  o.flags = c.flags;
  s.provenance = ops::cameraProvenance(o, r.used_files);
  return s;
}

}  // namespace

CameraResultsPage::CameraResultsPage(CameraWizard& wizard) : wizard_(wizard) {
  setTitle(tr("Results"));
  setSubTitle(
      tr("Check the numbers and the per-view errors, then save the camera section into "
         "the calibration file. Click a bar to see that view."));
  parameters_ = new QLabel(this);
  parameters_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* numbers_box = new QGroupBox(tr("Camera model"), this);
  numbers_box->setMaximumWidth(380);
  auto* numbers_layout = new QVBoxLayout(numbers_box);
  numbers_layout->addWidget(parameters_);
  numbers_layout->addWidget(summary_);
  numbers_layout->addStretch();

  plot_ = new widgets::PlotWidget(this);
  plot_->setTitle(tr("Reprojection error per view"));
  plot_->setXLabel(tr("View"));
  plot_->setYLabel(tr("RMS"), tr("px"));
  plot_->setMinimumHeight(260);
  view_ = new widgets::LiveView(this);
  view_->setMinimumSize(320, 256);
  view_caption_ = new QLabel(tr("Click a bar to show the view."), this);
  view_caption_->setWordWrap(true);
  auto* right = new QVBoxLayout;
  right->addWidget(plot_, 2);
  right->addWidget(view_caption_);
  right->addWidget(view_, 3);

  save_ = new QPushButton(tr("Save to calibration file"), this);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* top = new QHBoxLayout;
  top->addWidget(numbers_box, 2);
  top->addLayout(right, 3);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(save_);
  bottom->addWidget(status_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top, 1);
  layout->addLayout(bottom);

  connect(save_, &QPushButton::clicked, this, &CameraResultsPage::save);
  connect(plot_, &widgets::PlotWidget::itemClicked, this, [this](const QString&, int index) {
    const auto& r = wizard_.lastResult();
    if (!r || index < 0 || index >= static_cast<int>(r->calibration.views.size())) return;
    const QString name = stem(r->calibration.views[index].name);
    showView(name);
    emit wizard_.viewSelected(name);
  });
  connect(&wizard_, &CameraWizard::resultChanged, this, [this] {
    saved_ = false;
    if (wizard_.currentPage() == this) fill();
  });
}

void CameraResultsPage::initializePage() { fill(); }

QString CameraResultsPage::summaryText() const { return parameters_->text() + summary_->text(); }

void CameraResultsPage::fill() {
  plot_->clear();
  view_->setImage({});
  shown_.clear();
  const auto& r = wizard_.lastResult();
  save_->setEnabled(r.has_value());
  if (!r) {
    parameters_->setText(tr("No result: solve on the previous page."));
    summary_->clear();
    return;
  }
  const CameraCalibrationResult& c = r->calibration;
  const CameraModel& m = c.model;
  QString table = QStringLiteral("<table cellspacing=4>");
  table += row(QStringLiteral("f<sub>x</sub>"), m.fx, c.std_fx, tr("px"), 2);
  table += row(QStringLiteral("f<sub>y</sub>"), m.fy, c.std_fy, tr("px"), 2);
  table += row(QStringLiteral("c<sub>x</sub>"), m.cx, c.std_cx, tr("px"), 2);
  table += row(QStringLiteral("c<sub>y</sub>"), m.cy, c.std_cy, tr("px"), 2);
  const double dist[5] = {m.dist.k1, m.dist.k2, m.dist.p1, m.dist.p2, m.dist.k3};
  const char* names[5] = {"k<sub>1</sub>", "k<sub>2</sub>", "p<sub>1</sub>", "p<sub>2</sub>",
                          "k<sub>3</sub>"};
  for (int i = 0; i < 5; ++i)
    table += row(QString::fromLatin1(names[i]), dist[i], c.std_dist[i], QString(), 5);
  table += QStringLiteral("</table>");
  parameters_->setText(table);

  QString summary = tr("<p><b>RMS reprojection error: %1 px</b><br>Image %2 × %3 px<br>"
                       "Views used: %4, rejected: %5</p>")
                        .arg(c.rms_px, 0, 'f', 3)
                        .arg(r->image_size.width)
                        .arg(r->image_size.height)
                        .arg(r->used_files.size())
                        .arg(r->rejected.size());
  for (const ops::RejectedView& v : r->rejected)
    summary += tr("%1: %2<br>").arg(stem(v.file), QString::fromStdString(v.reason).toHtmlEscaped());
  if (!r->outliers.empty()) {
    QStringList outliers;
    for (const auto& o : r->outliers) outliers << stem(o);
    summary += tr("<p>Outlier views (over 3× the median RMS): %1</p>")
                   .arg(outliers.join(QStringLiteral(", ")));
  }
  if (r->cross_validation)
    summary += tr("<p>Leave-one-out RMS: %1 px (mean over the views)</p>")
                   .arg(r->cross_validation->mean_rms_px, 0, 'f', 3);
  summary += tr("<p>Image cells covered: %1 %</p>").arg(qRound(100 * c.coverage.cell_fraction));
  summary_->setText(summary);

  std::vector<QString> categories;
  std::vector<double> rms, view_rms;
  std::vector<int> outlier_bars;
  for (size_t i = 0; i < c.views.size(); ++i) {
    categories.push_back(stem(c.views[i].name));
    rms.push_back(c.views[i].rms_px);
    if (std::find(r->outliers.begin(), r->outliers.end(), c.views[i].name) != r->outliers.end())
      outlier_bars.push_back(static_cast<int>(i));
  }
  plot_->addBars(tr("RMS"), categories, rms);
  plot_->setHighlighted(tr("RMS"), outlier_bars);
  if (!rms.empty()) {
    view_rms = rms;
    std::nth_element(view_rms.begin(), view_rms.begin() + view_rms.size() / 2, view_rms.end());
    plot_->addHorizontalLine(tr("Outlier limit (3× median)"), 3 * view_rms[view_rms.size() / 2]);
  }
  plot_->addHorizontalLine(tr("Overall RMS"), c.rms_px, Qt::DotLine);
  showStatus(tr("Not saved yet. Calibration file: %1")
                 .arg(QString::fromStdString(wizard_.workbench().calibrationFile().string())),
             false);
}

void CameraResultsPage::showView(const QString& name) {
  const auto& r = wizard_.lastResult();
  if (!r) return;
  const auto& views = r->calibration.views;
  const auto it = std::find_if(views.begin(), views.end(),
                               [&](const ViewResult& v) { return stem(v.name) == name; });
  if (it == views.end()) return;
  const cv::Mat image = cv::imread(it->name, cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    showStatus(tr("'%1' cannot be read").arg(QString::fromStdString(it->name)), true);
    return;
  }
  // Reprojected corners from the solved model and the view's pose; observed = reprojected +
  // residual (what the solve measured), so nothing is detected again here.
  std::vector<cv::Point2f> observed, reprojected;
  const CameraModel& model = r->calibration.model;
  const auto points = wizard_.board().objectPoints();
  if (points.size() == it->residuals_px.size()) {
    for (size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector2d uv =
          model.project(it->T_cam_board * Eigen::Vector3d(points[k].x, points[k].y, points[k].z));
      reprojected.emplace_back(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
      observed.push_back(reprojected.back() + it->residuals_px[k]);
    }
  }
  view_->setImage(toGray8(image));
  view_->setCorners(observed, !observed.empty());
  view_->setStripePoints(reprojected);
  shown_ = name;
  view_caption_->setText(tr("%1: RMS %2 px. Green: detected corners, cyan: reprojected by the "
                            "solved model.")
                             .arg(name)
                             .arg(it->rms_px, 0, 'f', 3));
}

bool CameraResultsPage::save() {
  const auto& r = wizard_.lastResult();
  if (!r) return false;
  Workbench& wb = wizard_.workbench();
  fs::path file = wb.calibrationFile();
  if (file.empty()) {
    const QString path = QFileDialog::getSaveFileName(this, tr("Calibration file"),
                                                      QStringLiteral("calibration.yaml"),
                                                      tr("Calibration (*.yaml *.yml)"));
    if (path.isEmpty()) return false;
    file = path.toStdString();
    wb.setCalibrationFile(file);
  }
  try {
    RigCalibration calib = calibrationToUpdate(file, {}, RigCalibration{});
    if (calib.camera) {
      QString text = tr("%1 has a camera section (solved %2, RMS %3 px). Replace it?")
                         .arg(QString::fromStdString(file.string()),
                              QString::fromStdString(calib.camera->solved_at))
                         .arg(calib.camera->rms_px, 0, 'f', 3);
      if (calib.galvo || calib.handeye)
        text += QLatin1Char('\n') + tr("Its galvo and hand-eye sections were solved with the old "
                                       "camera model: solve them again afterwards.");
      if (!confirm(this, tr("Save camera calibration"), text)) return false;
    }
    calib.camera = cameraSection(*r, wizard_.board());
    calib.software_version.clear();  // written as this version
    writeCalibration(file, calib);
  } catch (const std::exception& e) {
    const QString error = QString::fromStdString(e.what());
    showStatus(error, true);
    wb.log(LogLevel::Error, tr("Saving the camera calibration failed: %1").arg(error));
    QMessageBox::warning(this, tr("Save camera calibration"), error);
    return false;
  }
  saved_ = true;
  const QString text = tr("Camera section saved to %1").arg(QString::fromStdString(file.string()));
  showStatus(text, false);
  wb.log(LogLevel::Info, text);
  wb.reloadCalibration();
  return true;
}

void CameraResultsPage::showStatus(const QString& text, bool error) {
  status_->setStyleSheet(error ? QStringLiteral("color: #c0392b;") : QString());
  status_->setText(text);
}

}  // namespace stria::gui
