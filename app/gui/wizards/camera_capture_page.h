#pragma once
// Camera wizard, page 2: live capture. The live image with the detected board, a coverage
// meter of the captured views, automatic capture (board detected, still, and a new view), a
// manual Capture, a robot pose plan (probe, plan, run), and the captured views as thumbnails
// (Delete moves a view to SESSION/trash/, Undo brings it back). Every view is on disk the
// moment it is taken (ops::captureCameraView).
#include <QStringList>
#include <QWizardPage>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "app/gui/wizards/camera_board_detector.h"
#include "core/ops/coverage.h"

class QCheckBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace stria::widgets {
class LiveView;
}

namespace stria::gui {

class CameraWizard;
class CameraPlanRunner;
class CameraViewList;
class CoverageMeter;
class LiveFeed;
class Task;

class CameraCapturePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit CameraCapturePage(CameraWizard& wizard);
  ~CameraCapturePage() override;

  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override;

  int viewCount() const { return static_cast<int>(captured_.size()); }
  QStringList viewNames() const;
  bool capturing() const { return capture_task_ != nullptr; }
  bool robotBusy() const;
  int plannedViewCount() const;
  const ops::CaptureCoverage& coverage() const { return coverage_; }
  CameraPlanRunner& runner() const { return *runner_; }
  widgets::LiveView& liveView() const { return *live_; }
  QListWidget& viewList() const;
  // True once every view's image has been detected (coverage and thumbnails up to date).
  bool viewsDetected() const;

 public slots:
  void captureNow();
  void setAutoCapture(bool on);
  void presentBoard();   // virtual rig only: the board square to the camera
  void generateViews();  // probe moves, then the plan
  void runPlan();
  void stopRobot();
  void deleteSelected();  // asks first; the files go to SESSION/trash/camera/
  void undoDelete();
  void selectView(const QString& name);

 signals:
  void viewsChanged();

 private:
  struct View {
    std::filesystem::path image;
    std::vector<cv::Point2f> corners;  // empty: board not found (or not detected yet)
    std::vector<int> ids;              // a partial ChArUco view's corner ids; empty: all
    bool detected = false;             // the image itself was detected (else: live corners)
  };
  void startLive();
  void stopLive();
  void onFrame();
  void onLiveDetection(const LiveDetection& d);
  void onViewDetection(const ViewDetection& d);
  void onCaptured(bool ok, const QString& error, const std::string& name,
                  const std::filesystem::path& image, const cv::Mat& pixels,
                  const std::vector<cv::Point2f>& provisional);
  void addView(const std::string& name, const std::filesystem::path& image,
               const std::vector<cv::Point2f>& corners);
  void onViewsRemoved(const QStringList& names);
  void onViewsRestored(const std::vector<std::filesystem::path>& images);
  void viewsEdited();
  void updateCoverage();
  void updateViewTexts();
  void updateButtons();
  bool confirmMotion();
  void showStatus(QLabel* label, const QString& text, bool error);
  void maybeAutoCapture(const LiveDetection& d);

  CameraWizard& wizard_;
  widgets::LiveView* live_;
  LiveFeed* feed_;
  BoardDetector* detector_;
  CameraPlanRunner* runner_;
  CoverageMeter* meter_;
  CameraViewList* views_;
  QPushButton* capture_;
  QCheckBox* auto_;
  QLabel* live_status_;
  QLabel* capture_status_;
  QSpinBox* plan_views_;
  QPushButton* present_;
  QPushButton* generate_;
  QPushButton* run_;
  QPushButton* stop_;
  QLabel* plan_status_;

  std::map<std::string, View> captured_;
  ops::CaptureCoverage coverage_;
  cv::Size image_size_;
  std::optional<LiveDetection> last_live_;
  std::vector<cv::Point2f> previous_live_;
  Task* capture_task_ = nullptr;
  bool motion_confirmed_ = false;
};

}  // namespace stria::gui
