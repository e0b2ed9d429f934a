#pragma once
// The camera calibration wizard: board setup (and a printable board), live capture on the
// devices (coverage meter, automatic capture, a robot pose plan), the solve, and the results
// with saving into the calibration file. Every view is written to SESSION/camera/ when it is
// taken, so the wizard can be resumed from a session and solved again offline.
#include <QWizard>
#include <filesystem>
#include <optional>

#include "core/camera/board.h"
#include "core/camera/detect.h"
#include "core/ops/calibrate_camera.h"

namespace stria::gui {

class Workbench;
class CameraBoardPage;
class CameraCapturePage;
class CameraSolvePage;
class CameraResultsPage;

class CameraWizard : public QWizard {
  Q_OBJECT
 public:
  enum PageId { BoardPageId, CapturePageId, SolvePageId, ResultsPageId };

  explicit CameraWizard(Workbench& workbench, QWidget* parent = nullptr);
  ~CameraWizard() override;

  Workbench& workbench() const { return workbench_; }
  CameraBoardPage* boardPage() const { return board_page_; }
  CameraCapturePage* capturePage() const { return capture_page_; }
  CameraSolvePage* solvePage() const { return solve_page_; }
  CameraResultsPage* resultsPage() const { return results_page_; }

  // What the board page settled on (valid once it was accepted with Next).
  const BoardSpec& board() const { return board_; }
  ChessboardDetector detector() const { return detector_; }
  std::filesystem::path sessionDir() const { return session_; }
  std::filesystem::path cameraDir() const;
  void setSetup(const BoardSpec& board, ChessboardDetector detector,
                const std::filesystem::path& session);

  // The last solve (nullopt before one succeeded, or after the views changed).
  const std::optional<ops::CalibrateCameraResult>& lastResult() const { return result_; }
  void setResult(std::optional<ops::CalibrateCameraResult> result);

 signals:
  void setupChanged();
  void resultChanged();
  // The results page asks the capture page to show a view (a bar of the RMS plot was clicked).
  void viewSelected(const QString& name);

 public slots:
  void reject() override;  // stops robot motion first (Esc stops, a second Esc closes)

 private:
  Workbench& workbench_;
  CameraBoardPage* board_page_;
  CameraCapturePage* capture_page_;
  CameraSolvePage* solve_page_;
  CameraResultsPage* results_page_;
  BoardSpec board_;
  ChessboardDetector detector_ = ChessboardDetector::Auto;
  std::filesystem::path session_;
  std::optional<ops::CalibrateCameraResult> result_;
};

}  // namespace stria::gui
