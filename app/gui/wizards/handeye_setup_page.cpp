#include "app/gui/wizards/handeye_setup_page.h"
#include "core/io/session_trash.h"

#include <QButtonGroup>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "app/gui/workbench.h"
#include "core/geometry/rotation.h"
#include "core/io/session.h"
#include "core/io/tool_board_file.h"

namespace stria::gui {
namespace fs = std::filesystem;

namespace {
constexpr double kDeg = M_PI / 180.0;

QDoubleSpinBox* spin(QWidget* parent, double range, const QString& suffix) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(-range, range);
  s->setDecimals(3);
  s->setSuffix(suffix);
  s->setMinimumWidth(110);
  return s;
}

QWidget* spinRow(QWidget* parent, QDoubleSpinBox* (&boxes)[3], double range,
                 const QString& suffix) {
  auto* row = new QWidget(parent);
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  for (auto*& b : boxes) {
    b = spin(row, range, suffix);
    h->addWidget(b);
  }
  h->addStretch();
  return row;
}

fs::path sessionDrawing(const fs::path& session) { return session / "handeye" / "tool_board.yaml"; }
}  // namespace

HandEyeSetupPage::HandEyeSetupPage(Workbench& workbench, HandEyeWizardState& state, QWidget* parent)
    : QWizardPage(parent), workbench_(workbench), state_(state) {
  setTitle(tr("Hand-eye and tool: setup"));
  setSubTitle(
      tr("How the camera and the board are mounted, where the board sits on the tool, and "
         "the session folder the captures go to."));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildSetupBox());
  layout->addWidget(buildMountBox());
  layout->addWidget(buildSessionBox());
  camera_status_ = new QLabel(this);
  camera_status_->setWordWrap(true);
  layout->addWidget(camera_status_);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  status_->setStyleSheet("color: #b00020;");
  layout->addWidget(status_);
  layout->addStretch();
  connect(&workbench_, &Workbench::calibrationChanged, this, &HandEyeSetupPage::refresh);
}

QWidget* HandEyeSetupPage::buildSetupBox() {
  auto* box = new QGroupBox(tr("Mounting"), this);
  auto* v = new QVBoxLayout(box);
  eye_to_hand_ = new QRadioButton(
      tr("Eye-to-hand: camera fixed in the cell, board on the robot's tool (as in the paper)"),
      box);
  eye_in_hand_ =
      new QRadioButton(tr("Eye-in-hand: camera on the flange, board fixed in the cell"), box);
  eye_to_hand_->setChecked(true);
  v->addWidget(eye_to_hand_);
  v->addWidget(eye_in_hand_);
  connect(eye_to_hand_, &QRadioButton::toggled, this, &HandEyeSetupPage::refresh);
  return box;
}

QWidget* HandEyeSetupPage::buildMountBox() {
  auto* box = new QGroupBox(tr("Board on the tool (mount drawing, for the tool frame)"), this);
  mount_box_ = box;
  auto* v = new QVBoxLayout(box);
  auto* choices = new QHBoxLayout;
  mount_group_ = new QButtonGroup(box);
  const QString names[] = {tr("None (no tool frame)"), tr("Paper form (Eq. 10)"), tr("Transform"),
                           tr("File")};
  for (int i = 0; i < 4; ++i) {
    auto* r = new QRadioButton(names[i], box);
    mount_group_->addButton(r, i);
    choices->addWidget(r);
  }
  choices->addStretch();
  mount_group_->button(0)->setChecked(true);
  v->addLayout(choices);

  mount_stack_ = new QStackedWidget(box);
  auto* none = new QLabel(tr("Only the hand-eye relation is calibrated; the calibration file gets "
                             "no tool section."),
                          box);
  none->setWordWrap(true);
  mount_stack_->addWidget(none);

  auto* paper = new QWidget(box);
  auto* pf = new QFormLayout(paper);
  pf->addRow(tr("Rotation:"), new QLabel(tr("R = [0 1 0; 0 0 1; 1 0 0] (board axes in the tool "
                                            "frame, the paper's mount)"),
                                         paper));
  pf->addRow(tr("Offsets t0, t1, t2:"), spinRow(paper, paper_t_, 5000, tr(" mm")));
  mount_stack_->addWidget(paper);

  auto* transform = new QWidget(box);
  auto* tf = new QFormLayout(transform);
  tf->addRow(tr("Board origin in the tool frame:"), spinRow(transform, xyz_, 5000, tr(" mm")));
  tf->addRow(tr("Rotation A, B, C (KUKA ABC):"), spinRow(transform, abc_, 360, tr(" deg")));
  mount_stack_->addWidget(transform);

  auto* file = new QWidget(box);
  auto* fh = new QHBoxLayout(file);
  mount_file_ = new QLineEdit(file);
  mount_file_->setPlaceholderText(tr("tool_board.yaml (docs/handeye.md)"));
  auto* browse = new QPushButton(tr("Browse..."), file);
  fh->addWidget(mount_file_, 1);
  fh->addWidget(browse);
  mount_stack_->addWidget(file);
  mount_stack_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
  v->addWidget(mount_stack_);

  connect(mount_group_, &QButtonGroup::idClicked, this, &HandEyeSetupPage::refresh);
  connect(browse, &QPushButton::clicked, this, &HandEyeSetupPage::browseMountFile);
  connect(mount_file_, &QLineEdit::textChanged, this, &HandEyeSetupPage::refresh);
  return box;
}

QWidget* HandEyeSetupPage::buildSessionBox() {
  auto* box = new QGroupBox(tr("Session folder"), this);
  auto* v = new QVBoxLayout(box);
  auto* h = new QHBoxLayout;
  session_ = new QLineEdit(box);
  auto* browse = new QPushButton(tr("Browse..."), box);
  h->addWidget(session_, 1);
  h->addWidget(browse);
  v->addLayout(h);
  session_status_ = new QLabel(box);
  session_status_->setWordWrap(true);
  v->addWidget(session_status_);
  connect(browse, &QPushButton::clicked, this, &HandEyeSetupPage::browseSession);
  connect(session_, &QLineEdit::textChanged, this, [this] {
    // A session that already holds a mount drawing (resume, or `stria simulate`) uses it.
    const fs::path drawing = sessionDrawing(sessionPath());
    if (!sessionPath().empty() && fs::exists(drawing)) setMountFile(drawing);
    refresh();
  });
  return box;
}

void HandEyeSetupPage::initializePage() {
  if (session_->text().isEmpty())
    session_->setText(QString::fromStdString(workbench_.sessionDir().string()));
  refresh();
}

fs::path HandEyeSetupPage::sessionPath() const {
  return fs::path(session_->text().trimmed().toStdString());
}

void HandEyeSetupPage::setSetup(handeye::Setup setup) {
  (setup == handeye::Setup::EyeToHand ? eye_to_hand_ : eye_in_hand_)->setChecked(true);
  refresh();
}
void HandEyeSetupPage::setSessionDir(const fs::path& dir) {
  session_->setText(QString::fromStdString(dir.string()));
}
void HandEyeSetupPage::setMountNone() {
  mount_group_->button(int(Mount::None))->setChecked(true);
  refresh();
}
void HandEyeSetupPage::setMountFile(const fs::path& file) {
  mount_file_->setText(QString::fromStdString(file.string()));
  mount_group_->button(int(Mount::File))->setChecked(true);
  refresh();
}
HandEyeSetupPage::Mount HandEyeSetupPage::mount() const {
  return static_cast<Mount>(mount_group_->checkedId());
}
QString HandEyeSetupPage::statusText() const { return status_->text(); }
QString HandEyeSetupPage::cameraStatusText() const { return camera_status_->text(); }

void HandEyeSetupPage::browseSession() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, tr("Session folder"), session_->text());
  if (!dir.isEmpty()) session_->setText(dir);
}

void HandEyeSetupPage::browseMountFile() {
  const QString file =
      QFileDialog::getOpenFileName(this, tr("Board-on-tool drawing"), mount_file_->text(),
                                   tr("Mount drawing (*.yaml *.yml *.json)"));
  if (!file.isEmpty()) setMountFile(file.toStdString());
}

bool HandEyeSetupPage::cameraReady(QString* why) const {
  const fs::path file = workbench_.calibrationFile();
  if (file.empty()) {
    *why =
        tr("No calibration file is set for the project. The hand-eye calibration measures the "
           "board with the calibrated camera: set the calibration file and calibrate the camera "
           "first (Calibrate > Camera).");
    return false;
  }
  const QString name = QString::fromStdString(file.string());
  if (!workbench_.calibration()) {
    *why = fs::exists(file)
               ? tr("The calibration file '%1' cannot be read (see the log). Fix it or "
                    "calibrate the camera again (Calibrate > Camera).")
                     .arg(name)
               : tr("The calibration file '%1' does not exist yet: calibrate the "
                    "camera first (Calibrate > Camera).")
                     .arg(name);
    return false;
  }
  if (!workbench_.calibration()->camera) {
    *why = tr("The calibration file '%1' has no camera section: calibrate the camera first "
              "(Calibrate > Camera). The hand-eye calibration measures the board with it.")
               .arg(name);
    return false;
  }
  return true;
}

void HandEyeSetupPage::refresh() {
  const bool eye_to_hand = eye_to_hand_->isChecked();
  mount_box_->setEnabled(eye_to_hand);
  mount_box_->setToolTip(eye_to_hand ? QString()
                                     : tr("The tool frame comes from the board on the tool, which "
                                          "needs the eye-to-hand setup."));
  mount_stack_->setCurrentIndex(std::max(0, mount_group_->checkedId()));

  QString why;
  if (cameraReady(&why)) {
    const CameraSection& c = *workbench_.calibration()->camera;
    QString text = tr("Camera: %1 x %2 px, fx %3 px, RMS %4 px, from '%5'.")
                       .arg(c.model.width)
                       .arg(c.model.height)
                       .arg(number(c.model.fx, 1), number(c.rms_px, 3),
                            QString::fromStdString(workbench_.calibrationFile().string()));
    const auto d = workbench_.devices();
    if (d.camera &&
        (d.camera->size().width != c.model.width || d.camera->size().height != c.model.height))
      text += " " + tr("Warning: the connected camera gives %1 x %2 images.")
                        .arg(d.camera->size().width)
                        .arg(d.camera->size().height);
    camera_status_->setText(text);
    camera_status_->setStyleSheet("");
  } else {
    camera_status_->setText(why);
    camera_status_->setStyleSheet("color: #b00020;");
  }

  const fs::path session = sessionPath();
  if (session.empty()) {
    session_status_->setText(tr("Choose a folder for the captures."));
  } else {
    int poses = 0;
    std::error_code ec;
    if (fs::is_directory(session / "handeye", ec))
      for (const auto& e : fs::directory_iterator(session / "handeye", ec))
        poses += e.path().extension() == ".png" && e.path().stem().string().rfind("pose_", 0) == 0;
    session_status_->setText(
        poses > 0 ? tr("%n hand-eye pose(s) already in this session are listed and used; new "
                       "captures are added to them.",
                       "", poses)
        : fs::exists(session / "session.yaml") ? tr("Existing session without hand-eye captures.")
                                               : tr("A new session is created here."));
  }
  if (!workbench_.devices().robot)
    status_->setText(
        tr("No robot connected: only the captures already in the session can be "
           "solved."));
  else
    status_->clear();
  emit completeChanged();
}

bool HandEyeSetupPage::isComplete() const {
  QString why;
  return cameraReady(&why) && !sessionPath().empty() &&
         (mount() != Mount::File || !mount_file_->text().trimmed().isEmpty() ||
          !eye_to_hand_->isChecked());
}

std::optional<Pose> HandEyeSetupPage::mountDrawing() const {
  switch (mount()) {
    case Mount::None:
      return std::nullopt;
    case Mount::PaperForm:
      return paperToolBoard({paper_t_[0]->value(), paper_t_[1]->value(), paper_t_[2]->value()});
    case Mount::Transform: {
      const std::vector<double> abc = {abc_[0]->value() * kDeg, abc_[1]->value() * kDeg,
                                       abc_[2]->value() * kDeg};
      return poseFromXYZValues(RotationConvention::KukaABC, xyz_[0]->value(), xyz_[1]->value(),
                               xyz_[2]->value(), abc);
    }
    case Mount::File:
      return readToolBoard(fs::path(mount_file_->text().trimmed().toStdString()));
  }
  return std::nullopt;
}

bool HandEyeSetupPage::applyMountDrawing(const fs::path& session) {
  const fs::path drawing = sessionDrawing(session);
  state_.tool_board.clear();
  if (state_.setup != handeye::Setup::EyeToHand) return true;  // no tool frame without it
  const std::optional<Pose> T_tool_board = mountDrawing();
  if (!T_tool_board) {
    // The solve would read a drawing left in the session; keep it, but out of the way.
    if (fs::exists(drawing)) {
      const fs::path to = moveFileToTrash(session, drawing).trashed();
      workbench_.log(LogLevel::Info, tr("No tool frame: moved the session's mount drawing to '%1'.")
                                         .arg(QString::fromStdString(to.string())));
    }
    return true;
  }
  const fs::path chosen(mount_file_->text().trimmed().toStdString());
  std::error_code ec;
  const bool same_file =
      mount() == Mount::File && fs::exists(drawing) && fs::equivalent(chosen, drawing, ec);
  if (!same_file) {
    fs::create_directories(drawing.parent_path());
    writeToolBoard(drawing, *T_tool_board);
  }
  state_.tool_board = drawing;
  return true;
}

void HandEyeSetupPage::showError(const QString& text) {
  status_->setText(text);
  workbench_.log(LogLevel::Error, text);
}

bool HandEyeSetupPage::validatePage() {
  if (!isComplete()) {  // QWizard::next() does not ask isComplete()
    QString why;
    if (cameraReady(&why))
      showError(tr("Choose the session folder and the mount drawing."));
    else
      workbench_.log(LogLevel::Error, why);  // the camera line above says it already
    return false;
  }
  const fs::path session = sessionPath();
  state_.setup = eye_to_hand_->isChecked() ? handeye::Setup::EyeToHand : handeye::Setup::EyeInHand;
  try {
    const auto devices = workbench_.devices();
    if (devices.camera) {
      ops::openCaptureSession(session, devices, workbench_.boardSpec());
    } else if (!fs::exists(session / session_files::kInfo)) {
      showError(tr("'%1' is not a session folder (no session.yaml) and no camera is connected to "
                   "start one.")
                    .arg(QString::fromStdString(session.string())));
      return false;
    }
    applyMountDrawing(session);
  } catch (const std::exception& e) {
    showError(tr("Cannot use this setup: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  state_.session = session;
  if (workbench_.sessionDir() != session) workbench_.setSessionDir(session);
  return true;
}

}  // namespace stria::gui
