#pragma once
// Hand-eye wizard, page 1: the mounting setup (eye-to-hand or eye-in-hand), the board-on-tool
// mount drawing that gives the tool frame (paper form, a transform, a file, or none), and the
// session folder. Needs the camera section of the calibration file (the board poses are measured
// with it); says so clearly when it is missing. Leaving the page opens the session and writes
// the drawing to session/handeye/tool_board.yaml, where the solve reads it.
#include <Eigen/Core>
#include <QWizardPage>
#include <filesystem>

#include "app/gui/wizards/handeye_wizard_state.h"

class QButtonGroup;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QRadioButton;
class QStackedWidget;

namespace stria::gui {

class Workbench;

class HandEyeSetupPage : public QWizardPage {
  Q_OBJECT
 public:
  enum class Mount { None, PaperForm, Transform, File };

  HandEyeSetupPage(Workbench& workbench, HandEyeWizardState& state, QWidget* parent = nullptr);

  void initializePage() override;
  bool isComplete() const override;
  bool validatePage() override;

  // The same choices the widgets make (scripted use and tests).
  void setSetup(handeye::Setup setup);
  void setSessionDir(const std::filesystem::path& dir);
  void setMountNone();
  void setMountFile(const std::filesystem::path& file);
  Mount mount() const;
  QString statusText() const;
  QString cameraStatusText() const;

 private slots:
  void refresh();
  void browseSession();
  void browseMountFile();

 private:
  QWidget* buildSetupBox();
  QWidget* buildMountBox();
  QWidget* buildSessionBox();
  std::filesystem::path sessionPath() const;
  bool cameraReady(QString* why) const;
  // The drawing the widgets describe (throws with the reason when unusable); nullopt for none.
  std::optional<Pose> mountDrawing() const;
  bool applyMountDrawing(const std::filesystem::path& session);
  void showError(const QString& text);

  Workbench& workbench_;
  HandEyeWizardState& state_;
  QRadioButton* eye_to_hand_ = nullptr;
  QRadioButton* eye_in_hand_ = nullptr;
  QButtonGroup* mount_group_ = nullptr;
  QStackedWidget* mount_stack_ = nullptr;
  QWidget* mount_box_ = nullptr;
  QDoubleSpinBox* paper_t_[3] = {};
  QDoubleSpinBox* xyz_[3] = {};
  QDoubleSpinBox* abc_[3] = {};
  QLineEdit* mount_file_ = nullptr;
  QLineEdit* session_ = nullptr;
  QLabel* camera_status_ = nullptr;
  QLabel* session_status_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace stria::gui
