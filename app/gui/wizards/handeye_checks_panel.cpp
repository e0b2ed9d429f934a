#include "app/gui/wizards/handeye_checks_panel.h"

#include <QFormLayout>
#include <QLabel>
#include <QProgressBar>
#include <cmath>

#include "app/gui/workbench.h"

namespace stria::gui {
namespace {
// The meter's colours: below the solver's minimum (motion_check.h defaults), fair, good.
constexpr double kMinDeg = 5, kGoodRotationDeg = 20, kGoodSpreadDeg = 30;

void setMeter(QProgressBar* bar, double value_deg, double good_deg) {
  bar->setValue(static_cast<int>(std::lround(std::min(value_deg, double(bar->maximum())))));
  bar->setFormat(QString::fromUtf8("%1\u00b0").arg(value_deg, 0, 'f', 1));
  const char* colour = value_deg < kMinDeg    ? "#c62828"
                       : value_deg < good_deg ? "#ef8f00"
                                              : "#2e7d32";
  bar->setStyleSheet(QString("QProgressBar::chunk { background: %1; }").arg(colour));
}

QProgressBar* meter(QWidget* parent, int max_deg, const QString& tip) {
  auto* bar = new QProgressBar(parent);
  bar->setRange(0, max_deg);
  bar->setValue(0);
  bar->setFormat("-");
  bar->setToolTip(tip);
  bar->setAlignment(Qt::AlignCenter);
  return bar;
}
}  // namespace

QString boardPoseText(const BoardPose& pose) {
  const Eigen::Vector3d t = pose.T_cam_board.translation();
  const double tilt =
      std::acos(std::min(1.0, std::abs(pose.T_cam_board.linear()(2, 2)))) * 180.0 / M_PI;
  return HandEyeChecksPanel::tr("%1 mm away, tilted %2 deg, PnP %3 px")
      .arg(number(t.norm(), 1), number(tilt, 1), number(pose.rms_px, 3));
}

HandEyeChecksPanel::HandEyeChecksPanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  live_ = new QLabel(tr("-"), this);
  last_ = new QLabel(tr("no capture yet"), this);
  rotation_ = meter(this, 60,
                    tr("Largest rotation between two stations (at least 5 deg; 20 deg or more "
                       "determines the rotation well)"));
  spread_ = meter(this, 90,
                  tr("How far the rotation axes spread (at least 5 deg; 30 deg or more is good)"));
  motion_ = new QLabel(this);
  consistency_ = new QLabel(tr("needs 3 poses"), this);
  for (QLabel* l : {live_, last_, motion_, consistency_}) l->setWordWrap(true);
  form->addRow(tr("Board (live):"), live_);
  form->addRow(tr("Last capture:"), last_);
  form->addRow(tr("Rotation range:"), rotation_);
  form->addRow(tr("Axis spread:"), spread_);
  form->addRow(QString(), motion_);
  form->addRow(tr("Consistency:"), consistency_);
}

void HandEyeChecksPanel::setLiveBoard(bool found, const std::optional<BoardPose>& pose) {
  live_->setText(!found ? tr("not found in the image")
                 : pose ? boardPoseText(*pose)
                        : tr("found (no camera model)"));
}

void HandEyeChecksPanel::setLastCapture(const ops::HandEyeCapture* c) {
  if (!c) {
    last_->setText(tr("no capture yet"));
    return;
  }
  const QString name = QString::fromStdString(c->name);
  if (c->board)
    last_->setText(
        tr("%1: %2").arg(name, boardPoseText(*c->board)) +
        (c->problem.empty() ? QString() : " (" + QString::fromStdString(c->problem) + ")"));
  else
    last_->setText(tr("%1: %2").arg(name, QString::fromStdString(c->problem)));
}

void HandEyeChecksPanel::setChecks(const ops::HandEyeChecks& checks) {
  if (!checks.motion) {
    rotation_->setValue(0);
    rotation_->setFormat("-");
    spread_->setValue(0);
    spread_->setFormat("-");
    rotation_->setStyleSheet("");
    spread_->setStyleSheet("");
    motion_->setText(tr("%n usable pose(s); the checks need 3.", "", checks.usable));
    consistency_->setText(tr("needs 3 poses"));
    return;
  }
  setMeter(rotation_, checks.motion->max_rotation_deg, kGoodRotationDeg);
  setMeter(spread_, checks.motion->axis_spread_deg, kGoodSpreadDeg);
  motion_->setText(checks.motion_problem.empty()
                       ? tr("%n usable pose(s); the motion determines X and Y.", "", checks.usable)
                       : QString::fromStdString(checks.motion_problem));
  motion_->setStyleSheet(checks.motion_problem.empty() ? "" : "color: #b00020;");
  const auto& report = *checks.consistency;
  if (checks.inconsistent_poses.empty() && checks.inconsistent_pairs.empty()) {
    consistency_->setText(
        tr("all %1 pose pairs agree (tolerance %2 deg, %3 mm)")
            .arg(report.pairs.size())
            .arg(number(report.angle_tol_deg, 2), number(report.pitch_tol_mm, 2)));
    consistency_->setStyleSheet("");
  } else if (checks.inconsistent_poses.empty()) {
    // A few pairs just outside a 4-sigma tolerance with no pose behind them: noise, not a fault.
    QStringList pairs;
    for (const auto& n : checks.inconsistent_pairs) pairs << QString::fromStdString(n);
    consistency_->setText(tr("%1 of %2 pairs outside the tolerance (%3); no pose stands out")
                              .arg(pairs.size())
                              .arg(report.pairs.size())
                              .arg(pairs.mid(0, 3).join(", ") + (pairs.size() > 3 ? ", ..." : "")));
    consistency_->setStyleSheet("color: #a05a00;");
  } else {
    QStringList names;
    for (const auto& n : checks.inconsistent_poses) names << QString::fromStdString(n);
    consistency_->setText(tr("inconsistent: %1. Delete and capture again (a wrong robot pose, a "
                             "moved board or a misdetection).")
                              .arg(names.join(", ")));
    consistency_->setStyleSheet("color: #b00020;");
  }
}

QString HandEyeChecksPanel::consistencyText() const { return consistency_->text(); }

}  // namespace stria::gui
