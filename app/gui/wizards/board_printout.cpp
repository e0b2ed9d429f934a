#include "app/gui/wizards/board_printout.h"

#include <QCoreApplication>
#include <QFont>
#include <QPageLayout>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <algorithm>
#include <stdexcept>

#include "core/camera/charuco.h"

namespace stria::gui {
namespace {

constexpr double kCaptionMm = 22;       // caption block under the plate
constexpr double kMinWidthMm = 130;     // room for the caption and the 100 mm bar
constexpr double kPrinterMarginMm = 8;  // what most printers cannot reach
constexpr double kPdfDpi = 1200;

// Texts are translated with the literal context "stria::gui::BoardPrintout" (free functions have
// no class for tr(); lupdate reads the literal).

double circleRadius(const BoardSpec& b) { return 0.3 * b.spacing_mm; }  // as the virtual rig's

// Pattern extent in the board frame: [x0, x1] x [y0, y1].
QRectF patternBounds(const BoardSpec& b) {
  const double s = b.spacing_mm;
  switch (b.type) {
    case BoardType::Chessboard:
      return QRectF(QPointF(-s, -s), QPointF(b.cols * s, b.rows * s));
    case BoardType::Charuco:  // cols x rows squares, inner corner 0 at the origin
      return QRectF(QPointF(-s, -s), QPointF((b.cols - 1) * s, (b.rows - 1) * s));
    case BoardType::Circles: {
      const double r = circleRadius(b);
      return QRectF(QPointF(-r, -r), QPointF((b.cols - 1) * s + r, (b.rows - 1) * s + r));
    }
    case BoardType::AsymmetricCircles: {
      const double r = circleRadius(b);
      const double last = (2.0 * (b.cols - 1) + (b.rows > 1 ? 1 : 0)) * s;
      return QRectF(QPointF(-r, -r), QPointF(last + r, (b.rows - 1) * s + r));
    }
  }
  return {};
}

// The detectors need white around the pattern: 0.6 spacings (15 mm for 25 mm squares, as the
// virtual rig's boards), at least 10 mm.
double quietZone(const BoardSpec& b) { return std::max(10.0, 0.6 * b.spacing_mm); }

void drawTextMm(QPainter& p, const QRectF& rect_mm, const QString& text, double height_mm,
                int flags) {
  // Fonts take integer pixel sizes; draw in 0.1 mm units so heights like 3.5 mm work.
  p.save();
  p.scale(0.1, 0.1);
  QFont font(QStringLiteral("Sans Serif"));
  font.setPixelSize(static_cast<int>(height_mm * 10));
  p.setFont(font);
  p.setPen(Qt::black);
  const QRectF r(rect_mm.topLeft() * 10, rect_mm.size() * 10);
  p.drawText(r, flags, text);
  p.restore();
}

QString specCaption(const BoardSpec& b) {
  const QString spec = QString::fromStdString(b.toString());
  const QString spacing = QString::number(b.spacing_mm, 'g', 6);
  switch (b.type) {
    case BoardType::Chessboard:
    case BoardType::Charuco:  // the spec names the markers; the points are the inner corners
      return QCoreApplication::translate(
                 "stria::gui::BoardPrintout",
                 "Stria calibration board %1: %2 x %3 inner corners, %4 mm squares")
          .arg(spec)
          .arg(b.pointCols())
          .arg(b.pointRows())
          .arg(spacing);
    case BoardType::Circles:
      return QCoreApplication::translate("stria::gui::BoardPrintout",
                                         "Stria calibration board %1: %2 x %3 circles, %4 mm apart")
          .arg(spec)
          .arg(b.cols)
          .arg(b.rows)
          .arg(spacing);
    case BoardType::AsymmetricCircles:
      return QCoreApplication::translate(
                 "stria::gui::BoardPrintout",
                 "Stria calibration board %1: asymmetric grid of %2 x %3 circles, %4 mm spacing")
          .arg(spec)
          .arg(b.cols)
          .arg(b.rows)
          .arg(spacing);
  }
  return spec;
}

// Caption and check bar in the block of `width` mm whose top-left is `top_left`.
void paintCaption(QPainter& p, const BoardSpec& b, QPointF top_left, double width) {
  drawTextMm(p, QRectF(top_left + QPointF(0, 3), QSizeF(width, 6)), specCaption(b), 3.5,
             Qt::AlignLeft | Qt::AlignVCenter);
  const QPointF bar = top_left + QPointF(0, 11);
  p.setPen(Qt::NoPen);
  p.setBrush(Qt::black);
  p.drawRect(QRectF(bar, QSizeF(100, 2.5)));
  QPen tick(Qt::black);
  tick.setWidthF(0.25);
  p.setPen(tick);
  for (int i = 0; i <= 10; ++i) {
    const double x = bar.x() + 10.0 * i;
    p.drawLine(QPointF(x, bar.y() - (i % 5 == 0 ? 2.0 : 1.0)), QPointF(x, bar.y() + 2.5));
  }
  drawTextMm(p, QRectF(bar + QPointF(0, 3), QSizeF(width, 5)),
             QCoreApplication::translate(
                 "stria::gui::BoardPrintout",
                 "Check bar: must measure 100 mm. Print at 100 % (no \"fit to page\")."),
             3, Qt::AlignLeft | Qt::AlignVCenter);
}

// Plate at (0, 0), caption below it; painter in mm.
void paintPrintout(QPainter& p, const BoardSpec& b) {
  p.fillRect(QRectF(QPointF(0, 0), printoutSize(b)), Qt::white);
  paintBoardPlate(p, b);
  const BoardPlate plate = boardPlate(b);
  // A light hairline at the plate's edge to cut along (outside the quiet zone).
  QPen cut(QColor(190, 190, 190));
  cut.setWidthF(0.2);
  p.setPen(cut);
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRectF(QPointF(0, 0), plate.size_mm));
  paintCaption(p, b, QPointF(0, plate.size_mm.height()), printoutSize(b).width());
}

// A ChArUco board as OpenCV's CharucoBoard::draw lays it out (core/camera/charuco.h), in
// vectors: square (sx, sy) covers [(sx - 1) s, sx s] x [(sy - 1) s, sy s], dark when sx + sy is
// even; marker id k (row by row over the white squares) centred in its square, a black border of
// one cell around the dictionary's bits. The virtual rig renders the same layout.
void paintCharuco(QPainter& p, const BoardSpec& b) {
  const double s = b.spacing_mm, m = b.marker_mm, d = 0.5 * (s - m);
  int marker = 0;
  for (int sy = 0; sy < b.rows; ++sy)
    for (int sx = 0; sx < b.cols; ++sx) {
      const QPointF corner((sx - 1) * s, (sy - 1) * s);
      if ((sx + sy) % 2 == 0) {
        p.drawRect(QRectF(corner, QSizeF(s, s)));
        continue;
      }
      const cv::Mat bits = charucoMarkerBits(b, marker++);
      const double cell = m / (bits.rows + 2);
      const QPointF origin = corner + QPointF(d, d);
      p.drawRect(QRectF(origin, QSizeF(m, m)));
      p.setBrush(Qt::white);
      for (int r = 0; r < bits.rows; ++r)
        for (int c = 0; c < bits.cols; ++c)
          if (bits.at<uint8_t>(r, c))
            p.drawRect(
                QRectF(origin + QPointF((c + 1) * cell, (r + 1) * cell), QSizeF(cell, cell)));
      p.setBrush(Qt::black);
    }
}

}  // namespace

BoardPlate boardPlate(const BoardSpec& b) {
  b.check();
  const QRectF bounds = patternBounds(b);
  const double q = quietZone(b);
  return {bounds.size() + QSizeF(2 * q, 2 * q), QPointF(q, q) - bounds.topLeft()};
}

void paintBoardPlate(QPainter& p, const BoardSpec& b) {
  const BoardPlate plate = boardPlate(b);
  p.save();
  p.setRenderHint(QPainter::Antialiasing, false);
  p.setPen(Qt::NoPen);
  p.setBrush(Qt::white);
  p.drawRect(QRectF(QPointF(0, 0), plate.size_mm));
  p.translate(plate.origin_mm);  // board frame from here on
  p.setBrush(Qt::black);
  const double s = b.spacing_mm;
  if (b.type == BoardType::Chessboard) {
    // Square (i, j) covers [i s, (i + 1) s] x [j s, (j + 1) s]; dark when i + j is even, so the
    // square between points 0, 1, cols and cols + 1 is dark (what detectBoard expects).
    for (int j = -1; j < b.rows; ++j)
      for (int i = -1; i < b.cols; ++i)
        if (((i + j) % 2 + 2) % 2 == 0) p.drawRect(QRectF(i * s, j * s, s, s));
  } else if (b.type == BoardType::Charuco) {
    paintCharuco(p, b);
  } else {
    p.setRenderHint(QPainter::Antialiasing, true);
    const double r = circleRadius(b);
    for (const cv::Point3f& c : b.objectPoints()) p.drawEllipse(QPointF(c.x, c.y), r, r);
  }
  p.restore();
}

QSizeF printoutSize(const BoardSpec& b) {
  const QSizeF plate = boardPlate(b).size_mm;
  return {std::max(plate.width(), kMinWidthMm), plate.height() + kCaptionMm};
}

PdfPage choosePdfPage(const BoardSpec& b) {
  const QSizeF need = printoutSize(b);
  for (QPageSize::PageSizeId id : {QPageSize::A4, QPageSize::A3}) {
    const QSizeF portrait = QPageSize(id).size(QPageSize::Millimeter);
    for (auto orientation : {QPageLayout::Portrait, QPageLayout::Landscape}) {
      const QSizeF page = orientation == QPageLayout::Portrait ? portrait : portrait.transposed();
      const QSizeF usable = page - QSizeF(2 * kPrinterMarginMm, 2 * kPrinterMarginMm);
      if (need.width() <= usable.width() && need.height() <= usable.height())
        return {QPageSize(id), orientation, true};
    }
  }
  const QSizeF custom = need + QSizeF(2 * kPrinterMarginMm, 2 * kPrinterMarginMm);
  return {QPageSize(custom, QPageSize::Millimeter, QStringLiteral("Board")), QPageLayout::Portrait,
          false};
}

PdfPage saveBoardPdf(const QString& path, const BoardSpec& b) {
  const PdfPage page = choosePdfPage(b);
  QPdfWriter writer(path);
  writer.setCreator(QStringLiteral("Stria"));
  writer.setTitle(specCaption(b));
  writer.setResolution(static_cast<int>(kPdfDpi));
  writer.setPageLayout(
      QPageLayout(page.size, page.orientation, QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
  QPainter p;
  if (!p.begin(&writer))
    throw std::runtime_error("board printout: cannot write '" + path.toStdString() + "'");
  p.scale(kPdfDpi / 25.4, kPdfDpi / 25.4);  // 1 unit = 1 mm on paper
  const QSizeF paper = writer.pageLayout().fullRect(QPageLayout::Millimeter).size();
  const QSizeF need = printoutSize(b);
  p.translate((paper.width() - need.width()) / 2, (paper.height() - need.height()) / 2);
  paintPrintout(p, b);
  if (!p.end())
    throw std::runtime_error("board printout: writing '" + path.toStdString() + "' failed");
  return page;
}

void saveBoardSvg(const QString& path, const BoardSpec& b) {
  const QSizeF need = printoutSize(b);
  QSvgGenerator svg;
  svg.setFileName(path);
  svg.setTitle(specCaption(b));
  svg.setDescription(QCoreApplication::translate(
      "stria::gui::BoardPrintout", "Print at 100 % scale; the check bar must measure 100 mm."));
  // 254 dpi = 10 units per mm for the width/height attributes (whole units); the drawing itself
  // is in mm through the view box.
  svg.setResolution(254);
  svg.setSize(QSize(qRound(need.width() * 10), qRound(need.height() * 10)));
  svg.setViewBox(QRectF(QPointF(0, 0), need));
  QPainter p;
  if (!p.begin(&svg))
    throw std::runtime_error("board printout: cannot write '" + path.toStdString() + "'");
  paintPrintout(p, b);
  if (!p.end())
    throw std::runtime_error("board printout: writing '" + path.toStdString() + "' failed");
}

}  // namespace stria::gui
