#include "app/gui/wizards/handeye_live_panel.h"

#include <QCheckBox>
#include <QVBoxLayout>
#include <opencv2/imgproc.hpp>

#include "app/gui/task.h"
#include "core/camera/detect.h"
#include "widgets/live_view.h"

namespace stria::gui {
namespace {
constexpr int kDetectEveryMs = 1000;  // board detection on a live frame at most this often
constexpr int kHoldCaptureMs = 1500;  // a captured image stays on show this long
constexpr double kLiveFps = 2;        // the virtual camera renders each frame: keep it modest
}  // namespace

HandEyeLivePanel::HandEyeLivePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  view_ = new widgets::LiveView(this);
  live_ = new QCheckBox(tr("Live image"), this);
  live_->setChecked(true);
  layout->addWidget(view_, 1);
  layout->addWidget(live_);
  connect(&feed_, &LiveFeed::frameReady, this, &HandEyeLivePanel::onFrame);
  connect(live_, &QCheckBox::toggled, this, [this](bool on) {
    if (!on)
      feed_.stop();
    else if (camera_)
      feed_.start(camera_, kLiveFps);
  });
  since_detect_.start();
}

HandEyeLivePanel::~HandEyeLivePanel() { stop(); }

void HandEyeLivePanel::start(devices::Camera* camera, const BoardSpec& board,
                             const std::optional<CameraModel>& model) {
  camera_ = camera;
  board_ = board;
  model_ = model;
  if (camera_ && live_->isChecked()) feed_.start(camera_, kLiveFps);
}

void HandEyeLivePanel::stop() { feed_.stop(); }

void HandEyeLivePanel::setLiveEnabled(bool on) { live_->setChecked(on); }
void HandEyeLivePanel::showCapture(const cv::Mat& image, const std::vector<cv::Point2f>& corners,
                                   bool found) {
  view_->setImage(image);
  view_->setCorners(corners, found);
  holding_ = true;
  hold_.start();
}

void HandEyeLivePanel::onFrame() {
  if (holding_ && hold_.elapsed() < kHoldCaptureMs) return;
  holding_ = false;
  const devices::Frame frame = feed_.latest();
  if (frame.image.empty()) return;
  view_->setBitDepth(frame.bit_depth);
  view_->setImage(frame.image);
  view_->setFrameRate(feed_.fps());
  if ((!detect_ || !detect_->running()) && since_detect_.elapsed() > kDetectEveryMs)
    startDetection(frame.image);
}

void HandEyeLivePanel::startDetection(const cv::Mat& image) {
  since_detect_.restart();
  if (detect_) detect_->deleteLater();
  detect_ = new Task(this);
  struct Out {
    Detection detection;
    std::optional<BoardPose> pose;
  };
  auto out = std::make_shared<Out>();
  const BoardSpec board = board_;
  const std::optional<CameraModel> model = model_;
  cv::Mat copy = image.clone();
  connect(detect_, &Task::finished, this, [this, out](bool ok, bool, const QString&) {
    if (!ok) return;
    if (!holding_) view_->setCorners(out->detection.points, out->detection.found);
    emit liveBoard(out->detection.found, out->pose);
  });
  detect_->start([out, board, model, copy](const Progress&) {
    // A preview: half resolution and the sector-based detector only, so it costs a fraction of
    // a capture's detection (and never the classic fallback, slow on images without a board).
    cv::Mat half;
    cv::resize(copy, half, cv::Size(copy.cols / 2, copy.rows / 2), 0, 0, cv::INTER_AREA);
    out->detection = detectBoard(half, board, ChessboardDetector::SectorBased);
    for (auto& p : out->detection.points)
      p = (p + cv::Point2f(0.5f, 0.5f)) * 2.f - cv::Point2f(0.5f, 0.5f);
    if (out->detection.found && model && copy.cols == model->width && copy.rows == model->height)
      out->pose = estimateBoardPose(*model, board, out->detection.points);
  });
}

}  // namespace stria::gui
