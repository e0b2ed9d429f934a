#pragma once
// Hand-eye wizard, page 2: the pose plan and the captures. "Generate plan" plans flange poses
// around the robot's current pose (handeye_plan.h: probes first when nothing is known yet, the
// rest once three poses are captured); "Run plan" moves through them (asynchronous moves polled
// with a QTimer; robot motion confirmed the first time), and at each, once the robot stands
// still, captures the image and the robot pose together with ops::captureHandEyePose, written to
// session/handeye/pose_NNN.png + .yaml at once. Manual mode: jog the robot (robot panel) and
// press Capture. "Present board" (virtual rig only) brings the board square to the camera as the
// plan's starting pose. Every capture is checked at once (board pose, motion diversity, pair
// consistency); poses already in the session are listed and used (resume).
#include <QWizardPage>
#include <memory>
#include <optional>

#include "app/gui/wizards/handeye_analysis_queue.h"
#include "app/gui/wizards/handeye_plan_runner.h"
#include "app/gui/wizards/handeye_wizard_state.h"

class QLabel;
class QPushButton;
class QSpinBox;
class QDoubleSpinBox;
class QTableWidget;

namespace stria::gui {

class HandEyeCaptureList;
class HandEyeChecksPanel;
class HandEyeLivePanel;
class Task;
class Workbench;

class HandEyeCapturePage : public QWizardPage {
  Q_OBJECT
 public:
  using PlanRow = HandEyePlanRunner::Row;

  HandEyeCapturePage(Workbench& workbench, HandEyeWizardState& state, QWidget* parent = nullptr);
  ~HandEyeCapturePage() override;

  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override;
  bool validatePage() override;

  // State for the wizard's getters and tests.
  const std::vector<PlanRow>& plan() const { return runner_.rows(); }
  int deferredPoses() const { return runner_.deferred(); }
  bool isRunningPlan() const { return runner_.running(); }
  bool isBusy() const;  // reading the session, moving, capturing or measuring
  const ops::HandEyeChecks& checks() const { return checks_; }
  QString statusText() const;
  void setMotionConfirmed(bool confirmed) { motion_confirmed_ = confirmed; }
  void setPlanSize(int poses);
  void setLiveEnabled(bool on);
  HandEyeChecksPanel* checksPanel() const { return checks_panel_; }

 public slots:
  void presentBoard();
  void generatePlan();
  void runPlan();
  void stopPlan();
  void captureNow();
  void deleteCapture(const QString& name);
  void stopAll();  // ends any move of ours (the wizard closing)

 protected:
  void showEvent(QShowEvent* event) override;  // the live image runs while the page is on show
  void hideEvent(QHideEvent* event) override;

 private:
  QWidget* buildPlanBox();
  QWidget* buildCaptureBox();
  void loadCaptures();
  void startCapture();
  void captureTaken(const ops::CapturedImage& shot);
  void onAnalysed(const ops::HandEyeCapture& capture, const cv::Mat& pixels);
  bool confirmMotion(const QString& what);
  devices::Robot* robot() const;
  void updateChecks();
  void updatePlanTable();
  void updateButtons();
  void setStatus(const QString& text, bool error = false);

  Workbench& workbench_;
  HandEyeWizardState& state_;
  HandEyeLivePanel* live_ = nullptr;
  HandEyeChecksPanel* checks_panel_ = nullptr;
  HandEyeCaptureList* list_ = nullptr;
  QSpinBox* poses_ = nullptr;
  QDoubleSpinBox* min_deg_ = nullptr;
  QDoubleSpinBox* max_deg_ = nullptr;
  QPushButton* present_ = nullptr;
  QPushButton* generate_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* capture_ = nullptr;
  QTableWidget* plan_table_ = nullptr;
  QLabel* plan_note_ = nullptr;
  QLabel* status_ = nullptr;

  BoardSpec board_;
  std::optional<CameraModel> camera_;
  std::optional<BoardPose> live_pose_;
  bool initialized_ = false;
  ops::HandEyeChecks checks_;
  HandEyePlanRunner runner_;
  HandEyeAnalysisQueue analysis_;
  bool motion_confirmed_ = false;
  std::unique_ptr<Task> capture_task_, load_task_;
};

}  // namespace stria::gui
