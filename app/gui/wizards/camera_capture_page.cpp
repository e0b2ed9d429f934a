#include "app/gui/wizards/camera_capture_page.h"
#include "core/io/session.h"
#include "core/io/session_trash.h"

#include "app/gui/confirm.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>

#include "app/gui/live_feed.h"
#include "app/gui/task.h"
#include "app/gui/wizards/camera_plan_runner.h"
#include "app/gui/wizards/camera_view_list.h"
#include "app/gui/wizards/camera_wizard.h"
#include "app/gui/wizards/coverage_meter.h"
#include "app/gui/workbench.h"
#include "core/ops/capture.h"
#include "widgets/live_view.h"

namespace stria::gui {
namespace fs = std::filesystem;

namespace {
constexpr double kPresentSpeedDegS = 30;
QString qstr(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

CameraCapturePage::CameraCapturePage(CameraWizard& wizard) : wizard_(wizard) {
  setTitle(tr("Capture views"));
  setSubTitle(
      tr("Show the board at many positions, tilts and distances. With Auto capture on, "
         "a view is taken when the board is detected, still and new. A robot can run a "
         "pose plan. Every view is saved to the session at once."));
  feed_ = new LiveFeed(this);
  detector_ = new BoardDetector(this);
  runner_ = new CameraPlanRunner(this);

  live_ = new widgets::LiveView(this);
  live_->setMinimumSize(480, 380);
  capture_ = new QPushButton(tr("Capture"), this);
  capture_->setToolTip(tr("Take a view now (Space)"));
  capture_->setShortcut(Qt::Key_Space);
  auto_ = new QCheckBox(tr("Auto capture"), this);
  auto_->setChecked(true);
  auto_->setToolTip(
      tr("Take a view whenever the board is detected, has stood still for two "
         "frames (< 0.5 px) and differs enough from every captured view"));
  live_status_ = new QLabel(this);
  capture_status_ = new QLabel(this);
  capture_status_->setWordWrap(true);
  auto* live_row = new QHBoxLayout;
  live_row->addWidget(capture_);
  live_row->addWidget(auto_);
  live_row->addWidget(live_status_, 1);
  auto* left = new QVBoxLayout;
  left->addWidget(live_, 1);
  left->addLayout(live_row);
  left->addWidget(capture_status_);

  auto* coverage_box = new QGroupBox(tr("Coverage"), this);
  meter_ = new CoverageMeter(coverage_box);
  auto* coverage_layout = new QVBoxLayout(coverage_box);
  coverage_layout->addWidget(meter_);

  auto* plan_box = new QGroupBox(tr("Robot pose plan"), this);
  auto* plan_layout = new QGridLayout(plan_box);
  present_ = new QPushButton(tr("Present board (virtual rig)"), plan_box);
  present_->setToolTip(tr("Virtual rig only: move the robot so the board faces the camera"));
  plan_views_ = new QSpinBox(plan_box);
  plan_views_->setRange(4, 60);
  plan_views_->setValue(15);
  plan_views_->setSuffix(tr(" views"));
  generate_ = new QPushButton(tr("Generate views"), plan_box);
  generate_->setToolTip(
      tr("Six small probe moves learn how the board moves in the image; then "
         "views are planned around the current pose: tilts of 15-40° about "
         "varied axes, shifts across the image and distance changes"));
  run_ = new QPushButton(tr("Run plan"), plan_box);
  stop_ = new QPushButton(tr("Stop robot"), plan_box);
  stop_->setToolTip(tr("Stops the robot where it is (Esc)"));
  plan_status_ = new QLabel(plan_box);
  plan_status_->setWordWrap(true);
  plan_layout->addWidget(present_, 0, 0, 1, 2);
  plan_layout->addWidget(plan_views_, 1, 0);
  plan_layout->addWidget(generate_, 1, 1);
  plan_layout->addWidget(run_, 2, 0);
  plan_layout->addWidget(stop_, 2, 1);
  plan_layout->addWidget(plan_status_, 3, 0, 1, 2);

  auto* right = new QVBoxLayout;
  right->addWidget(coverage_box, 1);
  right->addWidget(plan_box);
  auto* top = new QHBoxLayout;
  top->addLayout(left, 3);
  top->addLayout(right, 1);

  views_ = new CameraViewList(wizard_.workbench(), this);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top, 1);
  layout->addWidget(views_);

  connect(feed_, &LiveFeed::frameReady, this, &CameraCapturePage::onFrame);
  connect(feed_, &LiveFeed::failed, this, [this](const QString& error) {
    showStatus(live_status_, tr("Camera: %1").arg(error), true);
    wizard_.workbench().log(LogLevel::Error, error);
  });
  connect(detector_, &BoardDetector::liveDetected, this, &CameraCapturePage::onLiveDetection);
  connect(detector_, &BoardDetector::viewDetected, this, &CameraCapturePage::onViewDetection);
  connect(capture_, &QPushButton::clicked, this, &CameraCapturePage::captureNow);
  connect(auto_, &QCheckBox::toggled, this, &CameraCapturePage::setAutoCapture);
  connect(present_, &QPushButton::clicked, this, &CameraCapturePage::presentBoard);
  connect(generate_, &QPushButton::clicked, this, &CameraCapturePage::generateViews);
  connect(run_, &QPushButton::clicked, this, &CameraCapturePage::runPlan);
  connect(stop_, &QPushButton::clicked, this, &CameraCapturePage::stopRobot);
  connect(views_, &CameraViewList::removed, this, &CameraCapturePage::onViewsRemoved);
  connect(views_, &CameraViewList::restored, this, &CameraCapturePage::onViewsRestored);
  connect(runner_, &CameraPlanRunner::statusChanged, this,
          [this](const QString& text) { showStatus(plan_status_, text, false); });
  connect(runner_, &CameraPlanRunner::failed, this, [this](const QString& error) {
    showStatus(plan_status_, error, true);
    wizard_.workbench().log(LogLevel::Error, error);
  });
  connect(runner_, &CameraPlanRunner::finished, this, [this](const QString& summary) {
    wizard_.workbench().log(LogLevel::Info, summary);
    updateButtons();
    emit completeChanged();
  });
  connect(runner_, &CameraPlanRunner::captureRequested, this, [this] { captureNow(); });
  connect(&wizard_, &CameraWizard::resultChanged, this, &CameraCapturePage::updateViewTexts);
  connect(&wizard_, &CameraWizard::viewSelected, this, &CameraCapturePage::selectView);
  connect(&wizard_, &QWizard::currentIdChanged, this, [this](int id) {
    if (id == CameraWizard::CapturePageId)
      startLive();
    else
      stopLive();
  });
  updateButtons();
}

CameraCapturePage::~CameraCapturePage() {
  if (runner_->busy()) runner_->stop();
  feed_->stop();
}

void CameraCapturePage::initializePage() {
  Workbench& wb = wizard_.workbench();
  const ops::CaptureDevices devices = wb.devices();
  image_size_ = devices.camera ? devices.camera->size() : cv::Size();
  detector_->setBoard(wizard_.board());
  runner_->setRobot(devices.robot);
  runner_->setBoard(wizard_.board(), image_size_);
  views_->setSession(wizard_.sessionDir());
  captured_.clear();
  previous_live_.clear();
  last_live_.reset();
  // Resume: what the session already holds is listed and used.
  for (const fs::path& image : imagesIn(wizard_.sessionDir() / session_files::kCameraDir))
    addView(image.stem().string(), image, {});
  present_->setVisible(wb.virtualRobotCell() != nullptr);
  if (!devices.camera)
    showStatus(live_status_, tr("No camera connected: the views on disk can be solved."), false);
  updateCoverage();
  updateButtons();
}

void CameraCapturePage::cleanupPage() {
  if (runner_->busy()) runner_->stop();
  stopLive();
}

bool CameraCapturePage::isComplete() const {
  return captured_.size() >= 3 && !runner_->busy() && !capturing();
}

QStringList CameraCapturePage::viewNames() const {
  QStringList names;
  for (const auto& [name, view] : captured_) names << qstr(name);
  return names;
}

bool CameraCapturePage::robotBusy() const { return runner_->busy(); }
int CameraCapturePage::plannedViewCount() const { return static_cast<int>(runner_->plan().size()); }

bool CameraCapturePage::viewsDetected() const {
  for (const auto& [name, view] : captured_)
    if (!view.detected) return false;
  return true;
}

void CameraCapturePage::startLive() {
  devices::Camera* camera = wizard_.workbench().devices().camera;
  if (camera && !feed_->running()) feed_->start(camera, 10);
}

void CameraCapturePage::stopLive() { feed_->stop(); }

void CameraCapturePage::onFrame() {
  const devices::Frame frame = feed_->latest();
  if (frame.image.empty()) return;
  live_->setBitDepth(frame.bit_depth == 8 ? 0 : frame.bit_depth);
  live_->setImage(frame.image);
  live_->setFrameRate(feed_->fps());
  runner_->onFrame(frame.id);
  detector_->detectLive(frame);  // replaces a frame still waiting: detection is throttled
}

void CameraCapturePage::onLiveDetection(const LiveDetection& d) {
  last_live_ = d;
  if (image_size_.area() == 0) image_size_ = d.image_size;
  live_->setCorners(d.detection.points, d.detection.found);
  meter_->setLiveCorners(d.detection.points, wizard_.board().cols);
  runner_->onLiveDetection(d);
  const double motion = ops::cornerMotion(previous_live_, d.detection.points);
  if (!d.detection.found)
    showStatus(live_status_, tr("Board not found"), false);
  else if (motion < CameraPlanRunner::kStillPx)
    showStatus(live_status_, tr("Board found, still"), false);
  else
    showStatus(live_status_, tr("Board found, moving"), false);
  maybeAutoCapture(d);
  previous_live_ = d.detection.found ? d.detection.points : std::vector<cv::Point2f>{};
}

void CameraCapturePage::maybeAutoCapture(const LiveDetection& d) {
  if (!auto_->isChecked() || capturing() || runner_->busy() || !d.detection.found) return;
  if (ops::cornerMotion(previous_live_, d.detection.points) >= CameraPlanRunner::kStillPx) return;
  devices::Robot* robot = wizard_.workbench().devices().robot;
  if (robot && robot->status().moving) return;
  std::vector<ops::ViewParameters> captured;
  for (const auto& [name, view] : captured_)
    if (!view.corners.empty())
      captured.push_back(
          ops::viewParameters(view.corners, wizard_.board(), d.image_size, view.ids));
  if (!ops::isNewView(
          ops::viewParameters(d.detection.points, wizard_.board(), d.image_size, d.detection.ids),
          captured))
    return;
  captureNow();
}

void CameraCapturePage::captureNow() {
  if (capturing()) return;
  Workbench& wb = wizard_.workbench();
  const ops::CaptureDevices devices = wb.devices();
  if (!devices.camera) {
    showStatus(capture_status_, tr("No camera connected."), true);
    if (runner_->busy()) runner_->captureDone(false);
    return;
  }
  // The newest live corners stand in for the view's until its own image is detected, so
  // automatic capture does not take the same view twice meanwhile.
  std::vector<cv::Point2f> provisional;
  // (Whole-board detections only: a partial view's corners mean nothing without their ids.)
  if (last_live_ && last_live_->detection.found && last_live_->detection.ids.empty())
    provisional = last_live_->detection.points;
  auto result = std::make_shared<ops::CapturedImage>();
  const fs::path session = wizard_.sessionDir();
  capture_task_ = new Task(this);
  connect(capture_task_, &Task::finished, this,
          [this, result, provisional](bool ok, bool, const QString& error) {
            capture_task_->deleteLater();
            capture_task_ = nullptr;
            onCaptured(ok, error, result->name, result->image, result->pixels, provisional);
          });
  capture_task_->start([devices, session, result](const Progress&) {
    *result = ops::captureCameraView(devices, session);
  });
  updateButtons();
  emit completeChanged();
}

void CameraCapturePage::onCaptured(bool ok, const QString& error, const std::string& name,
                                   const fs::path& image, const cv::Mat& pixels,
                                   const std::vector<cv::Point2f>& provisional) {
  Workbench& wb = wizard_.workbench();
  if (!ok) {
    showStatus(capture_status_, tr("Capture failed: %1").arg(error), true);
    wb.log(LogLevel::Error, tr("Capture failed: %1").arg(error));
  } else {
    addView(name, image, provisional);
    detector_->detectView(qstr(name), pixels);
    showStatus(capture_status_, tr("%1 saved to %2").arg(qstr(name), qstr(image.string())), false);
    wb.log(LogLevel::Info, tr("Camera view %1 captured").arg(qstr(name)));
    wizard_.setResult(std::nullopt);  // the solve no longer matches the views
    emit viewsChanged();
  }
  if (runner_->busy()) runner_->captureDone(ok);
  updateButtons();
  emit completeChanged();
}

void CameraCapturePage::addView(const std::string& name, const fs::path& image,
                                const std::vector<cv::Point2f>& corners) {
  View& v = captured_[name];
  v.image = image;
  v.corners = corners;
  v.detected = false;
  views_->addView(qstr(name), qstr(image.string()));
  if (corners.empty()) detector_->detectViewFile(qstr(name), image);
  updateCoverage();
}

void CameraCapturePage::onViewDetection(const ViewDetection& d) {
  auto it = captured_.find(d.name.toStdString());
  if (it == captured_.end()) return;  // deleted meanwhile
  View& v = it->second;
  v.detected = true;
  v.corners = d.detection.found ? d.detection.points : std::vector<cv::Point2f>{};
  v.ids = d.detection.found ? d.detection.ids : std::vector<int>{};
  views_->setThumbnail(d.name, d.thumbnail);
  if (image_size_.area() == 0) image_size_ = d.image_size;
  if (!d.readable) views_->setViewToolTip(d.name, d.error);
  updateViewTexts();
  updateCoverage();
}

void CameraCapturePage::updateCoverage() {
  std::vector<ViewObservation> views;
  for (const auto& [name, view] : captured_) views.push_back({name, view.corners, view.ids});
  if (image_size_.area() > 0 && wizard_.board().pointCount() > 0)
    coverage_ = ops::coverageOfViews(views, wizard_.board(), image_size_);
  meter_->setCoverage(coverage_, image_size_);
}

void CameraCapturePage::updateViewTexts() {
  // Per-view RMS once solved; outliers and views without a board in red.
  std::map<std::string, double> rms;
  std::vector<std::string> outliers;
  if (const auto& r = wizard_.lastResult()) {
    for (const ViewResult& v : r->calibration.views)
      rms[fs::path(v.name).stem().string()] = v.rms_px;
    for (const std::string& o : r->outliers) outliers.push_back(fs::path(o).stem().string());
  }
  for (const auto& [name, view] : captured_) {
    QString text = qstr(name);
    bool bad = view.detected && view.corners.empty();
    if (bad) text += QLatin1Char('\n') + tr("no board");
    if (auto it = rms.find(name); it != rms.end())
      text += QLatin1Char('\n') + tr("%1 px").arg(it->second, 0, 'f', 3);
    bad = bad || std::find(outliers.begin(), outliers.end(), name) != outliers.end();
    views_->setCaption(qstr(name), text, bad);
  }
}

void CameraCapturePage::updateButtons() {
  const bool robot = wizard_.workbench().devices().robot != nullptr;
  const bool busy = runner_->busy();
  const bool camera = wizard_.workbench().devices().camera != nullptr;
  capture_->setEnabled(camera && !capturing());
  auto_->setEnabled(camera);
  present_->setEnabled(robot && !busy);
  generate_->setEnabled(robot && camera && !busy);
  run_->setEnabled(robot && camera && !busy && !runner_->plan().empty());
  stop_->setEnabled(robot);
  plan_views_->setEnabled(robot && !busy);
  views_->setDeleteAllowed(!capturing());
}

void CameraCapturePage::setAutoCapture(bool on) {
  if (auto_->isChecked() != on) auto_->setChecked(on);
}

bool CameraCapturePage::confirmMotion() {
  if (motion_confirmed_) return true;
  motion_confirmed_ = confirm(
      this, tr("Robot motion"),
      tr("The robot will move on its own (at reduced speed). Make sure nobody is inside the "
         "cell and the board is fixed to the tool. Stop robot (or Esc) stops it at once.\n\n"
         "Allow robot motion for this wizard?"));
  return motion_confirmed_;
}

void CameraCapturePage::presentBoard() {
  sim::VirtualCell* cell = wizard_.workbench().virtualRobotCell();
  if (!cell || runner_->busy() || !confirmMotion()) return;
  const auto q = cell->boardPresentationJoints();
  if (!q) {
    showStatus(plan_status_, tr("The virtual robot cannot reach a pose facing the camera."), true);
    return;
  }
  runner_->moveJoints(*q, kPresentSpeedDegS);
  updateButtons();
  emit completeChanged();
}

void CameraCapturePage::generateViews() {
  if (runner_->busy()) return;
  if (!last_live_ || !last_live_->detection.found) {
    showStatus(plan_status_,
               tr("The board is not detected now: bring it fully into view first (jog the "
                  "robot, or Present board on the virtual rig)."),
               true);
    return;
  }
  if (!confirmMotion()) return;
  ops::ViewPlanOptions options;
  options.views = plan_views_->value();
  runner_->setBoard(wizard_.board(), image_size_);
  runner_->generate(options);
  updateButtons();
  emit completeChanged();
}

void CameraCapturePage::runPlan() {
  if (runner_->busy() || !confirmMotion()) return;
  runner_->run();
  updateButtons();
  emit completeChanged();
}

void CameraCapturePage::stopRobot() {
  runner_->stop();
  updateButtons();
}

void CameraCapturePage::deleteSelected() { views_->deleteSelected(); }
void CameraCapturePage::undoDelete() { views_->undoDelete(); }
void CameraCapturePage::selectView(const QString& name) { views_->selectView(name); }
QListWidget& CameraCapturePage::viewList() const { return views_->list(); }

void CameraCapturePage::onViewsRemoved(const QStringList& names) {
  for (const QString& name : names) captured_.erase(name.toStdString());
  viewsEdited();
}

void CameraCapturePage::onViewsRestored(const std::vector<fs::path>& images) {
  for (const fs::path& image : images) addView(image.stem().string(), image, {});
  viewsEdited();
}

void CameraCapturePage::viewsEdited() {
  wizard_.setResult(std::nullopt);  // the solve no longer matches the views
  updateCoverage();
  updateButtons();
  emit viewsChanged();
  emit completeChanged();
}

void CameraCapturePage::showStatus(QLabel* label, const QString& text, bool error) {
  label->setStyleSheet(error ? QStringLiteral("color: #c0392b;") : QString());
  label->setText(text);
}

}  // namespace stria::gui
