#pragma once
// The hand-eye capture page's camera view: the live image (gui::LiveFeed) with the board
// corners found in it, detected on a worker thread a few times a second, and the board pose
// measured from them with the calibrated camera. After a capture it shows that image and its
// corners for a moment, so the user sees what was stored.
#include <QElapsedTimer>
#include <QWidget>
#include <memory>
#include <optional>

#include "app/gui/live_feed.h"
#include "core/camera/board.h"
#include "core/camera/board_pose.h"
#include "core/camera/camera_model.h"

class QCheckBox;
class QLabel;

namespace stria::widgets {
class LiveView;
}

namespace stria::gui {

class Task;

class HandEyeLivePanel : public QWidget {
  Q_OBJECT
 public:
  explicit HandEyeLivePanel(QWidget* parent = nullptr);
  ~HandEyeLivePanel() override;

  // Starts the live image of `camera` (when the Live box is ticked); the board is looked for in
  // it and, with a camera model, its pose measured.
  void start(devices::Camera* camera, const BoardSpec& board,
             const std::optional<CameraModel>& model);
  void stop();
  void setLiveEnabled(bool on);
  // Shows a captured image with its corners (held for ~1.5 s before the live image resumes).
  void showCapture(const cv::Mat& image, const std::vector<cv::Point2f>& corners, bool found);
  widgets::LiveView* view() const { return view_; }

 signals:
  // The board in the newest analysed live frame: nullopt when not found (or no camera model).
  void liveBoard(bool found, const std::optional<stria::BoardPose>& pose);

 private:
  void onFrame();
  void startDetection(const cv::Mat& image);

  widgets::LiveView* view_ = nullptr;
  QCheckBox* live_ = nullptr;
  LiveFeed feed_;
  devices::Camera* camera_ = nullptr;
  BoardSpec board_;
  std::optional<CameraModel> model_;
  Task* detect_ = nullptr;
  QElapsedTimer since_detect_, hold_;
  bool holding_ = false;
};

}  // namespace stria::gui

Q_DECLARE_METATYPE(std::optional<stria::BoardPose>)
