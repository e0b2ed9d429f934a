// The ChArUco printout: painted at true scale (the same painter the PDF and SVG use), it is a
// board Stria's detector finds whole, every corner where the board frame puts it.
#include <gtest/gtest.h>

#include <QImage>
#include <QPainter>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "app/gui/wizards/board_printout.h"
#include "core/camera/charuco.h"
#include "core/camera/detect.h"

namespace stria::gui {
namespace {

TEST(CharucoPrintout, PrintedBoardIsDetectedAtTrueScale) {
  const BoardSpec board = BoardSpec::parse("charuco:8x6:30:22:DICT_4X4_50");
  const BoardPlate plate = boardPlate(board);
  // Squares from (-s, -s) to ((cols - 1) s, (rows - 1) s) plus the quiet zone.
  EXPECT_NEAR(plate.size_mm.width(), 8 * 30 + 2 * 18, 1e-9);
  EXPECT_NEAR(plate.size_mm.height(), 6 * 30 + 2 * 18, 1e-9);
  EXPECT_NEAR(plate.origin_mm.x(), 18 + 30, 1e-9);
  const double px_per_mm = 4;
  QImage image(qRound(plate.size_mm.width() * px_per_mm),
               qRound(plate.size_mm.height() * px_per_mm), QImage::Format_Grayscale8);
  image.fill(Qt::white);
  {
    QPainter p(&image);
    p.scale(px_per_mm, px_per_mm);
    paintBoardPlate(p, board);
  }
  cv::Mat gray(image.height(), image.width(), CV_8UC1, image.bits(),
               static_cast<size_t>(image.bytesPerLine()));
  cv::Mat smooth;
  cv::GaussianBlur(gray, smooth, cv::Size(0, 0), 1.0);
  const Detection d = detectBoard(smooth, board);
  ASSERT_TRUE(d.found);
  EXPECT_EQ(d.points.size(), static_cast<size_t>(board.pointCount()));
  const auto object = detectedObjectPoints(board, d);
  double worst = 0;
  for (size_t k = 0; k < object.size(); ++k) {
    // Pixel centres at integers: a point at x mm lies at x * scale - 0.5.
    const double u = (plate.origin_mm.x() + object[k].x) * px_per_mm - 0.5;
    const double v = (plate.origin_mm.y() + object[k].y) * px_per_mm - 0.5;
    worst = std::max(worst, std::hypot(d.points[k].x - u, d.points[k].y - v));
  }
  EXPECT_LT(worst, 0.3);
}

}  // namespace
}  // namespace stria::gui
