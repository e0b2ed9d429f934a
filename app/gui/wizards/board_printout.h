#pragma once
// The calibration board as a printable file at true scale: PDF on A4 or A3 (whichever fits,
// either orientation) or SVG sized in millimetres. Below the board: a caption with its spec and
// a 100 mm check bar, so whoever prints it can measure that the printer kept 1:1 scale.
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QRectF>
#include <QSizeF>
#include <QString>

#include "core/camera/board.h"

namespace stria::gui {

// The board plate: the pattern plus a white quiet zone around it, in mm, with the board frame's
// origin (point 0 of objectPoints()) at `origin_mm` from the plate's top-left corner; board x
// runs right and y down as seen on the printed face.
struct BoardPlate {
  QSizeF size_mm;
  QPointF origin_mm;
};
BoardPlate boardPlate(const BoardSpec& board);

// Paints the plate in a painter whose unit is 1 mm, its top-left corner at (0, 0).
void paintBoardPlate(QPainter& painter, const BoardSpec& board);

// The printed sheet: the plate and the caption block under it (mm).
QSizeF printoutSize(const BoardSpec& board);

struct PdfPage {
  QPageSize size;  // A4 or A3; a custom size when the board does not fit A3
  QPageLayout::Orientation orientation = QPageLayout::Portrait;
  bool fits_standard = true;
};
// The first of A4 portrait, A4 landscape, A3 portrait, A3 landscape that holds the printout
// inside a printer's 8 mm margin.
PdfPage choosePdfPage(const BoardSpec& board);

// Writes the printout; throws std::runtime_error naming the file when it cannot be written.
PdfPage saveBoardPdf(const QString& path, const BoardSpec& board);
void saveBoardSvg(const QString& path, const BoardSpec& board);

}  // namespace stria::gui
