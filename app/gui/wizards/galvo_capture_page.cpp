#include "app/gui/wizards/galvo_capture_page.h"
#include "core/io/session_trash.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/gui/live_feed.h"
#include "app/gui/progress_panel.h"
#include "app/gui/task.h"
#include "app/gui/wizards/galvo_board_presenter.h"
#include "app/gui/workbench.h"
#include "core/stripe/stripe.h"
#include "widgets/live_view.h"

namespace stria::gui {
namespace fs = std::filesystem;

GalvoCapturePage::GalvoCapturePage(Workbench& workbench, GalvoWizardState& state,
                                   GalvoBoardPresenter& presenter, QWidget* parent)
    : QWizardPage(parent),
      workbench_(workbench),
      state_(state),
      presenter_(presenter),
      stripe_points_(std::make_shared<std::vector<cv::Point2f>>()) {
  setTitle(tr("Galvo calibration: capture board poses"));
  setSubTitle(
      tr("Hold the board still in front of the camera, fully in view, at a different "
         "distance and tilt for each pose. Each capture takes a laser-off image and one "
         "laser image per voltage; they are saved as they are taken."));
  auto* layout = new QHBoxLayout(this);
  live_ = new widgets::LiveView(this);
  layout->addWidget(live_, 3);

  auto* panel = new QVBoxLayout;
  instructions_ = new QLabel(this);
  instructions_->setWordWrap(true);
  panel->addWidget(instructions_);
  present_ = new QPushButton(tr("Present board (virtual rig)"), this);
  present_->setToolTip(tr("Moves the virtual robot to the next board pose (asks once)"));
  present_->setVisible(presenter_.available());
  stop_robot_ = new QPushButton(tr("Stop robot"), this);
  stop_robot_->setVisible(false);
  auto* robot_row = new QHBoxLayout;
  robot_row->addWidget(present_);
  robot_row->addWidget(stop_robot_);
  panel->addLayout(robot_row);
  preview_ = new QCheckBox(tr("Laser preview at the capture exposure"), this);
  preview_->setToolTip(
      tr("Laser on at the middle voltage, live exposure times the laser exposure factor: "
         "shows where the stripe falls and whether it saturates (red). The capture switches "
         "the laser and the exposure itself."));
  panel->addWidget(preview_);
  capture_ = new QPushButton(tr("Capture pose"), this);
  capture_->setDefault(false);
  panel->addWidget(capture_);
  progress_ = new ProgressPanel(this);
  panel->addWidget(progress_);
  panel->addWidget(new QLabel(tr("Captured board poses (SESSION/galvo):"), this));
  list_ = new QListWidget(this);
  panel->addWidget(list_, 1);
  delete_ = new QPushButton(tr("Delete pose (to trash)"), this);
  panel->addWidget(delete_);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  panel->addWidget(status_);
  auto* panel_widget = new QWidget(this);
  panel_widget->setLayout(panel);
  panel_widget->setFixedWidth(360);
  layout->addWidget(panel_widget);

  feed_ = new LiveFeed(this);
  stripe_task_ = new Task(this);
  connect(feed_, &LiveFeed::frameReady, this, &GalvoCapturePage::frameArrived);
  connect(feed_, &LiveFeed::failed, this, [this](const QString& error) {
    setStatus(tr("Live image stopped: %1").arg(error), true);
    workbench_.log(LogLevel::Error, tr("Galvo wizard live view: %1").arg(error));
  });
  connect(stripe_task_, &Task::finished, this, [this](bool ok, bool, const QString&) {
    live_->setStripePoints(ok && preview_->isChecked() ? *stripe_points_
                                                       : std::vector<cv::Point2f>{});
  });
  connect(present_, &QPushButton::clicked, &presenter_, &GalvoBoardPresenter::presentNext);
  connect(stop_robot_, &QPushButton::clicked, &presenter_, &GalvoBoardPresenter::stop);
  connect(&presenter_, &GalvoBoardPresenter::movingChanged, this, [this] { updateControls(); });
  connect(&presenter_, &GalvoBoardPresenter::moved, this,
          [this](bool ok, const QString& message) { setStatus(message, !ok); });
  connect(preview_, &QCheckBox::toggled, this, [this] { applyLaserPreview(); });
  connect(capture_, &QPushButton::clicked, this, &GalvoCapturePage::capturePose);
  connect(delete_, &QPushButton::clicked, this, [this] { deletePose(list_->currentRow()); });
  connect(list_, &QListWidget::currentRowChanged, this, [this] { updateControls(); });
  refreshPoses();
}

GalvoCapturePage::~GalvoCapturePage() { stopLive(); }

void GalvoCapturePage::initializePage() {
  refreshPoses();
  startLive();
}

void GalvoCapturePage::cleanupPage() { stopLive(); }

bool GalvoCapturePage::capturing() const { return capture_task_ && capture_task_->running(); }
QString GalvoCapturePage::statusText() const { return status_->text(); }
bool GalvoCapturePage::isComplete() const {
  return poses_.size() >= 2 && !capturing() && !presenter_.moving();
}

void GalvoCapturePage::startLive() {
  live_wanted_ = true;
  devices::Camera* camera = workbench_.devices().camera;
  if (!camera || capturing() || feed_->running()) return;
  applyLaserPreview();
  feed_->start(camera, 8);
}

void GalvoCapturePage::stopLive() {
  live_wanted_ = false;
  feed_->stop();
  setPreviewDevices(false);
}

void GalvoCapturePage::setLaserPreview(bool on) { preview_->setChecked(on); }

void GalvoCapturePage::applyLaserPreview() {
  setPreviewDevices(preview_->isChecked() && live_wanted_ && !capturing());
}

void GalvoCapturePage::setPreviewDevices(bool on) {
  const ops::CaptureDevices d = workbench_.devices();
  live_->setShowSaturation(on);
  if (!on) live_->setStripePoints({});
  if (!d.camera || !d.laser || !d.galvo) return;
  try {
    if (on) {
      // The stripe as the capture will see it: laser images are taken at the reduced exposure,
      // so that is where saturation (shown red) matters.
      if (!preview_exposure_us_) preview_exposure_us_ = d.camera->exposureUs();
      d.camera->setExposureUs(*preview_exposure_us_ * state_.settings.laser_exposure_factor);
      d.galvo->setVoltage(0.5 * (state_.settings.from_volts + state_.settings.to_volts));
      d.laser->setOn(true);
    } else if (preview_exposure_us_) {  // only undo what the preview did
      d.laser->setOn(false);
      d.camera->setExposureUs(*preview_exposure_us_);
      preview_exposure_us_.reset();
    }
  } catch (const std::exception& e) {
    setStatus(tr("Laser preview: %1").arg(QString::fromStdString(e.what())), true);
  }
}

void GalvoCapturePage::frameArrived() {
  const devices::Frame frame = feed_->latest();
  if (frame.image.empty()) return;
  live_->setBitDepth(frame.bit_depth);
  live_->setImage(frame.image);
  live_->setFrameRate(feed_->fps());
  if (!preview_->isChecked() || stripe_task_->running()) return;
  // Stripe centres off the GUI thread; a frame that arrives meanwhile is simply not analysed.
  auto points = stripe_points_;
  const cv::Mat image = frame.image;
  stripe_task_->start([points, image](const Progress&) {
    const StripeResult r = extractStripe(image, StripeOptions{});
    points->clear();
    for (const auto& p : r.points)
      points->emplace_back(static_cast<float>(p.u), static_cast<float>(p.v));
  });
}

void GalvoCapturePage::refreshPoses() {
  const int row = list_->currentRow();
  poses_ = ops::listGalvoPoses(workbench_.sessionDir());
  list_->clear();
  const int planned = state_.settings.voltage_count;
  for (const auto& p : poses_) {
    QString text;
    if (!p.error.empty()) {
      text = tr("%1: unreadable (%2)")
                 .arg(QString::fromStdString(p.name), QString::fromStdString(p.error));
    } else {
      text = tr("%1: %n laser image(s)", "", p.laser_images).arg(QString::fromStdString(p.name));
      if (p.laser_images > 0)
        text += tr(", %1 to %2 V").arg(number(p.min_volts, 3), number(p.max_volts, 3));
      if (!p.has_laser_off) text += tr(", no laser-off image");
      if (p.laser_images < planned) text += tr(" (fewer than the %1 planned)").arg(planned);
    }
    list_->addItem(text);
  }
  if (row >= 0 && row < list_->count()) list_->setCurrentRow(row);
  updateControls();
}

void GalvoCapturePage::updateControls() {
  const ops::CaptureDevices d = workbench_.devices();
  const bool busy = capturing() || presenter_.moving();
  const bool devices_ok = d.camera && d.galvo && d.laser;
  present_->setEnabled(!busy);
  stop_robot_->setVisible(presenter_.moving());
  capture_->setEnabled(devices_ok && !busy && !workbench_.sessionDir().empty());
  delete_->setEnabled(!busy && list_->currentRow() >= 0);
  const int n = static_cast<int>(poses_.size());
  const int wanted = state_.settings.board_poses;
  QString text;
  if (!devices_ok)
    text =
        tr("No camera, galvo and laser connected: the %n pose folder(s) in the session can be "
           "solved, nothing new can be captured.",
           "", n);
  else if (n < wanted)
    text = tr("Board pose %1 of %2: place the board fully in view at a new distance and tilt%3, "
              "then \"Capture pose\".")
               .arg(n + 1)
               .arg(wanted)
               .arg(presenter_.available() ? tr(" (on the virtual rig \"Present board\" does it)")
                                           : QString());
  else
    text = tr("All %1 board poses are captured. Capture more, or Next to solve.").arg(n);
  instructions_->setText(text);
  emit completeChanged();
}

void GalvoCapturePage::setStatus(const QString& text, bool error) {
  status_->setStyleSheet(error ? QStringLiteral("color:#c0392b") : QString());
  status_->setText(text);
}

void GalvoCapturePage::capturePose() {
  if (capturing() || presenter_.moving()) return;
  const ops::CaptureDevices d = workbench_.devices();
  const fs::path session = workbench_.sessionDir();
  if (!d.camera || !d.galvo || !d.laser || session.empty()) {
    setStatus(tr("Capturing needs the camera, galvo and laser and a session folder."), true);
    return;
  }
  try {
    ops::openCaptureSession(session, d, workbench_.boardSpec());
  } catch (const std::exception& e) {
    setStatus(QString::fromStdString(e.what()), true);
    workbench_.log(LogLevel::Error, QString::fromStdString(e.what()));
    return;
  }
  const ops::GalvoPosePlan plan = state_.settings.posePlan();
  feed_->stop();             // the capture owns the camera until it ends (live_wanted_ stays)
  setPreviewDevices(false);  // the capture starts from the live exposure, laser off
  if (capture_task_) capture_task_->deleteLater();
  capture_task_ = new Task(this);
  connect(capture_task_, &Task::progressed, this, [this] { refreshPoses(); });
  connect(capture_task_, &Task::finished, this, &GalvoCapturePage::captureFinished);
  progress_->track(capture_task_);
  setStatus(tr("Capturing: the galvo steps through %n voltage(s)...", "",
               static_cast<int>(plan.voltages.size())));
  capture_task_->start([d, session, plan](const Progress& progress) {
    ops::captureGalvoPose(d, session, plan, progress);
  });
  updateControls();
}

void GalvoCapturePage::cancelCapture() {
  if (capture_task_) capture_task_->cancel();
}

void GalvoCapturePage::captureFinished(bool ok, bool cancelled, const QString& error) {
  refreshPoses();
  const QString last = poses_.empty() ? QString() : QString::fromStdString(poses_.back().name);
  const int images = poses_.empty() ? 0 : poses_.back().laser_images;
  if (ok) {
    setStatus(tr("%1 captured: laser-off image and %n laser image(s).", "", images).arg(last));
    workbench_.log(LogLevel::Info, tr("Galvo wizard: %1 captured").arg(last));
  } else if (cancelled) {
    setStatus(tr("Capture cancelled: %1 keeps the %n laser image(s) taken so far (delete it if "
                 "it is not wanted).",
                 "", images)
                  .arg(last));
    workbench_.log(LogLevel::Warning, tr("Galvo wizard: capture of %1 cancelled").arg(last));
  } else {
    setStatus(tr("Capture failed: %1").arg(error), true);
    workbench_.log(LogLevel::Error, tr("Galvo wizard: capture failed: %1").arg(error));
  }
  if (live_wanted_) startLive();
  updateControls();
}

void GalvoCapturePage::deletePose(int index) {
  if (index < 0 || index >= static_cast<int>(poses_.size()) || capturing()) return;
  try {
    const fs::path to = moveCaptureToTrash(workbench_.sessionDir(), CaptureKind::Galvo,
                                           poses_[index].dir.filename().string())
                            .trashed();
    const QString msg =
        tr("%1 moved to %2")
            .arg(QString::fromStdString(poses_[index].name), QString::fromStdString(to.string()));
    setStatus(msg);
    workbench_.log(LogLevel::Info, tr("Galvo wizard: %1").arg(msg));
  } catch (const std::exception& e) {
    setStatus(QString::fromStdString(e.what()), true);
    workbench_.log(LogLevel::Error, QString::fromStdString(e.what()));
  }
  refreshPoses();
}

}  // namespace stria::gui
