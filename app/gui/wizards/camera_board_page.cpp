#include "app/gui/wizards/camera_board_page.h"
#include "core/io/session_trash.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>

#include "app/gui/wizards/board_printout.h"
#include "app/gui/wizards/camera_wizard.h"
#include "app/gui/workbench.h"
#include "core/io/session.h"
#include "core/ops/capture.h"

namespace stria::gui {
namespace fs = std::filesystem;

// The board as it will print, scaled to the widget.
class BoardPreview : public QWidget {
 public:
  explicit BoardPreview(QWidget* parent) : QWidget(parent) { setMinimumSize(260, 190); }
  void setBoard(const BoardSpec& board, bool valid) {
    board_ = board;
    valid_ = valid;
    update();
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.fillRect(rect(), palette().color(QPalette::Mid));
    if (!valid_) {
      p.drawText(rect(), Qt::AlignCenter, tr("Invalid board"));
      return;
    }
    const QSizeF plate = boardPlate(board_).size_mm;
    const double scale = std::min((width() - 16) / plate.width(), (height() - 16) / plate.height());
    p.translate((width() - plate.width() * scale) / 2, (height() - plate.height() * scale) / 2);
    p.scale(scale, scale);
    paintBoardPlate(p, board_);
  }

 private:
  BoardSpec board_;
  bool valid_ = false;
};

CameraBoardPage::CameraBoardPage(CameraWizard& wizard) : wizard_(wizard) {
  setTitle(tr("Board and session"));
  setSubTitle(
      tr("Describe the calibration board, print it at true scale if needed, and choose "
         "the session folder the views are saved to as they are taken."));

  auto* board_box = new QGroupBox(tr("Calibration board"), this);
  auto* form = new QFormLayout;
  type_ = new QComboBox(board_box);
  type_->addItem(tr("Chessboard"), static_cast<int>(BoardType::Chessboard));
  type_->addItem(tr("Circle grid"), static_cast<int>(BoardType::Circles));
  type_->addItem(tr("Asymmetric circle grid"), static_cast<int>(BoardType::AsymmetricCircles));
  type_->addItem(tr("ChArUco board"), static_cast<int>(BoardType::Charuco));
  form->addRow(tr("Type:"), type_);
  cols_ = new QSpinBox(board_box);
  rows_ = new QSpinBox(board_box);
  for (QSpinBox* s : {cols_, rows_}) s->setRange(2, 99);
  auto* counts = new QHBoxLayout;
  counts->addWidget(cols_);
  counts->addWidget(new QLabel(QStringLiteral("×"), board_box));
  counts->addWidget(rows_);
  counts->addStretch();
  form->addRow(tr("Columns × rows:"), counts);
  spacing_ = new QDoubleSpinBox(board_box);
  spacing_->setRange(0.5, 500);
  spacing_->setDecimals(3);
  spacing_->setSuffix(tr(" mm"));
  form->addRow(tr("Spacing:"), spacing_);
  // ChArUco only: the markers inside the white squares (docs/boards.md).
  charuco_row_ = new QWidget(board_box);
  auto* charuco = new QHBoxLayout(charuco_row_);
  charuco->setContentsMargins(0, 0, 0, 0);
  marker_ = new QDoubleSpinBox(charuco_row_);
  marker_->setRange(0.5, 500);
  marker_->setDecimals(3);
  marker_->setSuffix(tr(" mm"));
  dictionary_ = new QComboBox(charuco_row_);
  for (const CharucoDictionary& d : charucoDictionaries())
    dictionary_->addItem(QString::fromLatin1(d.name), QString::fromLatin1(d.name));
  charuco->addWidget(new QLabel(tr("Marker:"), charuco_row_));
  charuco->addWidget(marker_);
  charuco->addWidget(dictionary_, 1);
  form->addRow(charuco_row_);
  detector_ = new QComboBox(board_box);
  detector_->addItem(tr("Automatic (sector based, classic as fallback)"),
                     static_cast<int>(ChessboardDetector::Auto));
  detector_->addItem(tr("Sector based only"), static_cast<int>(ChessboardDetector::SectorBased));
  detector_->addItem(tr("Classic only"), static_cast<int>(ChessboardDetector::Classic));
  form->addRow(tr("Detector:"), detector_);
  auto* hint =
      new QLabel(tr("Chessboards count inner corners, circle grids circles and ChArUco boards "
                    "squares (its views may show part of the board)."),
                 board_box);
  hint->setWordWrap(true);
  form->addRow(hint);
  auto* board_layout = new QHBoxLayout(board_box);
  board_layout->addLayout(form, 1);
  auto* preview_column = new QVBoxLayout;
  preview_ = new BoardPreview(board_box);
  preview_column->addWidget(preview_, 1);
  size_label_ = new QLabel(board_box);
  preview_column->addWidget(size_label_);
  auto* print_row = new QHBoxLayout;
  auto* pdf = new QPushButton(tr("Save as PDF..."), board_box);
  auto* svg = new QPushButton(tr("Save as SVG..."), board_box);
  print_row->addWidget(pdf);
  print_row->addWidget(svg);
  print_row->addStretch();
  preview_column->addLayout(print_row);
  board_layout->addLayout(preview_column, 1);

  auto* session_box = new QGroupBox(tr("Session"), this);
  auto* session_layout = new QVBoxLayout(session_box);
  auto* session_row = new QHBoxLayout;
  session_row->addWidget(new QLabel(tr("Folder:"), session_box));
  session_ = new QLineEdit(session_box);
  session_row->addWidget(session_, 1);
  auto* browse = new QPushButton(tr("Browse..."), session_box);
  session_row->addWidget(browse);
  session_layout->addLayout(session_row);
  resume_ = new QCheckBox(tr("Resume from session"), session_box);
  session_layout->addWidget(resume_);

  status_ = new QLabel(this);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(board_box, 1);
  layout->addWidget(session_box);
  layout->addWidget(status_);

  connect(type_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &CameraBoardPage::boardChanged);
  connect(cols_, QOverload<int>::of(&QSpinBox::valueChanged), this, &CameraBoardPage::boardChanged);
  connect(rows_, QOverload<int>::of(&QSpinBox::valueChanged), this, &CameraBoardPage::boardChanged);
  connect(spacing_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          &CameraBoardPage::boardChanged);
  connect(marker_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          &CameraBoardPage::boardChanged);
  connect(dictionary_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &CameraBoardPage::boardChanged);
  connect(pdf, &QPushButton::clicked, this, &CameraBoardPage::choosePdf);
  connect(svg, &QPushButton::clicked, this, &CameraBoardPage::chooseSvg);
  connect(browse, &QPushButton::clicked, this, &CameraBoardPage::browseSession);
  connect(session_, &QLineEdit::textChanged, this, &CameraBoardPage::sessionChanged);

  BoardSpec board;
  try {
    board = BoardSpec::parse(wizard_.workbench().boardSpec());
  } catch (const std::exception&) {
    board = BoardSpec::parse("chessboard:9x6:25");
  }
  setBoardSpec(board);
  setSessionDir(wizard_.workbench().sessionDir());
}

BoardSpec CameraBoardPage::boardSpec() const {
  BoardSpec b;
  b.type = static_cast<BoardType>(type_->currentData().toInt());
  b.cols = cols_->value();
  b.rows = rows_->value();
  b.spacing_mm = spacing_->value();
  if (b.type == BoardType::Charuco) {
    b.marker_mm = marker_->value();
    b.dictionary = dictionary_->currentData().toString().toStdString();
  }
  return b;
}

void CameraBoardPage::setBoardSpec(const BoardSpec& board) {
  type_->setCurrentIndex(type_->findData(static_cast<int>(board.type)));
  cols_->setValue(board.cols);
  rows_->setValue(board.rows);
  spacing_->setValue(board.spacing_mm);
  // A ChArUco default that fits any square: markers at 3/4 of it, 5x5 bits.
  marker_->setValue(board.type == BoardType::Charuco ? board.marker_mm : 0.75 * board.spacing_mm);
  const int d = dictionary_->findData(
      QString::fromStdString(board.type == BoardType::Charuco ? board.dictionary : "DICT_5X5_100"));
  if (d >= 0) dictionary_->setCurrentIndex(d);
  boardChanged();
}

ChessboardDetector CameraBoardPage::detector() const {
  return static_cast<ChessboardDetector>(detector_->currentData().toInt());
}

void CameraBoardPage::setDetector(ChessboardDetector detector) {
  detector_->setCurrentIndex(detector_->findData(static_cast<int>(detector)));
}

fs::path CameraBoardPage::sessionDir() const {
  return fs::path(session_->text().trimmed().toStdString());
}

void CameraBoardPage::setSessionDir(const fs::path& dir) {
  session_->setText(QString::fromStdString(dir.string()));
  sessionChanged();
}

bool CameraBoardPage::resume() const { return resume_->isEnabled() && resume_->isChecked(); }
void CameraBoardPage::initializePage() { sessionChanged(); }

void CameraBoardPage::boardChanged() {
  const BoardSpec b = boardSpec();
  bool valid = true;
  try {
    b.check();
  } catch (const std::exception&) {
    valid = false;
  }
  detector_->setEnabled(b.type == BoardType::Chessboard);
  charuco_row_->setVisible(b.type == BoardType::Charuco);
  preview_->setBoard(b, valid);
  if (valid) {
    const QSizeF plate = boardPlate(b).size_mm;
    size_label_->setText(tr("%1: printed plate %2 × %3 mm")
                             .arg(QString::fromStdString(b.toString()))
                             .arg(plate.width(), 0, 'f', 1)
                             .arg(plate.height(), 0, 'f', 1));
  } else {
    size_label_->setText(tr("Not a usable board"));
  }
}

void CameraBoardPage::sessionChanged() {
  const fs::path dir = sessionDir();
  existing_views_ =
      dir.empty() ? 0 : static_cast<int>(imagesIn(dir / session_files::kCameraDir).size());
  resume_->setEnabled(existing_views_ > 0);
  resume_->setText(
      existing_views_ > 0
          ? tr("Resume from session (%n view(s) on disk are listed and used)", "", existing_views_)
          : tr("Resume from session (no camera views in this folder yet)"));
  if (existing_views_ > 0) resume_->setChecked(true);
  // A session remembers its board: take it, so resuming solves with the right one.
  if (!dir.empty() && fs::exists(dir / session_files::kInfo)) {
    try {
      const BoardSpec b = sessionBoard(dir);
      if (b != boardSpec()) setBoardSpec(b);
    } catch (const std::exception& e) {
      showStatus(QString::fromStdString(e.what()), true);
    }
  }
}

void CameraBoardPage::showStatus(const QString& text, bool error) {
  status_->setStyleSheet(error ? QStringLiteral("color: #c0392b;") : QString());
  status_->setText(text);
}

bool CameraBoardPage::savePdf(const QString& path) {
  try {
    const BoardSpec b = boardSpec();
    const PdfPage page = saveBoardPdf(path, b);
    QString text =
        tr("Saved %1 on %2 %3")
            .arg(path, page.size.name(),
                 page.orientation == QPageLayout::Portrait ? tr("portrait") : tr("landscape"));
    if (!page.fits_standard) text += tr(": larger than A3, print it at a print shop");
    showStatus(text + tr(". Print at 100 % and check the 100 mm bar."), false);
    wizard_.workbench().log(LogLevel::Info, text);
    return true;
  } catch (const std::exception& e) {
    const QString error = QString::fromStdString(e.what());
    showStatus(error, true);
    wizard_.workbench().log(LogLevel::Error, error);
    return false;
  }
}

bool CameraBoardPage::saveSvg(const QString& path) {
  try {
    saveBoardSvg(path, boardSpec());
    showStatus(tr("Saved %1 (sized in millimetres; print at 100 %).").arg(path), false);
    wizard_.workbench().log(LogLevel::Info, tr("Board printout saved to %1").arg(path));
    return true;
  } catch (const std::exception& e) {
    const QString error = QString::fromStdString(e.what());
    showStatus(error, true);
    wizard_.workbench().log(LogLevel::Error, error);
    return false;
  }
}

void CameraBoardPage::choosePdf() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save board as PDF"),
                                                    QStringLiteral("board.pdf"), tr("PDF (*.pdf)"));
  if (!path.isEmpty()) savePdf(path);
}

void CameraBoardPage::chooseSvg() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save board as SVG"),
                                                    QStringLiteral("board.svg"), tr("SVG (*.svg)"));
  if (!path.isEmpty()) saveSvg(path);
}

void CameraBoardPage::browseSession() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, tr("Session folder"), session_->text());
  if (!dir.isEmpty()) setSessionDir(dir.toStdString());
}

bool CameraBoardPage::validatePage() {
  Workbench& wb = wizard_.workbench();
  auto fail = [&](const QString& text) {
    showStatus(text, true);
    wb.log(LogLevel::Error, text);
    QMessageBox::warning(this, tr("Camera calibration"), text);
    return false;
  };
  const BoardSpec board = boardSpec();
  try {
    board.check();
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  const fs::path session = sessionDir();
  if (session.empty()) return fail(tr("Choose a session folder for the views."));
  try {
    if (wb.hasDevices()) {
      ops::openCaptureSession(session, wb.devices(), board.toString());
    } else if (!resume()) {
      return fail(tr("No devices are connected: resume a session that has camera views."));
    } else if (fs::exists(session / session_files::kInfo) && sessionBoard(session) != board) {
      return fail(tr("The session was taken with board %1, not %2.")
                      .arg(QString::fromStdString(sessionBoard(session).toString()),
                           QString::fromStdString(board.toString())));
    }
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  if (existing_views_ > 0 && !resume()) {
    // Starting over keeps the old views: they go to the trash folder.
    const auto answer = QMessageBox::question(
        this, tr("Start over"),
        tr("The session has %n camera view(s). Move them to %1 and start with none?", "",
           existing_views_)
            .arg(QString::fromStdString((session / "trash" / "camera").string())));
    if (answer != QMessageBox::Yes) return false;
    try {
      for (const fs::path& image : imagesIn(session / session_files::kCameraDir))
        moveCaptureToTrash(session, CaptureKind::Camera, image.stem().string());
    } catch (const std::exception& e) {
      return fail(QString::fromStdString(e.what()));
    }
  }
  wizard_.setSetup(board, detector(), session);
  showStatus({}, false);
  return true;
}

}  // namespace stria::gui
