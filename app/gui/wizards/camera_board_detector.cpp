#include "app/gui/wizards/camera_board_detector.h"

#include <QMetaObject>
#include <QPointer>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace stria::gui {
namespace {

QImage thumbnailOf(const cv::Mat& image) {
  if (image.empty()) return {};
  const cv::Mat gray = toGray8(image);
  const double scale = static_cast<double>(BoardDetector::kThumbnailWidth) / gray.cols;
  cv::Mat small;
  cv::resize(gray, small, {}, scale, scale, cv::INTER_AREA);
  return QImage(small.data, small.cols, small.rows, static_cast<int>(small.step),
                QImage::Format_Grayscale8)
      .copy();
}

// The live view and the coverage need speed more than the last 0.01 px, and a bounded time on
// any scene: OpenCV's quick chessboard check on a half-size image first (milliseconds; an
// image without a board ends here), then the sector-based detector on the half-size image,
// mapped back (pixel centres at integers: u = 2 u_half + 0.5). The classic detector is never
// used here: on some scenes without a board it takes minutes. The solve detects at full size
// with the detector chosen on the board page.
Detection detectFast(const cv::Mat& image, const BoardSpec& board) {
  const bool half = image.cols >= 1000;
  cv::Mat gray = toGray8(image);
  if (half) cv::resize(gray, gray, {}, 0.5, 0.5, cv::INTER_AREA);
  if (board.type == BoardType::Chessboard && !cv::checkChessboard(gray, board.patternSize()))
    return {};
  Detection d = detectBoard(gray, board, ChessboardDetector::SectorBased);
  if (half)
    for (auto& p : d.points) p = p * 2.0f + cv::Point2f(0.5f, 0.5f);
  return d;
}

}  // namespace

BoardDetector::BoardDetector(QObject* parent) : QObject(parent) {
  thread_ = std::thread([this] { run(); });
}

BoardDetector::~BoardDetector() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void BoardDetector::setBoard(const BoardSpec& board) {
  std::lock_guard lock(mutex_);
  board_ = board;
}

void BoardDetector::detectLive(const devices::Frame& frame) {
  {
    std::lock_guard lock(mutex_);
    live_ = frame;
  }
  wake_.notify_all();
}

void BoardDetector::detectView(const QString& name, const cv::Mat& image) {
  {
    std::lock_guard lock(mutex_);
    views_.push_back({name, image, {}});
  }
  wake_.notify_all();
}

void BoardDetector::detectViewFile(const QString& name, const std::filesystem::path& image) {
  {
    std::lock_guard lock(mutex_);
    views_.push_back({name, {}, image});
  }
  wake_.notify_all();
}

bool BoardDetector::idle() const {
  std::lock_guard lock(mutex_);
  return !working_ && !live_ && views_.empty();
}

ViewDetection BoardDetector::detectViewJob(const ViewJob& job, const BoardSpec& board) const {
  ViewDetection out;
  out.name = job.name;
  cv::Mat image = job.image;
  if (image.empty()) image = cv::imread(job.file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    out.readable = false;
    out.error = tr("'%1' is not a readable image").arg(QString::fromStdString(job.file.string()));
    return out;
  }
  out.image_size = image.size();
  out.thumbnail = thumbnailOf(image);
  try {
    out.detection = detectFast(image, board);
  } catch (const std::exception& e) {
    out.readable = false;
    out.error = QString::fromStdString(e.what());
  }
  return out;
}

void BoardDetector::run() {
  QPointer<BoardDetector> self(this);
  for (;;) {
    std::optional<ViewJob> view;
    std::optional<devices::Frame> live;
    BoardSpec board;
    {
      std::unique_lock lock(mutex_);
      working_ = false;
      wake_.wait(lock, [this] { return stop_ || live_ || !views_.empty(); });
      if (stop_) return;
      if (!views_.empty()) {
        view = std::move(views_.front());
        views_.pop_front();
      } else {
        live = std::move(live_);
        live_.reset();
      }
      board = board_;
      working_ = true;
    }
    if (board.pointCount() <= 0) continue;
    if (view) {
      ViewDetection result = detectViewJob(*view, board);
      QMetaObject::invokeMethod(
          this,
          [self, result] {
            if (self) emit self->viewDetected(result);
          },
          Qt::QueuedConnection);
      continue;
    }
    LiveDetection result;
    result.frame_id = live->id;
    result.timestamp_s = live->timestamp_s;
    result.image_size = live->image.size();
    try {
      result.detection = detectFast(live->image, board);
    } catch (const std::exception&) {
      continue;  // an unusable frame: the feed reports camera errors itself
    }
    QMetaObject::invokeMethod(
        this,
        [self, result] {
          if (self) emit self->liveDetected(result);
        },
        Qt::QueuedConnection);
  }
}

}  // namespace stria::gui
