#pragma once
// The status bar's calibration state: which steps are done, when, and their RMS, read from the
// project's calibration file.
#include <QLabel>

#include "app/gui/workbench.h"

namespace stria::gui {

// One line per step: "Camera: 0.102 px (2026-12-13 12:00)" or "Camera: not calibrated".
QStringList calibrationSummary(const std::optional<RigCalibration>& calibration);

class CalibrationStatus : public QLabel {
  Q_OBJECT
 public:
  explicit CalibrationStatus(Workbench& workbench, QWidget* parent = nullptr);
  void refresh();

 private:
  Workbench& workbench_;
};

}  // namespace stria::gui
