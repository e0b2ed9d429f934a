#include "app/gui/wizards/handeye_results_page.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

#include "app/gui/workbench.h"
#include "core/io/calibration_file.h"
#include "core/ops/provenance.h"
#include "core/robot/positioning.h"
#include "widgets/plot_widget.h"

namespace stria::gui {
namespace {

RotationConvention robotConvention(const Workbench& workbench) {
  const auto d = workbench.devices();
  try {
    if (d.robot) return parseRotationConvention(d.robot->convention());
  } catch (const std::exception&) {
  }
  return RotationConvention::KukaABC;
}

QString vec(const Eigen::Vector3d& v, int decimals) {
  return QString("%1, %2, %3")
      .arg(number(v.x(), decimals), number(v.y(), decimals), number(v.z(), decimals));
}

QString row(const QString& name, const QString& value) {
  return QString("<tr><td style='padding-right:12px'><b>%1</b></td><td>%2</td></tr>")
      .arg(name.toHtmlEscaped(), value.toHtmlEscaped());
}

widgets::PlotWidget* plot(QWidget* parent, const QString& title, const QString& unit) {
  auto* p = new widgets::PlotWidget(parent);
  p->setTitle(title);
  p->setXLabel(HandEyeResultsPage::tr("pose"));
  p->setYLabel(HandEyeResultsPage::tr("residual"), unit);
  p->setHighlightLabel(HandEyeResultsPage::tr("Inconsistent"));
  p->setMinimumHeight(220);
  return p;
}

}  // namespace

HandEyeResultsPage::HandEyeResultsPage(Workbench& workbench, HandEyeWizardState& state,
                                       QWidget* parent)
    : QWizardPage(parent), workbench_(workbench), state_(state) {
  setTitle(tr("Hand-eye and tool: results"));
  setSubTitle(tr("The chosen solution. Save it into the project's calibration file."));
  auto* layout = new QVBoxLayout(this);
  auto* pose_box = new QGroupBox(tr("Poses"), this);
  auto* pose_layout = new QVBoxLayout(pose_box);
  poses_ = new QLabel(pose_box);
  poses_->setTextFormat(Qt::RichText);
  poses_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  poses_->setWordWrap(true);
  pose_layout->addWidget(poses_);
  layout->addWidget(pose_box);
  auto* plots = new QHBoxLayout;
  trans_plot_ = plot(this, tr("Translation residual per pose"), tr("mm"));
  rot_plot_ = plot(this, tr("Rotation residual per pose"), tr("deg"));
  reproj_plot_ = plot(this, tr("Reprojection RMS per view"), tr("px"));
  plots->addWidget(trans_plot_);
  plots->addWidget(rot_plot_);
  plots->addWidget(reproj_plot_);
  layout->addLayout(plots, 1);
  skipped_ = new QLabel(this);
  skipped_->setWordWrap(true);
  layout->addWidget(skipped_);
  auto* save_row = new QHBoxLayout;
  save_ = new QPushButton(tr("Save to calibration file"), this);
  save_row->addWidget(save_);
  save_row->addStretch();
  layout->addLayout(save_row);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  connect(save_, &QPushButton::clicked, this, &HandEyeResultsPage::save);
}

void HandEyeResultsPage::initializePage() {
  showPoses();
  showPlots();
  status_->setText(state_.saved
                       ? tr("Saved.")
                       : tr("Not saved yet: the calibration file '%1' is unchanged.")
                             .arg(QString::fromStdString(workbench_.calibrationFile().string())));
}

QString HandEyeResultsPage::statusText() const { return status_->text(); }
QString HandEyeResultsPage::poseText() const { return poses_->text(); }

void HandEyeResultsPage::showPoses() {
  if (!state_.result) {
    poses_->setText(tr("No solution."));
    return;
  }
  const auto& r = *state_.result;
  const RotationConvention conv = robotConvention(workbench_);
  const bool e2h = r.setup == "eye-to-hand";
  const bool refined = r.method == "refined";
  auto pose = [&](const Pose& T) { return QString::fromStdString(formatPose(T, conv)); };
  auto stdText = [&](const handeye::PoseStd& s) {
    return refined ? tr("%1 mm; %2 deg (1 sigma, about the parent frame's axes)")
                         .arg(vec(s.trans_mm, 3), vec(s.rot_deg, 4))
                   : tr("estimated for the refined solution only");
  };
  QString html = "<table>";
  html += row(tr("Method"), QString::fromStdString(r.method));
  html += row(e2h ? tr("X = T_base_cam (camera in the robot base)")
                  : tr("X = T_flange_cam (camera on the flange)"),
              pose(r.chosen.X));
  html += row(tr("  std of X"), stdText(r.refined.std_X));
  html += row(e2h ? tr("Y = T_flange_board (board on the flange)")
                  : tr("Y = T_base_board (board in the robot base)"),
              pose(r.chosen.Y));
  html += row(tr("  std of Y"), stdText(r.refined.std_Y));
  if (r.T_flange_tool) {
    html += row(tr("T_flange_tool (tool frame, Eq. 11)"), pose(*r.T_flange_tool));
    html += row(tr("  from the drawing T_tool_board"), pose(*r.T_tool_board));
  } else {
    html += row(tr("T_flange_tool"),
                e2h ? tr("not computed (no mount drawing)") : tr("not computed (eye-in-hand)"));
  }
  for (const auto& m : r.methods)
    if (m.method == r.method)
      html += row(tr("Residual RMS"),
                  tr("%1 deg, %2 mm").arg(number(m.rms.rot_deg, 4), number(m.rms.trans_mm, 3)) +
                      (r.rms_reproj_px >= 0 && refined
                           ? tr("; reprojection %1 px").arg(number(r.rms_reproj_px, 3))
                           : QString()));
  html += row(tr("Poses used"), QString::number(r.poses_used));
  html += "</table>";
  poses_->setText(html);
}

void HandEyeResultsPage::showPlots() {
  for (auto* p : {trans_plot_, rot_plot_, reproj_plot_}) p->clear();
  skipped_->clear();
  if (!state_.result) return;
  const auto& r = *state_.result;
  std::vector<QString> names;
  std::vector<double> trans, rot, reproj;
  std::vector<int> bad;
  bool has_reproj = false;
  for (size_t i = 0; i < r.residuals.size(); ++i) {
    const auto& res = r.residuals[i];
    names.push_back(QString::fromStdString(res.name));
    trans.push_back(res.trans_mm);
    rot.push_back(res.rot_deg);
    reproj.push_back(res.reproj_px);
    has_reproj |= res.reproj_px >= 0;
    if (std::find(r.inconsistent_poses.begin(), r.inconsistent_poses.end(), res.name) !=
        r.inconsistent_poses.end())
      bad.push_back(static_cast<int>(i));
  }
  trans_plot_->addBars(tr("translation"), names, trans);
  rot_plot_->addBars(tr("rotation"), names, rot);
  trans_plot_->setHighlighted(tr("translation"), bad);
  rot_plot_->setHighlighted(tr("rotation"), bad);
  reproj_plot_->setVisible(has_reproj);
  if (has_reproj) {
    reproj_plot_->addBars(tr("reprojection"), names, reproj);
    reproj_plot_->setHighlighted(tr("reprojection"), bad);
  }
  QStringList text;
  for (const auto& s : r.skipped_views) text << QString::fromStdString(s);
  skipped_->setText(text.isEmpty() ? tr("No views skipped.")
                                   : tr("Skipped views: %1").arg(text.join("; ")));
}

void HandEyeResultsPage::save() {
  if (!state_.result) {
    status_->setText(tr("Nothing to save: solve first."));
    return;
  }
  const std::filesystem::path file = workbench_.calibrationFile();
  const QString name = QString::fromStdString(file.string());
  try {
    // The result on show, into the project's file with its other sections kept (the file as it
    // is on disk, else the calibration the workbench holds), as ops::calibrateHandEye keeps them.
    const RigCalibration base = std::filesystem::exists(file)
                                    ? readCalibration(file)
                                    : workbench_.calibration().value_or(RigCalibration{});
    RigCalibration out = ops::withHandEyeResult(base, *state_.result);
    // The board poses were measured with the workbench's camera section (the setup page's).
    const auto& held = workbench_.calibration();
    const CameraSection* camera = held && held->camera ? &*held->camera
                                  : base.camera        ? &*base.camera
                                                       : nullptr;
    ops::stampHandEyeProvenance(out, camera, state_.session, {}, {},
                                state_.result->tool_section.has_value());
    writeCalibration(file, out);
  } catch (const std::exception& e) {
    status_->setStyleSheet("color: #b00020;");
    status_->setText(tr("Saving to '%1' failed: %2").arg(name, QString::fromStdString(e.what())));
    workbench_.log(LogLevel::Error, status_->text());
    return;
  }
  state_.saved = true;
  status_->setStyleSheet("");
  status_->setText(state_.result->T_flange_tool
                       ? tr("Saved the handeye and tool sections to '%1'.").arg(name)
                       : tr("Saved the handeye section to '%1'.").arg(name));
  workbench_.log(LogLevel::Info, status_->text());
  workbench_.reloadCalibration();
}

}  // namespace stria::gui
