// Tests of the live camera view: coordinate mapping under zoom and pan, wheel zoom about the
// cursor, pixel readout of 8-bit, 16-bit and BGR images, clicks, and the overlays' pixels.
#include "widgets/live_view.h"

#include <gtest/gtest.h>

#include "gui/gui_test_support.h"

#include <QApplication>
#include <QColor>
#include <QImage>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include <opencv2/core.hpp>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace {

using View = stria::widgets::LiveView;

constexpr double kEps = 1e-9;

// Shows `view` at the given size and waits until it is on screen.
void showAt(View& view, int width, int height) {
  view.resize(width, height);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  ASSERT_EQ(view.size(), QSize(width, height));
}

void sendMouse(QWidget& widget, QEvent::Type type, QPoint pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent event(type, QPointF(pos), QPointF(widget.mapToGlobal(pos)), button, buttons,
                    Qt::NoModifier);
  QApplication::sendEvent(&widget, &event);
}

void hover(QWidget& widget, QPoint pos) {
  sendMouse(widget, QEvent::MouseMove, pos, Qt::NoButton, Qt::NoButton);
}

void drag(QWidget& widget, Qt::MouseButton button, QPoint from, QPoint to) {
  sendMouse(widget, QEvent::MouseButtonPress, from, button, button);
  sendMouse(widget, QEvent::MouseMove, (from + to) / 2, Qt::NoButton, button);
  sendMouse(widget, QEvent::MouseMove, to, Qt::NoButton, button);
  sendMouse(widget, QEvent::MouseButtonRelease, to, button, Qt::NoButton);
}

void click(QWidget& widget, QPoint pos) {
  sendMouse(widget, QEvent::MouseButtonPress, pos, Qt::LeftButton, Qt::LeftButton);
  sendMouse(widget, QEvent::MouseButtonRelease, pos, Qt::LeftButton, Qt::NoButton);
}

void wheel(QWidget& widget, QPoint pos, int delta) {
  QWheelEvent event(QPointF(pos), QPointF(widget.mapToGlobal(pos)), QPoint(), QPoint(0, delta),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&widget, &event);
}

// The continuous widget point of the mouse at widget pixel `pos` (its centre).
QPointF centreOf(QPoint pos) { return QPointF(pos) + QPointF(0.5, 0.5); }

// A 100 x 80 8-bit image with a different value at (almost) every pixel.
cv::Mat pattern8() {
  cv::Mat image(80, 100, CV_8UC1);
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u) image.at<uchar>(v, u) = uchar((u * 3 + v * 7) % 250);
  return image;
}

bool isRed(QRgb c) { return qRed(c) == 255 && qGreen(c) == 0 && qBlue(c) == 0; }
bool isGray(QRgb c) { return qRed(c) == qGreen(c) && qGreen(c) == qBlue(c); }
bool isGreenish(QRgb c) { return qGreen(c) > 170 && qRed(c) < 90 && qBlue(c) < 90; }
bool isReddish(QRgb c) { return qRed(c) > 190 && qGreen(c) < 90 && qBlue(c) < 90; }
bool isCyanish(QRgb c) { return qRed(c) < 90 && qGreen(c) > 190 && qBlue(c) > 190; }
bool isYellowish(QRgb c) { return qRed(c) > 190 && qGreen(c) > 170 && qBlue(c) < 90; }

int countPixels(const QImage& image, bool (*predicate)(QRgb)) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (predicate(image.pixel(x, y))) ++count;
  return count;
}

int differingPixels(const QImage& a, const QImage& b) {
  int count = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.pixel(x, y) != b.pixel(x, y)) ++count;
  return count;
}

TEST(LiveView, FitsImageWithOpenCvPixelCentres) {
  View view;
  EXPECT_EQ(view.sizeHint(), QSize(800, 600));
  view.setImage(pattern8());
  showAt(view, 400, 320);
  EXPECT_TRUE(view.isFitToWindow());
  EXPECT_DOUBLE_EQ(view.zoom(), 4.0);
  // Pixel (0,0) covers [-0.5, 0.5]: its centre is at widget (2,2), its corner at (0,0).
  EXPECT_NEAR(view.imageToWidget(QPointF(0, 0)).x(), 2.0, kEps);
  EXPECT_NEAR(view.imageToWidget(QPointF(0, 0)).y(), 2.0, kEps);
  EXPECT_NEAR(view.imageToWidget(QPointF(-0.5, -0.5)).x(), 0.0, kEps);
  EXPECT_NEAR(view.widgetToImage(QPointF(400, 320)).x(), 99.5, kEps);
  EXPECT_NEAR(view.widgetToImage(QPointF(400, 320)).y(), 79.5, kEps);

  // A wider widget: the height limits the zoom and the image is centred horizontally.
  view.resize(500, 320);
  EXPECT_DOUBLE_EQ(view.zoom(), 4.0);
  EXPECT_NEAR(view.imageToWidget(QPointF(-0.5, -0.5)).x(), 50.0, kEps);
  EXPECT_NEAR(view.imageToWidget(QPointF(-0.5, -0.5)).y(), 0.0, kEps);
}

TEST(LiveView, CoordinateRoundTripUnderZoomAndPan) {
  View view;
  view.setImage(pattern8());
  showAt(view, 400, 320);
  QSignalSpy clicks(&view, &View::imageClicked);

  view.setZoom(3.7);
  EXPECT_DOUBLE_EQ(view.zoom(), 3.7);
  EXPECT_FALSE(view.isFitToWindow());
  const QPointF before = view.imageToWidget(QPointF(10.25, -3.5));
  drag(view, Qt::LeftButton, QPoint(200, 160), QPoint(237, 137));
  const QPointF after = view.imageToWidget(QPointF(10.25, -3.5));
  EXPECT_NEAR(after.x() - before.x(), 37.0, kEps);
  EXPECT_NEAR(after.y() - before.y(), -23.0, kEps);
  EXPECT_EQ(clicks.count(), 0) << "a drag is not a click";

  drag(view, Qt::MiddleButton, QPoint(100, 100), QPoint(95, 103));  // pans without threshold
  const QPointF after_middle = view.imageToWidget(QPointF(10.25, -3.5));
  EXPECT_NEAR(after_middle.x() - after.x(), -5.0, kEps);
  EXPECT_NEAR(after_middle.y() - after.y(), 3.0, kEps);
  EXPECT_DOUBLE_EQ(view.zoom(), 3.7);

  for (const QPointF p : {QPointF(0, 0), QPointF(-0.5, -0.5), QPointF(99.5, 79.5),
                          QPointF(12.34, 56.78), QPointF(-20.1, 300.9)}) {
    const QPointF w = view.imageToWidget(p);
    const QPointF back = view.widgetToImage(w);
    EXPECT_NEAR(back.x(), p.x(), kEps);
    EXPECT_NEAR(back.y(), p.y(), kEps);
    // One image pixel is zoom() widget pixels.
    const QPointF step = view.imageToWidget(p + QPointF(1, 1)) - w;
    EXPECT_NEAR(step.x(), 3.7, 1e-9);
    EXPECT_NEAR(step.y(), 3.7, 1e-9);
  }

  // Zooming with setZoom keeps the widget centre's image point.
  const QPointF centre_image = view.widgetToImage(QPointF(200, 160));
  view.setZoom(0.5);
  EXPECT_NEAR(view.widgetToImage(QPointF(200, 160)).x(), centre_image.x(), 1e-9);
  EXPECT_NEAR(view.widgetToImage(QPointF(200, 160)).y(), centre_image.y(), 1e-9);
}

TEST(LiveView, WheelZoomKeepsImagePointUnderCursor) {
  View view;
  view.setImage(pattern8());
  showAt(view, 400, 320);
  QSignalSpy zooms(&view, &View::zoomChanged);

  const QPoint cursor(123, 77);
  const QPointF fixed = view.widgetToImage(centreOf(cursor));
  wheel(view, cursor, 120);
  EXPECT_NEAR(view.zoom(), 4.0 * View::kWheelStep, 1e-12);
  EXPECT_EQ(zooms.count(), 1);
  EXPECT_FALSE(view.isFitToWindow());
  QPointF now = view.widgetToImage(centreOf(cursor));
  EXPECT_NEAR(now.x(), fixed.x(), 1e-9);
  EXPECT_NEAR(now.y(), fixed.y(), 1e-9);

  const QPoint other(311, 250);
  const QPointF fixed_other = view.widgetToImage(centreOf(other));
  wheel(view, other, -360);
  EXPECT_NEAR(view.zoom(), 4.0 / (View::kWheelStep * View::kWheelStep), 1e-12);
  now = view.widgetToImage(centreOf(other));
  EXPECT_NEAR(now.x(), fixed_other.x(), 1e-9);
  EXPECT_NEAR(now.y(), fixed_other.y(), 1e-9);

  // Limits: 1/16 .. 32.
  for (int i = 0; i < 40; ++i) wheel(view, cursor, 120);
  EXPECT_DOUBLE_EQ(view.zoom(), 32.0);
  for (int i = 0; i < 80; ++i) wheel(view, cursor, -120);
  EXPECT_DOUBLE_EQ(view.zoom(), 1.0 / 16.0);
  view.setZoom(1000.0);
  EXPECT_DOUBLE_EQ(view.zoom(), 32.0);

  // A double-click fits again.
  sendMouse(view, QEvent::MouseButtonDblClick, QPoint(50, 50), Qt::LeftButton, Qt::LeftButton);
  EXPECT_TRUE(view.isFitToWindow());
  EXPECT_DOUBLE_EQ(view.zoom(), 4.0);
}

TEST(LiveView, PixelHoveredReports8BitValue) {
  View view;
  const cv::Mat image = pattern8();
  view.setImage(image);
  showAt(view, 400, 320);  // zoom 4: image pixel u covers widget pixels 4u .. 4u+3
  QSignalSpy spy(&view, &View::pixelHovered);

  hover(view, QPoint(29, 13));
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.last().at(0).toInt(), 7);
  EXPECT_EQ(spy.last().at(1).toInt(), 3);
  EXPECT_DOUBLE_EQ(spy.last().at(2).toDouble(), image.at<uchar>(3, 7));
  EXPECT_TRUE(view.infoText().contains(QString("7, 3: %1").arg(image.at<uchar>(3, 7))))
      << view.infoText().toStdString();
  EXPECT_TRUE(view.infoText().contains("100 x 80")) << view.infoText().toStdString();
  EXPECT_TRUE(view.infoText().contains("8-bit")) << view.infoText().toStdString();

  // Pixel boundaries: widget x 31 is still u = 7, x 32 is u = 8.
  hover(view, QPoint(31, 15));
  EXPECT_EQ(spy.last().at(0).toInt(), 7);
  EXPECT_EQ(spy.last().at(1).toInt(), 3);
  hover(view, QPoint(32, 16));
  EXPECT_EQ(spy.last().at(0).toInt(), 8);
  EXPECT_EQ(spy.last().at(1).toInt(), 4);
  EXPECT_DOUBLE_EQ(spy.last().at(2).toDouble(), image.at<uchar>(4, 8));

  // The last pixel, at the bottom-right widget pixel.
  hover(view, QPoint(399, 319));
  EXPECT_EQ(spy.last().at(0).toInt(), 99);
  EXPECT_EQ(spy.last().at(1).toInt(), 79);
  EXPECT_DOUBLE_EQ(spy.last().at(2).toDouble(), image.at<uchar>(79, 99));

  // Off the image: no signal, no readout.
  view.setZoom(1.0);
  const int count = spy.count();
  const QPointF outside = view.imageToWidget(QPointF(-3, -3));
  hover(view, outside.toPoint());
  EXPECT_EQ(spy.count(), count);
  EXPECT_FALSE(view.infoText().contains(":")) << view.infoText().toStdString();
}

TEST(LiveView, PixelHoveredReports16BitValueInDnOfBitDepth) {
  cv::Mat image(80, 100, CV_16UC1, cv::Scalar(1000));
  image.at<uint16_t>(40, 50) = 4000;
  View view;
  view.setBitDepth(12);
  view.setImage(image);
  showAt(view, 400, 320);
  view.setShowInfo(false);
  EXPECT_EQ(view.bitDepth(), 12);
  QSignalSpy spy(&view, &View::pixelHovered);

  hover(view, QPoint(4 * 50 + 2, 4 * 40 + 1));
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.last().at(0).toInt(), 50);
  EXPECT_EQ(spy.last().at(1).toInt(), 40);
  EXPECT_DOUBLE_EQ(spy.last().at(2).toDouble(), 4000.0);
  EXPECT_TRUE(view.infoText().contains("50, 40: 4000")) << view.infoText().toStdString();
  EXPECT_TRUE(view.infoText().contains("12-bit")) << view.infoText().toStdString();

  // Shown scaled to 8 bit by the bit depth: 4000 * 255 / 4095 = 249.1, 1000 -> 62.3.
  EXPECT_EQ(view.displayImage().pixelColor(50, 40).red(), 249);
  EXPECT_EQ(view.displayImage().pixelColor(0, 0).red(), 62);
  const QImage shot = view.grab().toImage();
  EXPECT_EQ(qRed(shot.pixel(4 * 50 + 1, 4 * 40 + 1)), 249);
  EXPECT_EQ(qGreen(shot.pixel(4 * 50 + 1, 4 * 40 + 1)), 249);
  EXPECT_EQ(qRed(shot.pixel(4 * 50 + 5, 4 * 40 + 1)), 62);

  // Automatic depth is 16: the same value reads the same DN, displayed darker.
  view.setBitDepth(0);
  EXPECT_EQ(view.bitDepth(), 16);
  EXPECT_EQ(view.displayImage().pixelColor(50, 40).red(), 16);  // 4000 * 255 / 65535 = 15.6
  hover(view, QPoint(4 * 50 + 2, 4 * 40 + 1));
  EXPECT_DOUBLE_EQ(spy.last().at(2).toDouble(), 4000.0);
}

TEST(LiveView, ReadsBgrPixels) {
  cv::Mat image(80, 100, CV_8UC3, cv::Scalar(0, 0, 0));
  image.at<cv::Vec3b>(5, 6) = cv::Vec3b(10, 20, 200);  // B, G, R
  View view;
  view.setImage(image);
  showAt(view, 400, 320);
  QSignalSpy spy(&view, &View::pixelHovered);
  hover(view, QPoint(4 * 6 + 1, 4 * 5 + 1));
  ASSERT_EQ(spy.count(), 1);
  EXPECT_NEAR(spy.last().at(2).toDouble(), 0.114 * 10 + 0.587 * 20 + 0.299 * 200, 1e-9);
  EXPECT_TRUE(view.infoText().contains("6, 5: R 200 G 20 B 10")) << view.infoText().toStdString();
  view.setShowInfo(false);
  const QImage shot = view.grab().toImage();
  EXPECT_EQ(shot.pixel(4 * 6 + 2, 4 * 5 + 2), qRgb(200, 20, 10));
}

TEST(LiveView, ImageClickedGivesSubPixelCoordinates) {
  View view;
  view.setImage(pattern8());
  showAt(view, 500, 320);  // zoom 4, image from widget x 50 to 450
  QSignalSpy spy(&view, &View::imageClicked);

  click(view, QPoint(60, 22));
  ASSERT_EQ(spy.count(), 1);
  EXPECT_NEAR(spy.last().at(0).toDouble(), (60.5 - 50.0) / 4.0 - 0.5, kEps);  // 2.125
  EXPECT_NEAR(spy.last().at(1).toDouble(), 22.5 / 4.0 - 0.5, kEps);           // 5.125

  click(view, QPoint(20, 100));  // left of the image
  EXPECT_EQ(spy.count(), 1);

  // A small movement below the drag distance is still a click at the press position.
  sendMouse(view, QEvent::MouseButtonPress, QPoint(449, 319), Qt::LeftButton, Qt::LeftButton);
  sendMouse(view, QEvent::MouseMove, QPoint(450, 319), Qt::NoButton, Qt::LeftButton);
  sendMouse(view, QEvent::MouseButtonRelease, QPoint(450, 319), Qt::LeftButton, Qt::NoButton);
  ASSERT_EQ(spy.count(), 2);
  EXPECT_NEAR(spy.last().at(0).toDouble(), 99.5 - 0.5 / 4.0, kEps);
  EXPECT_NEAR(spy.last().at(1).toDouble(), 79.5 - 0.5 / 4.0, kEps);
}

TEST(LiveView, SaturationOverlayPaintsOnlySaturatedPixels) {
  cv::Mat image(80, 100, CV_8UC1, cv::Scalar(100));
  image(cv::Rect(20, 10, 10, 5)).setTo(255);
  image.at<uchar>(60, 70) = 255;
  image.at<uchar>(61, 70) = 254;  // one below the maximum: not saturated
  View view;
  view.setShowInfo(false);
  view.setImage(image);
  showAt(view, 400, 320);  // zoom 4, offset 0: widget pixel (x, y) shows image (x/4, y/4)

  const QImage plain = view.grab().toImage();
  EXPECT_EQ(countPixels(plain, isRed), 0);

  view.setShowSaturation(true);
  const QImage shot = view.grab().toImage();
  int red = 0;
  int wrong = 0;
  for (int y = 0; y < shot.height(); ++y)
    for (int x = 0; x < shot.width(); ++x) {
      const QRgb c = shot.pixel(x, y);
      const bool saturated = image.at<uchar>(y / 4, x / 4) == 255;
      if (saturated ? !isRed(c) : !isGray(c)) ++wrong;
      if (isRed(c)) ++red;
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(red, (10 * 5 + 1) * 16);

  // 16-bit, 12-bit depth: 4095 and above are saturated, 4094 is not.
  cv::Mat image16(80, 100, CV_16UC1, cv::Scalar(2000));
  image16.at<uint16_t>(1, 1) = 4095;
  image16.at<uint16_t>(1, 3) = 4094;
  image16.at<uint16_t>(3, 1) = 65535;
  view.setBitDepth(12);
  view.setImage(image16);
  const QImage shot16 = view.grab().toImage();
  EXPECT_EQ(countPixels(shot16, isRed), 2 * 16);
  EXPECT_TRUE(isRed(shot16.pixel(4 * 1 + 1, 4 * 1 + 1)));
  EXPECT_TRUE(isRed(shot16.pixel(4 * 1 + 1, 4 * 3 + 1)));
  EXPECT_TRUE(isGray(shot16.pixel(4 * 3 + 1, 4 * 1 + 1)));
  // At 16-bit depth only 65535 is saturated.
  view.setBitDepth(16);
  EXPECT_EQ(countPixels(view.grab().toImage(), isRed), 16);

  view.setShowSaturation(false);
  EXPECT_EQ(countPixels(view.grab().toImage(), isRed), 0);
}

TEST(LiveView, CornerOverlayIsVisibleInOrderAndColour) {
  View view;
  view.setShowInfo(false);
  view.setImage(cv::Mat(80, 100, CV_8UC1, cv::Scalar(90)));
  showAt(view, 400, 320);
  const QImage blank = view.grab().toImage();
  EXPECT_EQ(stria::test::nonBackgroundPixels(blank), 0);

  std::vector<cv::Point2f> corners;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 5; ++c) corners.emplace_back(20.f + 12.f * c, 15.f + 12.f * r);
  view.setCorners(corners, true);
  const QImage found = view.grab().toImage();
  EXPECT_GT(stria::test::nonBackgroundPixels(found), 500);
  EXPECT_GT(countPixels(found, isGreenish), 300);
  EXPECT_EQ(countPixels(found, isReddish), 0);
  // The crosses are centred on the corners: corner 7 at image (44, 27) -> widget (178, 110).
  EXPECT_TRUE(isGreenish(found.pixel(178, 110))) << std::hex << found.pixel(178, 110);

  view.setCorners(corners, false);
  const QImage partial = view.grab().toImage();
  EXPECT_GT(countPixels(partial, isReddish), 300);
  EXPECT_EQ(countPixels(partial, isGreenish), 0);

  // The overlay follows the zoom: zoomed out it covers fewer pixels, but stays visible.
  view.setCorners(corners, true);
  view.setZoom(0.5);
  const QImage small = view.grab().toImage();
  EXPECT_GT(countPixels(small, isGreenish), 50);

  view.setShowCorners(false);
  view.fitToWindow();
  EXPECT_EQ(differingPixels(view.grab().toImage(), blank), 0);
}

TEST(LiveView, StripeAndRoiOverlays) {
  View view;
  view.setShowInfo(false);
  view.setImage(cv::Mat(80, 100, CV_8UC1, cv::Scalar(60)));
  showAt(view, 400, 320);
  EXPECT_EQ(countPixels(view.grab().toImage(), isCyanish), 0);

  std::vector<cv::Point2f> stripe;
  for (int v = 0; v < 80; ++v) stripe.emplace_back(50.3f, float(v));
  view.setStripePoints(stripe);
  const QImage with_stripe = view.grab().toImage();
  EXPECT_GT(countPixels(with_stripe, isCyanish), 80);
  EXPECT_TRUE(isCyanish(with_stripe.pixel(int(4 * 50.8), 4 * 40 + 2)));
  view.setShowStripePoints(false);
  EXPECT_EQ(countPixels(view.grab().toImage(), isCyanish), 0);

  view.setRoi(QRect(10, 10, 30, 20));  // pixels 10..39 x 10..29: edges at widget 40, 160 / 120
  const QImage with_roi = view.grab().toImage();
  EXPECT_GT(countPixels(with_roi, isYellowish), 100);
  EXPECT_TRUE(isYellowish(with_roi.pixel(40, 42)) || isYellowish(with_roi.pixel(39, 42)));
  EXPECT_FALSE(isYellowish(with_roi.pixel(100, 80)));  // inside
  view.setRoi(QRect());
  EXPECT_EQ(countPixels(view.grab().toImage(), isYellowish), 0);
}

TEST(LiveView, ReusesBuffersForFramesOfTheSameSize) {
  View view;
  cv::Mat frame(1024, 1280, CV_8UC1, cv::Scalar(1));
  view.setImage(frame);
  const uchar* bits = view.displayImage().constBits();
  EXPECT_EQ(view.rawImage().data, bits) << "8-bit frames are read out from the display copy";
  frame.setTo(2);
  view.setImage(frame);
  EXPECT_EQ(view.displayImage().constBits(), bits);
  EXPECT_EQ(view.pixelValue(1279, 1023), 2.0);
  EXPECT_EQ(view.displayImage().pixelColor(1279, 1023).red(), 2);
  // The caller's buffer may change afterwards: the view keeps its copy.
  frame.setTo(3);
  EXPECT_EQ(view.pixelValue(0, 0), 2.0);
  // A sub-image (non-contiguous) is copied row by row.
  cv::Mat big(1100, 1400, CV_8UC1, cv::Scalar(7));
  view.setImage(big(cv::Rect(5, 6, 1280, 1024)));
  EXPECT_EQ(view.displayImage().constBits(), bits);
  EXPECT_EQ(view.pixelValue(640, 512), 7.0);

  cv::Mat frame16(1024, 1280, CV_16UC1, cv::Scalar(100));
  view.setImage(frame16);
  const uchar* raw16 = view.rawImage().data;
  view.setImage(frame16);
  EXPECT_EQ(view.rawImage().data, raw16);
  EXPECT_NE(view.rawImage().data, frame16.data);

  view.setImage(cv::Mat());
  EXPECT_FALSE(view.hasImage());
  EXPECT_EQ(view.infoText(), View::tr("No image"));
}

TEST(LiveView, RejectsUnsupportedInput) {
  View view;
  EXPECT_THROW(view.setImage(cv::Mat(4, 4, CV_32FC1, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(view.setImage(cv::Mat(4, 4, CV_8UC4, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(view.setBitDepth(17), std::invalid_argument);
  EXPECT_THROW(view.setBitDepth(-1), std::invalid_argument);
  EXPECT_FALSE(view.hasImage());
}

// A composed scene with every overlay; saved to $STRIA_LIVE_VIEW_SCREENSHOT when set.
TEST(LiveView, ScreenshotWithAllOverlays) {
  cv::Mat image(512, 640, CV_8UC1);
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u)
      image.at<uchar>(v, u) = uchar(((u / 40 + v / 40) % 2) ? 200 : 40);
  for (int v = 0; v < image.rows; ++v)
    for (int du = -2; du <= 2; ++du) image.at<uchar>(v, 400 + v / 8 + du) = 255;
  std::vector<cv::Point2f> corners;
  for (int r = 1; r < 6; ++r)
    for (int c = 1; c < 8; ++c) corners.emplace_back(40.f * c - 0.5f, 40.f * r - 0.5f);
  std::vector<cv::Point2f> stripe;
  for (int v = 0; v < image.rows; v += 2) stripe.emplace_back(400.f + v / 8.f, float(v));

  View view;
  view.setImage(image);
  view.setShowSaturation(true);
  view.setCorners(corners, true);
  view.setStripePoints(stripe);
  view.setRoi(QRect(20, 20, 600, 460));
  view.setFrameRate(29.97);
  showAt(view, 800, 600);
  hover(view, view.imageToWidget(QPointF(120, 80)).toPoint());
  EXPECT_TRUE(view.infoText().contains("29.97") || view.infoText().contains("30.0"))
      << view.infoText().toStdString();
  const QImage shot = view.grab().toImage();
  EXPECT_GT(countPixels(shot, isGreenish), 100);
  EXPECT_GT(countPixels(shot, isRed), 100);
  EXPECT_GT(countPixels(shot, isCyanish), 100);
  EXPECT_GT(countPixels(shot, isYellowish), 100);
  if (const char* path = std::getenv("STRIA_LIVE_VIEW_SCREENSHOT")) {
    EXPECT_TRUE(shot.save(QString::fromLocal8Bit(path)));
    // Zoomed in about corner 34, then about the stripe: pixels, crosses, labels and dots.
    view.setShowInfo(false);
    const QString base = QString::fromLocal8Bit(path).replace(".png", "");
    QPoint at = view.imageToWidget(QPointF(corners.back().x, corners.back().y)).toPoint();
    for (int i = 0; i < 7; ++i) wheel(view, at, 120);
    view.grab().toImage().save(base + "_corner.png");
    view.fitToWindow();
    at = view.imageToWidget(QPointF(stripe[100].x, stripe[100].y)).toPoint();
    for (int i = 0; i < 9; ++i) wheel(view, at, 120);
    view.grab().toImage().save(base + "_stripe.png");
  }
}

}  // namespace
