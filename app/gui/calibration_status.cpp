#include "app/gui/calibration_status.h"

#include <QRegularExpression>

namespace stria::gui {
namespace {
QString when(const std::string& iso) {
  if (iso.empty()) return {};
  QString s = QString::fromStdString(iso);
  s.replace('T', ' ').remove('Z');
  return " (" + s.left(16) + ")";
}
}  // namespace

QStringList calibrationSummary(const std::optional<RigCalibration>& c) {
  QStringList out;
  if (c && c->camera)
    out << CalibrationStatus::tr("Camera: %1 px%2")
               .arg(number(c->camera->rms_px, 3), when(c->camera->solved_at));
  else
    out << CalibrationStatus::tr("Camera: not calibrated");
  if (c && c->galvo)
    out << CalibrationStatus::tr("Galvo: %1 mm%2")
               .arg(number(c->galvo->rms_mm, 3), when(c->galvo->solved_at));
  else
    out << CalibrationStatus::tr("Galvo: not calibrated");
  if (c && c->handeye)
    out << CalibrationStatus::tr("Hand-eye (%1): %2 mm, %3 deg%4")
               .arg(QString::fromStdString(c->handeye->setup), number(c->handeye->rms_trans_mm, 3),
                    number(c->handeye->rms_rot_deg, 3), when(c->handeye->solved_at));
  else
    out << CalibrationStatus::tr("Hand-eye: not calibrated");
  if (c && c->tool)
    out << CalibrationStatus::tr("Tool: done%1").arg(when(c->tool->solved_at));
  else
    out << CalibrationStatus::tr("Tool: not calibrated");
  return out;
}

CalibrationStatus::CalibrationStatus(Workbench& workbench, QWidget* parent)
    : QLabel(parent), workbench_(workbench) {
  connect(&workbench, &Workbench::calibrationChanged, this, &CalibrationStatus::refresh);
  connect(&workbench, &Workbench::projectChanged, this, &CalibrationStatus::refresh);
  refresh();
}

void CalibrationStatus::refresh() {
  // The bar shows the figures; the tooltip adds when each step was solved and the file.
  const QStringList lines = calibrationSummary(workbench_.calibration());
  QStringList short_lines;
  for (QString line : lines) short_lines << line.remove(QRegularExpression(" \\(\\d{4}-[^)]*\\)$"));
  setText(short_lines.join("  |  "));
  setToolTip(lines.join("\n") + "\n" +
             tr("Calibration file: %1")
                 .arg(workbench_.calibrationFile().empty()
                          ? tr("none")
                          : QString::fromStdString(workbench_.calibrationFile().string())));
}

}  // namespace stria::gui
