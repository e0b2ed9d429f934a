#pragma once
// The hand-eye capture page's live checks: the board pose measured in the live image and in the
// last capture, the motion-diversity meter (largest relative rotation and rotation-axis spread,
// core/handeye/motion_check.h) and the pair consistency check naming the poses that disagree
// (core/handeye/consistency.h).
#include <QWidget>
#include <optional>

#include "core/ops/handeye_captures.h"

class QLabel;
class QProgressBar;

namespace stria::gui {

class HandEyeChecksPanel : public QWidget {
  Q_OBJECT
 public:
  explicit HandEyeChecksPanel(QWidget* parent = nullptr);

  void setLiveBoard(bool found, const std::optional<BoardPose>& pose);
  void setLastCapture(const ops::HandEyeCapture* capture);  // null: none yet
  void setChecks(const ops::HandEyeChecks& checks);

  QString consistencyText() const;

 private:
  QLabel* live_ = nullptr;
  QLabel* last_ = nullptr;
  QProgressBar* rotation_ = nullptr;
  QProgressBar* spread_ = nullptr;
  QLabel* motion_ = nullptr;
  QLabel* consistency_ = nullptr;
};

// "752.3 mm away, tilted 12.4 deg, PnP 0.08 px" for a measured board pose.
QString boardPoseText(const BoardPose& pose);

}  // namespace stria::gui
