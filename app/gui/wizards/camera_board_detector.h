#pragma once
// Board detection off the GUI thread for the capture page. Live frames: only the newest waiting
// frame is kept (older ones are dropped), so the overlay and the stillness test never lag
// behind the camera. Captured views: queued, each detected once (for the coverage meter and the
// thumbnails), ahead of live frames. Results arrive as signals in the GUI thread.
#include <QImage>
#include <QObject>
#include <QString>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "core/camera/board.h"
#include "core/camera/detect.h"
#include "core/devices/camera.h"

namespace stria::gui {

struct LiveDetection {
  uint64_t frame_id = 0;
  double timestamp_s = 0;
  cv::Size image_size;
  Detection detection;
};

struct ViewDetection {
  QString name;  // view_007
  bool readable = true;
  QString error;  // why not readable
  cv::Size image_size;
  Detection detection;
  QImage thumbnail;  // for the view list
};

class BoardDetector : public QObject {
  Q_OBJECT
 public:
  explicit BoardDetector(QObject* parent = nullptr);
  ~BoardDetector() override;

  void setBoard(const BoardSpec& board);
  // Replaces a live frame still waiting. Live frames and views are detected the fast way (a
  // quick check, then the sector-based detector at half size): bounded time on any scene.
  void detectLive(const devices::Frame& frame);
  void detectView(const QString& name, const cv::Mat& image);
  void detectViewFile(const QString& name, const std::filesystem::path& image);
  bool idle() const;  // nothing queued or running

  static constexpr int kThumbnailWidth = 160;

 signals:
  void liveDetected(const stria::gui::LiveDetection& result);
  void viewDetected(const stria::gui::ViewDetection& result);

 private:
  struct ViewJob {
    QString name;
    cv::Mat image;
    std::filesystem::path file;
  };
  void run();
  ViewDetection detectViewJob(const ViewJob& job, const BoardSpec& board) const;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool working_ = false;
  BoardSpec board_;
  std::optional<devices::Frame> live_;
  std::deque<ViewJob> views_;
  std::thread thread_;
};

}  // namespace stria::gui
