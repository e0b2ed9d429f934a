// The camera calibration wizard on the virtual rig: present the board, probe + plan + run the
// robot views with automatic capture, solve, check the intrinsics against the rig's truth, save;
// resuming a session on disk offline; the coverage numbers on hand-made corners; the printable
// board's physical size.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QListWidget>
#include <QMessageBox>
#include <QPainter>
#include <QRegularExpression>
#include <QSpinBox>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "app/gui/task.h"
#include "app/gui/wizards/board_printout.h"
#include "app/gui/wizards/camera_board_page.h"
#include "app/gui/wizards/camera_capture_page.h"
#include "app/gui/wizards/camera_plan_runner.h"
#include "app/gui/wizards/camera_results_page.h"
#include "app/gui/wizards/camera_solve_page.h"
#include "app/gui/wizards/camera_wizard.h"
#include "app/gui/workbench.h"
#include "core/io/calibration_file.h"
#include "core/ops/camera_view_plan.h"
#include "core/ops/coverage.h"
#include "core/ops/simulate.h"
#include "core/robot/dh_robot.h"
#include "core/sim/rig.h"
#include "gui/gui_test_support.h"
#include "widgets/live_view.h"
#include "widgets/plot_widget.h"

namespace stria::gui {
namespace {
namespace fs = std::filesystem;
using test::waitUntil;

// Answers Yes (or OK) to every message box that opens while it lives, and counts them.
class MessageBoxAnswerer {
 public:
  MessageBoxAnswerer() {
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      for (QWidget* w : QApplication::topLevelWidgets()) {
        auto* box = qobject_cast<QMessageBox*>(w);
        if (!box || !box->isVisible()) continue;
        QAbstractButton* button = box->button(QMessageBox::Yes);
        if (!button) button = box->button(QMessageBox::Ok);
        if (button) {
          texts_ << box->text();
          button->click();
        }
      }
    });
    timer_.start(30);
  }
  const QStringList& texts() const { return texts_; }

 private:
  QTimer timer_;
  QStringList texts_;
};

int filesIn(const fs::path& dir, const std::string& ext) {
  int n = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ext;
  return n;
}

void grab(QWidget& w, const char* name) {
  QApplication::processEvents();
  w.grab().save(QStringLiteral("/tmp/camera_wizard_%1.png").arg(QLatin1String(name)));
}

void expectIntrinsicsNearTruth(const ops::CalibrateCameraResult& r, const CameraModel& truth) {
  const CameraModel& m = r.calibration.model;
  EXPECT_NEAR(m.fx, truth.fx, 0.005 * truth.fx);
  EXPECT_NEAR(m.fy, truth.fy, 0.005 * truth.fy);
  EXPECT_NEAR(m.cx, truth.cx, 2.0);
  EXPECT_NEAR(m.cy, truth.cy, 2.0);
  EXPECT_LT(r.calibration.rms_px, 0.5);
}

// The SVG's width / height attributes in mm.
QSizeF svgSizeMm(const QString& file) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return {};
  const QString text = QString::fromUtf8(f.readAll());
  const QRegularExpression re(
      QStringLiteral("<svg[^>]*width=\"([0-9.]+)mm\"[^>]*height=\"([0-9.]+)mm\""));
  const auto m = re.match(text);
  if (!m.hasMatch()) return {};
  return {m.captured(1).toDouble(), m.captured(2).toDouble()};
}

// The first page's MediaBox of a PDF, in points.
QSizeF pdfPageSizePt(const QString& file) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return {};
  const QByteArray data = f.readAll();  // binary: with NULs, so pass the size
  const QString text = QString::fromLatin1(data.constData(), data.size());
  const QRegularExpression re(
      QStringLiteral("/MediaBox\\s*\\[\\s*([-0-9.]+)\\s+([-0-9.]+)\\s+([-0-9.]+)\\s+([-0-9.]+)"));
  const auto m = re.match(text);
  if (!m.hasMatch()) return {};
  return {m.captured(3).toDouble() - m.captured(1).toDouble(),
          m.captured(4).toDouble() - m.captured(2).toDouble()};
}

// Lengths of the dark runs along image row `y`, in pixels.
std::vector<int> darkRuns(const QImage& image, int y) {
  std::vector<int> runs;
  int run = 0;
  for (int x = 0; x < image.width(); ++x) {
    if (qGray(image.pixel(x, y)) < 128) {
      ++run;
    } else if (run > 0) {
      runs.push_back(run);
      run = 0;
    }
  }
  if (run > 0) runs.push_back(run);
  return runs;
}

TEST(CameraWizard, PrintableBoardHasTrueSize) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  Workbench workbench;
  workbench.setBoardSpec("chessboard:11x8:25");
  CameraWizard wizard(workbench);
  CameraBoardPage& page = *wizard.boardPage();
  EXPECT_EQ(page.boardSpec(), BoardSpec::parse("chessboard:11x8:25"));

  // SVG: sized in mm; rendered at 4 px/mm the squares are 25 mm and the check bar 100 mm.
  const QString svg = dir.filePath(QStringLiteral("board.svg"));
  ASSERT_TRUE(page.saveSvg(svg));
  const BoardSpec board = page.boardSpec();
  const BoardPlate plate = boardPlate(board);
  EXPECT_NEAR(plate.size_mm.width(), 12 * 25 + 2 * 15, 1e-9);  // 12 squares + quiet zone
  EXPECT_NEAR(plate.size_mm.height(), 9 * 25 + 2 * 15, 1e-9);
  const QSizeF svg_mm = svgSizeMm(svg);
  EXPECT_NEAR(svg_mm.width(), printoutSize(board).width(), 0.05);
  EXPECT_NEAR(svg_mm.height(), printoutSize(board).height(), 0.05);
  QSvgRenderer renderer(svg);
  ASSERT_TRUE(renderer.isValid());
  const double px_per_mm = 4;
  QImage image(qRound(svg_mm.width() * px_per_mm), qRound(svg_mm.height() * px_per_mm),
               QImage::Format_RGB32);
  image.fill(Qt::white);
  {
    QPainter p(&image);
    renderer.render(&p);
  }
  image.save(QStringLiteral("/tmp/camera_wizard_board_svg.png"));
  // A row through the middle of the first row of squares: 6 dark squares of 25 mm.
  const int row_y = qRound((plate.origin_mm.y() - 12.5) * px_per_mm);
  const std::vector<int> squares = darkRuns(image, row_y);
  ASSERT_EQ(squares.size(), 6u);
  for (int run : squares) EXPECT_NEAR(run, 25 * px_per_mm, 2);
  // The check bar (2.5 mm tall, 11 mm under the plate).
  const int bar_y = qRound((plate.size_mm.height() + 12) * px_per_mm);
  const std::vector<int> bar = darkRuns(image, bar_y);
  ASSERT_FALSE(bar.empty());
  EXPECT_NEAR(*std::max_element(bar.begin(), bar.end()), 100 * px_per_mm, 3);

  // PDF: the default paper-rig board (330 x 277 mm with caption) needs A3 landscape; a small
  // board fits A4 portrait. Page sizes in points (1/72 in).
  const QString pdf = QStringLiteral("/tmp/camera_wizard_board.pdf");
  ASSERT_TRUE(page.savePdf(pdf));
  const QSizeF a3 = pdfPageSizePt(pdf);
  EXPECT_NEAR(a3.width(), 420 / 25.4 * 72, 1.0);
  EXPECT_NEAR(a3.height(), 297 / 25.4 * 72, 1.0);
  page.setBoardSpec(BoardSpec::parse("chessboard:7x5:20"));
  const QString small = dir.filePath(QStringLiteral("small.pdf"));
  ASSERT_TRUE(page.savePdf(small));
  const QSizeF a4 = pdfPageSizePt(small);
  EXPECT_NEAR(a4.width(), 210 / 25.4 * 72, 1.0);
  EXPECT_NEAR(a4.height(), 297 / 25.4 * 72, 1.0);
  EXPECT_EQ(choosePdfPage(BoardSpec::parse("circles:7x7:30")).size.id(), QPageSize::A3);
  EXPECT_EQ(choosePdfPage(BoardSpec::parse("circles:7x7:30")).orientation, QPageLayout::Portrait);
  EXPECT_FALSE(choosePdfPage(BoardSpec::parse("chessboard:15x11:40")).fits_standard);
  // An unwritable path fails with a message instead of throwing.
  EXPECT_FALSE(page.saveSvg(QStringLiteral("/nonexistent-folder/board.svg")) &&
               page.savePdf(QStringLiteral("/nonexistent-folder/board.pdf")));
}

// The board page offers ChArUco: its marker size and dictionary round-trip through the page,
// and they are asked for only when the type is ChArUco.
TEST(CameraWizard, BoardPageTakesAChArUcoBoard) {
  Workbench workbench;
  workbench.setBoardSpec("charuco:12x9:30:22.5:DICT_5X5_100");
  CameraWizard wizard(workbench);
  CameraBoardPage& page = *wizard.boardPage();
  EXPECT_EQ(page.boardSpec(), BoardSpec::parse("charuco:12x9:30:22.5:DICT_5X5_100"));
  page.setBoardSpec(BoardSpec::parse("charuco:8x6:40:28:DICT_4X4_50"));
  EXPECT_EQ(page.boardSpec().toString(),
            BoardSpec::parse("charuco:8x6:40:28:DICT_4X4_50").toString());
  page.setBoardSpec(BoardSpec::parse("chessboard:7x5:20"));
  EXPECT_EQ(page.boardSpec(), BoardSpec::parse("chessboard:7x5:20"));  // no marker, no dictionary
}

TEST(CameraWizard, CapturesWithTheRobotPlanSolvesAndSaves) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const fs::path root = dir.path().toStdString();
  const sim::Rig rig = sim::builtinPaperRig();
  Workbench workbench;
  workbench.useVirtualRig(rig);
  workbench.setSessionDir(root / "session");
  workbench.setCalibrationFile(root / "calibration.yaml");
  CameraWizard wizard(workbench);
  wizard.show();
  MessageBoxAnswerer answers;

  QElapsedTimer clock;
  clock.start();
  auto phase = [&](const char* what) {
    std::cerr << "[" << clock.elapsed() / 1000.0 << " s] " << what << std::endl;
  };
  QStringList plan_messages;
  // Page 1: the rig's board and the workbench's session are the defaults. The classic detector
  // keeps the solve quick (every view here shows the board; the resume test solves with the
  // default detector).
  ASSERT_EQ(wizard.currentId(), CameraWizard::BoardPageId);
  EXPECT_EQ(wizard.boardPage()->boardSpec(), rig.board.spec);
  grab(wizard, "board");
  wizard.boardPage()->setDetector(ChessboardDetector::Classic);
  wizard.next();
  ASSERT_EQ(wizard.currentId(), CameraWizard::CapturePageId);
  const fs::path camera_dir = root / "session" / "camera";
  EXPECT_TRUE(fs::exists(root / "session" / "session.yaml"));

  // Page 2: present the board; automatic capture takes the first view when it stands still.
  CameraCapturePage& capture = *wizard.capturePage();
  capture.setAutoCapture(true);
  // Every view is on disk (image + robot pose) by the time the page lists it.
  int checked = 0;
  QObject::connect(&capture, &CameraCapturePage::viewsChanged, [&] {
    for (const QString& name : capture.viewNames()) {
      EXPECT_TRUE(fs::exists(camera_dir / (name.toStdString() + ".png"))) << name.toStdString();
      EXPECT_TRUE(fs::exists(camera_dir / (name.toStdString() + ".yaml"))) << name.toStdString();
    }
    EXPECT_EQ(filesIn(camera_dir, ".png"), capture.viewCount());
    ++checked;
  });
  QObject::connect(&capture.runner(), &CameraPlanRunner::statusChanged,
                   [&](const QString& text) { plan_messages << text; });
  // At home the camera does not see the board: no plan, no motion, no question.
  QTest::qWait(500);
  capture.generateViews();
  EXPECT_FALSE(capture.robotBusy());
  EXPECT_TRUE(answers.texts().isEmpty());
  capture.presentBoard();
  EXPECT_TRUE(capture.robotBusy());
  ASSERT_TRUE(waitUntil([&] { return capture.viewCount() >= 1 && !capture.robotBusy(); }, 30000))
      << "no view was captured after presenting the board";
  EXPECT_EQ(answers.texts().size(), 1);  // motion confirmed once, for the whole wizard
  EXPECT_TRUE(fs::exists(camera_dir / "view_000.png"));
  EXPECT_TRUE(fs::exists(camera_dir / "view_000.yaml"));
  // Standing still, the same view is not taken again.
  QTest::qWait(1500);
  EXPECT_EQ(capture.viewCount(), 1);

  phase("presented and captured");
  // Generate: probe moves, then the plan around the presented pose.
  capture.findChild<QSpinBox*>()->setValue(12);
  capture.generateViews();
  ASSERT_TRUE(waitUntil([&] { return !capture.robotBusy(); }, 60000));
  ASSERT_GE(capture.plannedViewCount(), 11);
  EXPECT_EQ(capture.viewCount(), 1);  // probing captures nothing
  const auto& model = *capture.runner().model();
  EXPECT_NEAR(model.distance_mm, 750, 75);  // presented at 750 mm
  grab(wizard, "capture_planned");
  phase("planned");

  // Esc (reject) while the robot moves stops it and keeps the wizard open.
  devices::Robot& robot = workbench.virtualCell()->robot();
  capture.runPlan();
  ASSERT_TRUE(waitUntil([&] { return robot.status().moving; }, 20000));
  wizard.reject();
  EXPECT_FALSE(capture.robotBusy());
  EXPECT_FALSE(robot.status().moving);
  EXPECT_TRUE(wizard.isVisible());
  EXPECT_EQ(capture.viewCount(), 1);

  // Run: one view per station, each written as it is taken.
  capture.runPlan();
  ASSERT_TRUE(waitUntil([&] { return !capture.robotBusy(); }, 150000)) << "plan did not finish";
  const int planned = capture.plannedViewCount();
  phase("plan run");
  EXPECT_GE(capture.runner().captured(), planned - 1)
      << plan_messages.filter(QStringLiteral("skipped")).join(QLatin1Char('\n')).toStdString();
  EXPECT_EQ(capture.viewCount(), 1 + capture.runner().captured());
  // Present, probe and plan moves all went through the motion executor.
  EXPECT_EQ(workbench.virtualCell()->movesOutsideExecutor(), 0);
  EXPECT_GT(workbench.virtualCell()->movesCommanded(), planned);
  EXPECT_EQ(filesIn(camera_dir, ".png"), capture.viewCount());
  EXPECT_EQ(filesIn(camera_dir, ".yaml"), capture.viewCount());
  EXPECT_EQ(checked, capture.viewCount());
  ASSERT_TRUE(waitUntil([&] { return capture.viewsDetected(); }, 60000));
  EXPECT_EQ(capture.coverage().views, capture.viewCount());
  EXPECT_GT(capture.coverage().coverage.skew.max, 0.2);  // tilted views
  grab(wizard, "capture");

  // Page 3: solve.
  ASSERT_TRUE(capture.isComplete());
  wizard.next();
  ASSERT_EQ(wizard.currentId(), CameraWizard::SolvePageId);
  CameraSolvePage& solve = *wizard.solvePage();
  EXPECT_FALSE(solve.isComplete());
  solve.solve();
  ASSERT_NE(solve.task(), nullptr);
  ASSERT_TRUE(solve.task()->wait(90000));
  ASSERT_TRUE(wizard.lastResult().has_value()) << solve.statusText().toStdString();
  grab(wizard, "solve");
  phase("solved");
  const ops::CalibrateCameraResult& result = *wizard.lastResult();
  EXPECT_EQ(static_cast<int>(result.used_files.size()), capture.viewCount());
  expectIntrinsicsNearTruth(result, rig.camera.model);
  // The thumbnails show their RMS now.
  EXPECT_TRUE(capture.viewList().item(0)->text().contains(QStringLiteral("px")));

  // Page 4: results, the RMS bars, a click shows a view; save.
  ASSERT_TRUE(solve.isComplete());
  wizard.next();
  ASSERT_EQ(wizard.currentId(), CameraWizard::ResultsPageId);
  CameraResultsPage& results = *wizard.resultsPage();
  widgets::PlotWidget& plot = results.plot();
  const double rms2 = result.calibration.views[2].rms_px;
  QTest::mouseClick(&plot, Qt::LeftButton, {}, plot.dataToPixel(QPointF(2, rms2 / 2)).toPoint());
  const QString view2 =
      QString::fromStdString(fs::path(result.calibration.views[2].name).stem().string());
  EXPECT_EQ(results.shownView(), view2);
  ASSERT_EQ(capture.viewList().selectedItems().size(), 1);
  EXPECT_EQ(capture.viewList().selectedItems()[0]->data(Qt::UserRole).toString(), view2);
  EXPECT_TRUE(results.viewImage().hasImage());
  grab(wizard, "results");
  ASSERT_TRUE(results.save());
  const RigCalibration saved = readCalibration(root / "calibration.yaml");
  ASSERT_TRUE(saved.camera.has_value());
  EXPECT_DOUBLE_EQ(saved.camera->model.fx, result.calibration.model.fx);
  EXPECT_EQ(saved.camera->views_used, capture.viewCount());
  EXPECT_EQ(saved.camera->board, rig.board.spec.toString());
  ASSERT_TRUE(workbench.calibration().has_value());
  ASSERT_TRUE(workbench.calibration()->camera.has_value());
}

TEST(CameraWizard, ResumesASessionOfflineAndDeletesWithUndo) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const fs::path root = dir.path().toStdString();
  const sim::Rig rig = sim::builtinPaperRig();
  ops::SimulateOptions sim;
  sim.rig = rig;
  sim.out_dir = root / "session";
  sim.camera_views = 12;
  sim.galvo_poses = 0;
  sim.handeye_poses = 0;
  sim.scan_steps = 0;
  ops::simulate(sim);
  const fs::path camera_dir = root / "session" / "camera";
  ASSERT_EQ(filesIn(camera_dir, ".png"), 12);
  // A calibration file with another section, which saving must keep.
  RigCalibration existing;
  existing.tool = ToolSection{};
  existing.tool->source = "drawing";
  writeCalibration(root / "calibration.yaml", existing);

  // No devices at all: only what is on disk.
  Workbench workbench;
  workbench.setBoardSpec("chessboard:9x6:25");  // not the session's: the session's wins
  workbench.setSessionDir(root / "session");
  workbench.setCalibrationFile(root / "calibration.yaml");
  CameraWizard wizard(workbench);
  wizard.show();
  MessageBoxAnswerer answers;
  CameraBoardPage& board = *wizard.boardPage();
  EXPECT_EQ(board.existingViewCount(), 12);
  EXPECT_TRUE(board.resume());
  EXPECT_EQ(board.boardSpec(), rig.board.spec);
  wizard.next();
  ASSERT_EQ(wizard.currentId(), CameraWizard::CapturePageId);
  CameraCapturePage& capture = *wizard.capturePage();
  EXPECT_EQ(capture.viewCount(), 12);
  ASSERT_TRUE(waitUntil([&] { return capture.viewsDetected(); }, 60000));
  EXPECT_EQ(capture.coverage().views, 12);
  EXPECT_GT(capture.coverage().coverage.cell_fraction, 0.5);
  grab(wizard, "resume");

  // Delete goes to the trash (after a question); Undo brings the files back.
  capture.selectView(QStringLiteral("view_004"));
  capture.deleteSelected();
  EXPECT_EQ(capture.viewCount(), 11);
  EXPECT_FALSE(fs::exists(camera_dir / "view_004.png"));
  EXPECT_TRUE(fs::exists(root / "session" / "trash" / "camera" / "view_004.png"));
  EXPECT_TRUE(fs::exists(root / "session" / "trash" / "camera" / "view_004.yaml"));
  capture.undoDelete();
  EXPECT_EQ(capture.viewCount(), 12);
  EXPECT_TRUE(fs::exists(camera_dir / "view_004.png"));
  EXPECT_TRUE(fs::exists(camera_dir / "view_004.yaml"));
  // Delete again and solve without it.
  capture.selectView(QStringLiteral("view_004"));
  capture.deleteSelected();
  EXPECT_EQ(answers.texts().size(), 2);

  wizard.next();
  ASSERT_EQ(wizard.currentId(), CameraWizard::SolvePageId);
  CameraSolvePage& solve = *wizard.solvePage();
  solve.k3Box()->setChecked(false);
  solve.solve();
  ASSERT_TRUE(solve.task()->wait(90000));
  ASSERT_TRUE(wizard.lastResult().has_value()) << solve.statusText().toStdString();
  EXPECT_EQ(wizard.lastResult()->used_files.size(), 11u);
  expectIntrinsicsNearTruth(*wizard.lastResult(), rig.camera.model);
  EXPECT_EQ(filesIn(camera_dir, ".png"), 11);  // nothing captured

  wizard.next();
  ASSERT_TRUE(wizard.resultsPage()->save());
  const RigCalibration saved = readCalibration(root / "calibration.yaml");
  ASSERT_TRUE(saved.camera.has_value());
  EXPECT_TRUE(saved.tool.has_value());  // the other section is kept
  EXPECT_EQ(saved.camera->views_used, 11);
}

TEST(CameraWizard, SolveCanBeCancelled) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const fs::path root = dir.path().toStdString();
  ops::SimulateOptions sim;
  sim.rig = sim::builtinPaperRig();
  sim.out_dir = root / "session";
  sim.camera_views = 6;
  sim.galvo_poses = 0;
  sim.handeye_poses = 0;
  sim.scan_steps = 0;
  ops::simulate(sim);
  Workbench workbench;
  workbench.setSessionDir(root / "session");
  CameraWizard wizard(workbench);
  wizard.show();
  wizard.next();
  wizard.next();
  ASSERT_EQ(wizard.currentId(), CameraWizard::SolvePageId);
  CameraSolvePage& solve = *wizard.solvePage();
  solve.solve();
  solve.cancel();
  ASSERT_TRUE(solve.task()->wait(60000));
  EXPECT_FALSE(wizard.lastResult().has_value());
  EXPECT_TRUE(solve.statusText().contains(QStringLiteral("Cancelled")))
      << solve.statusText().toStdString();
  EXPECT_FALSE(solve.isComplete());
}

}  // namespace
}  // namespace stria::gui
