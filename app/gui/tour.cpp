#include "app/gui/tour.h"

#include <QAction>
#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QImage>
#include <QTabWidget>
#include <QTimer>
#include <QWidget>
#include <cstdio>

#include "app/gui/chain_panel.h"
#include "app/gui/confirm.h"
#include "app/gui/main_window.h"
#include "app/gui/scan_dialog.h"
#include "app/gui/target_panel.h"
#include "app/gui/task.h"
#include "app/gui/workbench.h"
#include "core/devices/robot.h"
#include "core/io/session.h"
#include "core/ops/calibrate_camera.h"
#include "widgets/scene_view.h"

namespace stria::gui {

Tour::Tour(Workbench& workbench, MainWindow& window, QString dir, QObject* parent)
    : QObject(parent), workbench_(workbench), window_(window), dir_(std::move(dir)) {
  timer_ = new QTimer(this);
  timer_->setInterval(100);
  connect(timer_, &QTimer::timeout, this, &Tour::poll);
}

Tour::~Tour() { setConfirmationHandler(nullptr); }

void Tour::start() {
  QDir().mkpath(dir_);
  // The tour is the operator: it answers every confirmation with Yes (and logs the question).
  setConfirmationHandler([this](const QString& title, const QString&) {
    workbench_.log(LogLevel::Info, tr("Tour confirmed: %1").arg(title));
    return true;
  });
  buildSteps();
  current_ = 0;
  if (steps_.empty()) {
    emit finished(true);
    return;
  }
  steps_[0].action();
  step_started_ = QDateTime::currentMSecsSinceEpoch();
  timer_->start();
}

void Tour::poll() {
  // processEvents() below would re-enter through the timer and skip steps.
  if (in_poll_) return;
  struct Guard {
    bool& flag;
    ~Guard() { flag = false; }
  } guard{in_poll_ = true};
  Step& step = steps_[current_];
  const qint64 elapsed = QDateTime::currentMSecsSinceEpoch() - step_started_;
  if (!step.done()) {
    if (elapsed < step.timeout_ms) return;
    std::fprintf(stderr, "stria gui --tour: step '%s' did not finish within %d s\n",
                 qPrintable(step.name), step.timeout_ms / 1000);
    failed_ = true;
  }
  // Let the screen settle (layouts, the last frame, VTK render) before the photograph.
  QApplication::processEvents();
  window_.sceneView()->render();
  QWidget* target = step.shot ? step.shot() : &window_;
  save(target ? target : &window_, step.name);
  std::printf("tour: %s (%.1f s)\n", qPrintable(step.name), elapsed / 1000.0);
  std::fflush(stdout);
  next();
}

void Tour::next() {
  if (failed_ || ++current_ >= steps_.size()) {
    timer_->stop();
    emit finished(!failed_);
    return;
  }
  steps_[current_].action();
  step_started_ = QDateTime::currentMSecsSinceEpoch();
}

void Tour::save(QWidget* widget, const QString& name) {
  const QString file = QDir(dir_).filePath(name + ".png");
  if (!widget->grab().toImage().save(file))
    std::fprintf(stderr, "stria gui --tour: cannot write %s\n", qPrintable(file));
}

void Tour::buildSteps() {
  auto robot_still = [this] {
    const auto d = workbench_.devices();
    return d.robot && !d.robot->status().moving;
  };
  auto wait_ms = [](int ms) {
    auto t0 = std::make_shared<qint64>(0);
    return [t0, ms] {
      if (*t0 == 0) *t0 = QDateTime::currentMSecsSinceEpoch();
      return QDateTime::currentMSecsSinceEpoch() - *t0 > ms;
    };
  };
  // The calibration chain panel (the workbench's home) alone, for its text.
  auto chain = [this]() -> QWidget* {
    auto* dock = window_.findChild<QDockWidget*>("ChainDock");
    if (dock) dock->raise();
    return dock;
  };
  auto always = [] { return true; };
  // 0. The workbench as it opens: nothing calibrated, the camera is the next step.
  steps_.push_back({"00-chain-start", [chain] { chain(); }, always, {}});
  // 1. The live view with the board presented to the camera.
  steps_.push_back({"01-live-view",
                    [this] {
                      window_.showLiveView();
                      window_.action("presentBoard")->trigger();
                    },
                    [robot_still, w = wait_ms(1500)]() mutable { return robot_still() && w(); },
                    {}});
  addWizardSteps(steps_);
  // The chain during the calibration (the camera saved, the laser planes next) and after it.
  for (auto it = steps_.begin(); it != steps_.end(); ++it)
    if (it->name == "08-galvo-setup") {
      steps_.insert(it, {"07-chain-camera-done", [] {}, always, chain});
      break;
    }
  steps_.push_back({"19-chain-calibrated", [chain] { chain(); }, always, chain});
  // Scan the rig's objects with the robot parked out of view.
  steps_.push_back({"20-scan",
                    [this] {
                      window_.action("parkRobot")->trigger();
                      window_.openScanDialog();
                    },
                    robot_still,
                    {}});
  steps_.push_back({"21-scan-done",
                    [this] { window_.scanDialog()->startScan(); },
                    [this] {
                      return window_.scanDialog() && !window_.scanDialog()->running() &&
                             workbench_.cloud();
                    },
                    {},
                    300000});
  steps_.push_back({"22-locate-prism",
                    [this] {
                      window_.scanDialog()->close();
                      window_.targetPanel()->locatePrism();
                    },
                    [this] {
                      auto* t = window_.targetPanel()->task();
                      return t && !t->running();
                    },
                    {}});
  steps_.push_back({"23-chain-located", [chain] { chain(); }, always, chain});
  // The camera calibrated again (from the session's camera views, as `stria calibrate camera
  // --out` does): the laser planes and the hand-eye + tool were computed with the old camera
  // section and turn stale.
  steps_.push_back({"24-chain-stale-after-camera-recalibration",
                    [this, chain] {
                      ops::CalibrateCameraOptions o;
                      const auto session = workbench_.sessionDir();
                      try {
                        o.board = sessionBoard(session);
                        for (const auto& v : listCaptureViews(session / "camera"))
                          o.images.push_back(v.image);
                        o.out = workbench_.calibrationFile();
                        ops::calibrateCameraFromImages(o);
                      } catch (const std::exception& e) {
                        std::fprintf(stderr, "stria gui --tour: camera recalibration: %s\n",
                                     e.what());
                        failed_ = true;
                      }
                      workbench_.reloadCalibration();
                      chain();
                    },
                    [this] {
                      const auto* he = window_.chainPanel()->status().step("handeye_tool");
                      return he && he->state == ops::StepState::Stale;
                    },
                    chain, 30000});
}

}  // namespace stria::gui
