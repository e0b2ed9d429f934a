#include "app/gui/wizards/camera_capture_page.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPixmap>
#include <QPushButton>
#include <QScrollBar>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>

#include "app/gui/live_feed.h"
#include "app/gui/task.h"
#include "app/gui/wizards/camera_plan_runner.h"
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

  auto* views_box = new QGroupBox(tr("Captured views"), this);
  list_ = new QListWidget(views_box);
  list_->setViewMode(QListView::IconMode);
  const QSize icon(BoardDetector::kThumbnailWidth, BoardDetector::kThumbnailWidth * 4 / 5);
  list_->setIconSize(icon);
  // Fixed cells: thumbnails arrive after their items (detected off the GUI thread).
  list_->setGridSize(icon + QSize(12, 2 * fontMetrics().height() + 10));
  list_->setUniformItemSizes(true);
  list_->setResizeMode(QListView::Adjust);
  list_->setMovement(QListView::Static);
  list_->setFlow(QListView::LeftToRight);
  list_->setWrapping(false);
  list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  list_->setFixedHeight(list_->gridSize().height() +
                        list_->horizontalScrollBar()->sizeHint().height() + 8);
  delete_ = new QPushButton(tr("Delete"), views_box);
  delete_->setToolTip(tr("Moves the selected views to the session's trash folder"));
  undo_button_ = new QPushButton(tr("Undo delete"), views_box);
  auto* views_layout = new QHBoxLayout(views_box);
  views_layout->addWidget(list_, 1);
  auto* views_buttons = new QVBoxLayout;
  views_buttons->addWidget(delete_);
  views_buttons->addWidget(undo_button_);
  views_buttons->addStretch();
  views_layout->addLayout(views_buttons);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top, 1);
  layout->addWidget(views_box);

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
  connect(delete_, &QPushButton::clicked, this, &CameraCapturePage::deleteSelected);
  connect(undo_button_, &QPushButton::clicked, this, &CameraCapturePage::undoDelete);
  connect(list_, &QListWidget::itemSelectionChanged, this, &CameraCapturePage::updateButtons);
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
  list_->clear();
  views_.clear();
  trash_batches_.clear();
  previous_live_.clear();
  last_live_.reset();
  // Resume: what the session already holds is listed and used.
  for (const fs::path& image : cameraViewImages(wizard_.sessionDir()))
    addView(image.stem().string(), image, {});
  present_->setVisible(wb.virtualCell() != nullptr);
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
  return views_.size() >= 3 && !runner_->busy() && !capturing();
}

QStringList CameraCapturePage::viewNames() const {
  QStringList names;
  for (const auto& [name, view] : views_) names << qstr(name);
  return names;
}

bool CameraCapturePage::autoCapture() const { return auto_->isChecked(); }
bool CameraCapturePage::robotBusy() const { return runner_->busy(); }
int CameraCapturePage::plannedViewCount() const { return static_cast<int>(runner_->plan().size()); }

bool CameraCapturePage::viewsDetected() const {
  for (const auto& [name, view] : views_)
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
  const double motion = cornerMotion(previous_live_, d.detection.points);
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
  if (cornerMotion(previous_live_, d.detection.points) >= CameraPlanRunner::kStillPx) return;
  devices::Robot* robot = wizard_.workbench().devices().robot;
  if (robot && robot->status().moving) return;
  std::vector<ViewParameters> captured;
  for (const auto& [name, view] : views_)
    if (!view.corners.empty())
      captured.push_back(viewParameters(view.corners, wizard_.board(), d.image_size));
  if (!isNewView(viewParameters(d.detection.points, wizard_.board(), d.image_size), captured))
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
  if (last_live_ && last_live_->detection.found) provisional = last_live_->detection.points;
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
  View& v = views_[name];
  v.image = image;
  v.corners = corners;
  v.detected = false;
  if (!v.item) {
    v.item = new QListWidgetItem(qstr(name));
    v.item->setData(Qt::UserRole, qstr(name));
    v.item->setToolTip(qstr(image.string()));
    v.item->setTextAlignment(Qt::AlignHCenter);
    QPixmap placeholder(list_->iconSize());  // until the image is read and detected
    placeholder.fill(palette().color(QPalette::Mid));
    v.item->setIcon(QIcon(placeholder));
    // Keep the list in name order (captures are numbered).
    int row = 0;
    while (row < list_->count() && list_->item(row)->data(Qt::UserRole).toString() < qstr(name))
      ++row;
    list_->insertItem(row, v.item);
  }
  if (corners.empty()) detector_->detectViewFile(qstr(name), image);
  list_->scrollToItem(v.item);
  updateCoverage();
}

void CameraCapturePage::onViewDetection(const ViewDetection& d) {
  auto it = views_.find(d.name.toStdString());
  if (it == views_.end()) return;  // deleted meanwhile
  View& v = it->second;
  v.detected = true;
  v.corners = d.detection.found ? d.detection.points : std::vector<cv::Point2f>{};
  if (!d.thumbnail.isNull()) v.item->setIcon(QIcon(QPixmap::fromImage(d.thumbnail)));
  if (image_size_.area() == 0) image_size_ = d.image_size;
  if (!d.readable) v.item->setToolTip(d.error);
  updateViewTexts();
  updateCoverage();
}

void CameraCapturePage::updateCoverage() {
  std::vector<std::vector<cv::Point2f>> corners;
  for (const auto& [name, view] : views_) corners.push_back(view.corners);
  if (image_size_.area() > 0 && wizard_.board().pointCount() > 0)
    coverage_ = captureCoverage(corners, wizard_.board(), image_size_);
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
  for (auto& [name, view] : views_) {
    QString text = qstr(name);
    bool bad = view.detected && view.corners.empty();
    if (bad) text += QLatin1Char('\n') + tr("no board");
    if (auto it = rms.find(name); it != rms.end())
      text += QLatin1Char('\n') + tr("%1 px").arg(it->second, 0, 'f', 3);
    bad = bad || std::find(outliers.begin(), outliers.end(), name) != outliers.end();
    view.item->setText(text);
    view.item->setForeground(bad ? QColor(192, 57, 43) : palette().color(QPalette::Text));
  }
}

void CameraCapturePage::updateButtons() {
  const bool robot = wizard_.workbench().devices().robot != nullptr;
  const bool busy = runner_->busy();
  const bool camera = wizard_.workbench().devices().camera != nullptr;
  capture_->setEnabled(camera && !capturing());
  present_->setEnabled(robot && !busy);
  generate_->setEnabled(robot && camera && !busy);
  run_->setEnabled(robot && camera && !busy && !runner_->plan().empty());
  stop_->setEnabled(robot);
  plan_views_->setEnabled(!busy);
  delete_->setEnabled(!list_->selectedItems().isEmpty() && !capturing());
  undo_button_->setEnabled(!trash_batches_.empty());
}

void CameraCapturePage::setAutoCapture(bool on) {
  if (auto_->isChecked() != on) auto_->setChecked(on);
}

bool CameraCapturePage::confirmMotion() {
  if (motion_confirmed_) return true;
  const auto answer = QMessageBox::question(
      this, tr("Robot motion"),
      tr("The robot will move on its own (at reduced speed). Make sure nobody is inside the "
         "cell and the board is fixed to the tool. Stop robot (or Esc) stops it at once.\n\n"
         "Allow robot motion for this wizard?"));
  motion_confirmed_ = answer == QMessageBox::Yes;
  return motion_confirmed_;
}

void CameraCapturePage::presentBoard() {
  devices::VirtualCell* cell = wizard_.workbench().virtualCell();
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
  ViewPlanOptions options;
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

void CameraCapturePage::deleteSelected() {
  QStringList names;
  for (QListWidgetItem* item : list_->selectedItems()) names << item->data(Qt::UserRole).toString();
  if (names.isEmpty()) return;
  const QString trash = qstr((wizard_.sessionDir() / "trash" / "camera").string());
  const auto answer = QMessageBox::question(this, tr("Delete views"),
                                            tr("Move %1 to %2? (Undo delete brings them back.)")
                                                .arg(names.join(QStringLiteral(", ")), trash));
  if (answer != QMessageBox::Yes) return;
  std::vector<TrashedFile> batch;
  for (const QString& name : names) {
    try {
      const auto moved = moveViewToTrash(wizard_.sessionDir(), name.toStdString());
      batch.insert(batch.end(), moved.begin(), moved.end());
      auto it = views_.find(name.toStdString());
      if (it != views_.end()) {
        delete it->second.item;
        views_.erase(it);
      }
    } catch (const std::exception& e) {
      const QString error = QString::fromStdString(e.what());
      QMessageBox::warning(this, tr("Delete views"), error);
      wizard_.workbench().log(LogLevel::Error, error);
      break;
    }
  }
  if (!batch.empty()) trash_batches_.push_back(batch);
  wizard_.workbench().log(LogLevel::Info,
                          tr("Moved %1 to %2").arg(names.join(QStringLiteral(", ")), trash));
  wizard_.setResult(std::nullopt);
  updateCoverage();
  updateButtons();
  emit viewsChanged();
  emit completeChanged();
}

void CameraCapturePage::undoDelete() {
  if (trash_batches_.empty()) return;
  const std::vector<TrashedFile> batch = trash_batches_.back();
  try {
    restoreFromTrash(batch);
  } catch (const std::exception& e) {
    const QString error = QString::fromStdString(e.what());
    QMessageBox::warning(this, tr("Undo delete"), error);
    wizard_.workbench().log(LogLevel::Error, error);
    return;
  }
  trash_batches_.pop_back();
  for (const TrashedFile& f : batch)
    if (f.from.parent_path() == wizard_.cameraDir() && f.from.extension() != ".yaml")
      addView(f.from.stem().string(), f.from, {});
  wizard_.setResult(std::nullopt);
  updateButtons();
  emit viewsChanged();
  emit completeChanged();
}

void CameraCapturePage::selectView(const QString& name) {
  auto it = views_.find(name.toStdString());
  if (it == views_.end()) return;
  list_->clearSelection();
  it->second.item->setSelected(true);
  list_->scrollToItem(it->second.item);
}

void CameraCapturePage::showStatus(QLabel* label, const QString& text, bool error) {
  label->setStyleSheet(error ? QStringLiteral("color: #c0392b;") : QString());
  label->setText(text);
}

}  // namespace stria::gui
