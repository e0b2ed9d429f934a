#pragma once
// Camera wizard, page 1: the board (type, counts, spacing, detector), a printable copy at true
// scale (PDF, SVG), and the session folder the views go to, optionally resuming the views
// already in it.
#include <QWizardPage>
#include <filesystem>

#include "core/camera/board.h"
#include "core/camera/detect.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace stria::gui {

class CameraWizard;
class BoardPreview;

class CameraBoardPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit CameraBoardPage(CameraWizard& wizard);

  BoardSpec boardSpec() const;  // as entered (may fail check())
  void setBoardSpec(const BoardSpec& board);
  ChessboardDetector detector() const;
  void setDetector(ChessboardDetector detector);
  std::filesystem::path sessionDir() const;
  void setSessionDir(const std::filesystem::path& dir);
  int existingViewCount() const { return existing_views_; }
  bool resume() const;

  void initializePage() override;
  bool validatePage() override;

 public slots:
  // The printable board; false (and the reason on the page and in the log) when it fails.
  bool savePdf(const QString& path);
  bool saveSvg(const QString& path);
  void choosePdf();  // file dialogs, then the above
  void chooseSvg();
  void browseSession();

 private:
  void boardChanged();
  void sessionChanged();
  void showStatus(const QString& text, bool error);

  CameraWizard& wizard_;
  QComboBox* type_;
  QSpinBox* cols_;
  QSpinBox* rows_;
  QDoubleSpinBox* spacing_;
  QDoubleSpinBox* marker_;  // ChArUco: the markers' side
  QComboBox* dictionary_;   // ChArUco: the marker dictionary
  QWidget* charuco_row_ = nullptr;
  QComboBox* detector_;
  BoardPreview* preview_;
  QLabel* size_label_;
  QLineEdit* session_;
  QCheckBox* resume_;
  QLabel* status_;
  int existing_views_ = 0;
};

}  // namespace stria::gui
