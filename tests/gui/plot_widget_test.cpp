// PlotWidget: ticks, data-to-pixel mapping, highlighted bars, clicks, tooltips, degenerate data.
#include <gtest/gtest.h>

#include <QHelpEvent>
#include <QSignalSpy>
#include <QTest>
#include <QToolTip>
#include <cmath>
#include <limits>

#include "gui/gui_test_support.h"
#include "widgets/plot_ticks.h"
#include "widgets/plot_widget.h"

namespace stria::widgets {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void expectTicks(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(actual[i], expected[i], 1e-12) << i;
}

bool isRed(QRgb c) { return qRed(c) > 180 && qGreen(c) < 90 && qBlue(c) < 90; }

// Pixels inside `rect` (shrunk by 2 px) that differ from the background colour.
int inkInside(const QImage& image, const QRectF& rect) {
  const QRgb background = image.pixel(0, 0);
  int count = 0;
  const QRect r = rect.toAlignedRect().adjusted(2, 2, -2, -2);
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x)
      if (image.pixel(x, y) != background) ++count;
  return count;
}

// Per-view reprojection RMS with standard deviations, view 3 an outlier above the limit.
void fillBars(PlotWidget& plot) {
  plot.setTitle(QStringLiteral("Reprojection error per view"));
  plot.setXLabel(QStringLiteral("View"));
  plot.setYLabel(QStringLiteral("RMS"), QStringLiteral("px"));
  plot.addBars(QStringLiteral("RMS"),
               {QStringLiteral("view_01"), QStringLiteral("view_02"), QStringLiteral("view_03"),
                QStringLiteral("view_04"), QStringLiteral("view_05"), QStringLiteral("view_06")},
               {0.21, 0.25, 0.19, 0.92, 0.23, 0.27}, {0.05, 0.07, 0.04, 0.2, 0.06, 0.08});
  plot.addHorizontalLine(QStringLiteral("Outlier limit"), 0.6, Qt::DashLine);
  plot.setHighlighted(QStringLiteral("RMS"), {3});
}

TEST(PlotWidget, NiceTicksForKnownRanges) {
  expectTicks(niceTicks(0, 10, 5), {0, 2, 4, 6, 8, 10});
  expectTicks(niceTicks(10, 0, 5), {0, 2, 4, 6, 8, 10});  // swapped ends
  expectTicks(niceTicks(0, 1, 5), {0, 0.2, 0.4, 0.6, 0.8, 1.0});
  expectTicks(niceTicks(-3.7, 12.2, 4), {0, 5, 10});
  expectTicks(niceTicks(0.013, 0.087, 6), {0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08});
  expectTicks(niceTicks(1000, 10000, 4), {2000, 4000, 6000, 8000, 10000});
  expectTicks(niceTicks(-1, 1, 4), {-1, -0.5, 0, 0.5, 1});
  expectTicks(niceTicks(5, 5, 4), {5});
  EXPECT_TRUE(niceTicks(kNaN, 1, 5).empty());
  EXPECT_DOUBLE_EQ(niceTickStep(0, 1, 5), 0.2);
  EXPECT_DOUBLE_EQ(niceTickStep(0, 100, 3), 50);
  // The zero tick is exactly zero, not a rounding residue.
  const std::vector<double> ticks = niceTicks(-0.3, 0.3, 6);
  EXPECT_NE(std::find(ticks.begin(), ticks.end(), 0.0), ticks.end());
}

TEST(PlotWidget, TickLabelsUseTheStepsDecimals) {
  EXPECT_EQ(formatTick(0.6000000000000001, 0.2), QStringLiteral("0.6"));
  EXPECT_EQ(formatTick(15, 5), QStringLiteral("15"));
  EXPECT_EQ(formatTick(0.05, 0.01), QStringLiteral("0.05"));
  EXPECT_EQ(formatTick(-1e-17, 1), QStringLiteral("0"));  // never "-0"
  EXPECT_EQ(formatTick(-0.001, 0.5), QStringLiteral("0.0"));
  EXPECT_EQ(formatTick(1, 0.5), QStringLiteral("1.0"));
  EXPECT_EQ(formatTick(2000, 1000), QStringLiteral("2000"));
}

TEST(PlotWidget, DataToPixelMapsTheRangeOntoThePlotRect) {
  PlotWidget plot;
  plot.resize(600, 400);
  plot.setXLabel(QStringLiteral("dx"), QStringLiteral("px"));
  plot.addScatter(QStringLiteral("residuals"), {{1, 1}, {2, 3}});
  plot.setXRange(0, 10);
  plot.setYRange(-5, 5);
  const QRectF r = plot.plotRect();
  ASSERT_GT(r.width(), 300);
  ASSERT_GT(r.height(), 200);
  EXPECT_LE(r.right(), 600);
  EXPECT_LE(r.bottom(), 400);
  const auto near = [](QPointF a, QPointF b) {
    return std::abs(a.x() - b.x()) < 1e-9 && std::abs(a.y() - b.y()) < 1e-9;
  };
  EXPECT_TRUE(near(plot.dataToPixel({0, -5}), r.bottomLeft()));
  EXPECT_TRUE(near(plot.dataToPixel({10, 5}), r.topRight()));
  EXPECT_TRUE(near(plot.dataToPixel({5, 0}), r.center()));
  EXPECT_TRUE(near(plot.dataToPixel({2.5, 2.5}),
                   QPointF(r.left() + r.width() / 4, r.top() + r.height() / 4)));
  EXPECT_TRUE(near(plot.pixelToData(plot.dataToPixel({7.3, -1.2})), QPointF(7.3, -1.2)));
  EXPECT_DOUBLE_EQ(plot.xRange().x(), 0);
  EXPECT_DOUBLE_EQ(plot.yRange().y(), 5);
}

TEST(PlotWidget, ScatterMarkerIsDrawnWhereMapped) {
  PlotWidget plot;
  plot.resize(500, 350);
  const QColor green(0, 170, 0);
  plot.addScatter(QStringLiteral("p"), {{3, 7}}, 12, green);
  plot.setXRange(0, 10);
  plot.setYRange(0, 10);
  const QImage image = plot.renderToImage(plot.size());
  const QPoint at = plot.dataToPixel({3, 7}).toPoint();
  EXPECT_EQ(QColor(image.pixel(at)), green);
  const QPoint away = plot.dataToPixel({6, 2}).toPoint();
  EXPECT_NE(QColor(image.pixel(away)), green);
}

TEST(PlotWidget, AutomaticRangeHasAMarginAndBarsStartAtZero) {
  PlotWidget plot;
  plot.resize(600, 400);
  plot.addScatter(QStringLiteral("p"), {{0, 10}, {100, 20}});
  EXPECT_LT(plot.xRange().x(), 0);
  EXPECT_GT(plot.xRange().x(), -10);
  EXPECT_GT(plot.xRange().y(), 100);
  EXPECT_LT(plot.yRange().x(), 10);
  EXPECT_GT(plot.yRange().y(), 20);

  PlotWidget bars;
  bars.resize(600, 400);
  bars.addBars(QStringLiteral("b"), {QStringLiteral("a"), QStringLiteral("b")}, {2, 4}, {0, 1});
  EXPECT_DOUBLE_EQ(bars.yRange().x(), 0);
  EXPECT_GT(bars.yRange().y(), 5);  // includes the error bar
  EXPECT_DOUBLE_EQ(bars.xRange().x(), -0.5);
  EXPECT_DOUBLE_EQ(bars.xRange().y(), 1.5);
}

TEST(PlotWidget, HighlightedBarIsDrawnRed) {
  PlotWidget plot;
  plot.resize(640, 400);
  fillBars(plot);
  const QImage image = plot.renderToImage(plot.size());
  // Inside the highlighted bar (view_04, 0.92), away from its error bar in the middle.
  const QPoint outlier = plot.dataToPixel({3.2, 0.3}).toPoint();
  EXPECT_TRUE(isRed(image.pixel(outlier))) << QColor(image.pixel(outlier)).name().toStdString();
  const QPoint normal = plot.dataToPixel({1.2, 0.1}).toPoint();
  EXPECT_FALSE(isRed(image.pixel(normal))) << QColor(image.pixel(normal)).name().toStdString();
  EXPECT_GT(qBlue(image.pixel(normal)), qRed(image.pixel(normal)));
  // Without the highlight, the same bar is the series colour.
  plot.setHighlighted(QStringLiteral("RMS"), {});
  const QImage plain = plot.renderToImage(plot.size());
  EXPECT_FALSE(isRed(plain.pixel(outlier)));
}

TEST(PlotWidget, ClickOnABarEmitsItsIndex) {
  PlotWidget plot;
  plot.resize(640, 400);
  fillBars(plot);
  plot.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot));
  QSignalSpy spy(&plot, &PlotWidget::itemClicked);
  QTest::mouseClick(&plot, Qt::LeftButton, {}, plot.dataToPixel({4, 0.1}).toPoint());
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.at(0).at(0).toString(), QStringLiteral("RMS"));
  EXPECT_EQ(spy.at(0).at(1).toInt(), 4);
  QTest::mouseClick(&plot, Qt::LeftButton, {}, plot.dataToPixel({1, 0.5}).toPoint());  // above
  EXPECT_EQ(spy.count(), 1);
  const auto hit = plot.itemAt(plot.dataToPixel({3, 0.5}));
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->index, 3);
}

TEST(PlotWidget, ClickOnAPointEmitsItsIndex) {
  PlotWidget plot;
  plot.resize(500, 400);
  plot.addScatter(QStringLiteral("residuals"), {{0, 0}, {1, 1}, {2, -1}}, 6);
  plot.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot));
  QSignalSpy spy(&plot, &PlotWidget::itemClicked);
  QTest::mouseClick(&plot, Qt::LeftButton, {},
                    (plot.dataToPixel({2, -1}) + QPointF(2, 1)).toPoint());
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.at(0).at(1).toInt(), 2);
}

TEST(PlotWidget, HoverOverABarShowsItsValueInAToolTip) {
  PlotWidget plot;
  plot.resize(640, 400);
  fillBars(plot);
  plot.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot));
  const QPoint pos = plot.dataToPixel({3, 0.4}).toPoint();
  QHelpEvent help(QEvent::ToolTip, pos, plot.mapToGlobal(pos));
  QCoreApplication::sendEvent(&plot, &help);
  ASSERT_TRUE(test::waitUntil([] { return QToolTip::isVisible(); }, 3000));
  EXPECT_TRUE(QToolTip::text().contains(QStringLiteral("view_04")))
      << QToolTip::text().toStdString();
  EXPECT_TRUE(QToolTip::text().contains(QStringLiteral("0.92 ± 0.2 px")))
      << QToolTip::text().toStdString();
  QToolTip::hideText();
}

TEST(PlotWidget, EmptyPlotDrawsAxesAndNoDataText) {
  PlotWidget plot;
  plot.resize(400, 300);
  const QImage empty = plot.renderToImage(plot.size());
  ASSERT_EQ(empty.size(), QSize(400, 300));
  EXPECT_GT(test::nonBackgroundPixels(empty), 500);
  EXPECT_GT(inkInside(empty, plot.plotRect()), 0);  // the "No data" text
  EXPECT_FALSE(plot.itemAt(plot.plotRect().center()).has_value());
  // Series without any finite value are the same as no data, and still draw.
  plot.addBars(QStringLiteral("b"), {}, {});
  plot.addScatter(QStringLiteral("s"), {{kNaN, 1}, {2, kNaN}});
  const QImage nan_only = plot.renderToImage(plot.size());
  EXPECT_GT(test::nonBackgroundPixels(nan_only), 500);
  EXPECT_TRUE(std::isfinite(plot.xRange().x()) && std::isfinite(plot.yRange().y()));
}

TEST(PlotWidget, NanValuesAreSkipped) {
  PlotWidget plot;
  plot.resize(500, 350);
  plot.addBars(QStringLiteral("b"), {QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")},
               {1.0, kNaN, 3.0}, {kNaN, 0.5, 0.2});
  plot.addLine(QStringLiteral("l"), {{0, 1}, {1, kNaN}, {2, 2}, {kNaN, 0}}, true);
  plot.addScatter(QStringLiteral("s"), {{0.5, kNaN}, {1.5, 2.5}});
  EXPECT_TRUE(std::isfinite(plot.yRange().x()) && std::isfinite(plot.yRange().y()));
  EXPECT_GT(plot.yRange().y(), 3.2);
  EXPECT_LT(plot.yRange().y(), 4);
  const QImage image = plot.renderToImage(plot.size());
  EXPECT_GT(inkInside(image, plot.plotRect()), 200);
  EXPECT_FALSE(plot.itemAt(plot.dataToPixel({1, 0.2})).has_value());  // the NaN bar
}

TEST(PlotWidget, SinglePointAndEqualValuesGetARange) {
  PlotWidget point;
  point.resize(400, 300);
  point.addScatter(QStringLiteral("p"), {{2.0, 5.0}}, 8, QColor(0, 0, 200));
  EXPECT_LT(point.xRange().x(), 2.0);
  EXPECT_GT(point.xRange().y(), 2.0);
  EXPECT_LT(point.yRange().x(), 5.0);
  EXPECT_GT(point.yRange().y(), 5.0);
  const QImage image = point.renderToImage(point.size());
  EXPECT_EQ(QColor(image.pixel(point.dataToPixel({2.0, 5.0}).toPoint())), QColor(0, 0, 200));

  PlotWidget zero;
  zero.resize(400, 300);
  zero.addLine(QStringLiteral("l"), {{0, 0}, {1, 0}, {2, 0}});
  EXPECT_LT(zero.yRange().x(), 0);
  EXPECT_GT(zero.yRange().y(), 0);
  EXPECT_GT(test::nonBackgroundPixels(zero.renderToImage(zero.size())), 500);

  PlotWidget bars;
  bars.resize(400, 300);
  bars.addBars(QStringLiteral("b"), {QStringLiteral("x")}, {0.0});
  EXPECT_DOUBLE_EQ(bars.yRange().x(), 0);
  EXPECT_GT(bars.yRange().y(), 0);
  EXPECT_GT(test::nonBackgroundPixels(bars.renderToImage(bars.size())), 500);
}

TEST(PlotWidget, EqualAspectUsesTheSameScaleOnBothAxes) {
  PlotWidget plot;
  plot.resize(700, 300);
  plot.addScatter(QStringLiteral("r"), {{-1, -0.2}, {1, 0.2}, {0.5, 0.1}});
  plot.setEqualAspect(true);
  const QPointF o = plot.dataToPixel({0, 0});
  const double sx = plot.dataToPixel({1, 0}).x() - o.x();
  const double sy = o.y() - plot.dataToPixel({0, 1}).y();
  EXPECT_NEAR(sx, sy, 1e-6);
  EXPECT_LE(plot.xRange().x(), -1);
  EXPECT_GE(plot.xRange().y(), 1);
  plot.setEqualAspect(false);
  const QPointF o2 = plot.dataToPixel({0, 0});
  EXPECT_GT(o2.y() - plot.dataToPixel({0, 1}).y(), 1.5 * (plot.dataToPixel({1, 0}).x() - o2.x()));
}

TEST(PlotWidget, SavesExamplePlots) {
  PlotWidget bars;
  fillBars(bars);
  ASSERT_TRUE(bars.savePng(QStringLiteral("/tmp/plot_bars.png")));
  EXPECT_EQ(QImage(QStringLiteral("/tmp/plot_bars.png")).size(), QSize(800, 500));

  PlotWidget scatter;
  scatter.setTitle(QStringLiteral("Reprojection residuals"));
  scatter.setXLabel(QStringLiteral("dx"), QStringLiteral("px"));
  scatter.setYLabel(QStringLiteral("dy"), QStringLiteral("px"));
  std::vector<QPointF> residuals;
  for (int i = 0; i < 300; ++i)
    residuals.emplace_back(0.3 * std::sin(i * 1.7) * std::cos(i * 0.31),
                           0.2 * std::cos(i * 2.3) * std::sin(i * 0.17));
  residuals.emplace_back(1.1, -0.7);
  residuals.emplace_back(kNaN, 0.1);
  scatter.addScatter(QStringLiteral("Residuals"), residuals, 4);
  scatter.setHighlighted(QStringLiteral("Residuals"), {300});
  scatter.setEqualAspect(true);
  ASSERT_TRUE(scatter.savePng(QStringLiteral("/tmp/plot_scatter.png"), QSize(700, 600)));

  PlotWidget line;
  line.setTitle(QStringLiteral("Galvo angle"));
  line.setXLabel(QStringLiteral("U"), QStringLiteral("V"));
  line.setYLabel(QStringLiteral("phi"), QStringLiteral("deg"));
  std::vector<QPointF> measured, fitted;
  for (int i = 0; i <= 10; ++i) {
    const double u = -5 + i;
    measured.emplace_back(u, 2.5 * u + 0.01 * u * u + 0.04 * std::sin(7 * u));
  }
  for (int i = 0; i <= 100; ++i) {
    const double u = -5 + 0.1 * i;
    fitted.emplace_back(u, 2.5 * u + 0.01 * u * u);
  }
  line.addLine(QStringLiteral("Fit phi(U)"), fitted);
  line.addScatter(QStringLiteral("Measured"), measured, 7);
  ASSERT_TRUE(line.savePng(QStringLiteral("/tmp/plot_line.png")));

  PlotWidget crowded;
  crowded.setTitle(QStringLiteral("Hand-eye residual per pose"));
  crowded.setXLabel(QStringLiteral("Pose"));
  crowded.setYLabel(QStringLiteral("Residual"), QStringLiteral("mm"));
  std::vector<QString> poses;
  std::vector<double> values;
  for (int i = 0; i < 40; ++i) {
    poses.push_back(QStringLiteral("pose_%1").arg(i + 1, 3, 10, QLatin1Char('0')));
    values.push_back(0.3 + 0.2 * std::abs(std::sin(i * 0.9)));
  }
  crowded.addBars(QStringLiteral("Residual"), poses, values);
  crowded.addBars(QStringLiteral("Rotation"), poses, std::vector<double>(40, 0.2));
  crowded.setHighlighted(QStringLiteral("Residual"), {7, 21});
  ASSERT_TRUE(crowded.savePng(QStringLiteral("/tmp/plot_crowded.png")));

  PlotWidget rotated;  // labels too wide for their slots: drawn at 45 degrees
  rotated.setTitle(QStringLiteral("Plane residual per voltage"));
  rotated.setYLabel(QStringLiteral("Residual"), QStringLiteral("mm"));
  std::vector<QString> voltages;
  std::vector<double> residual, spread;
  for (int i = 0; i < 14; ++i) {
    voltages.push_back(QStringLiteral("Voltage U = %1 V").arg(-3.25 + 0.5 * i, 0, 'f', 2));
    residual.push_back(0.012 + 0.004 * std::cos(i));
    spread.push_back(0.002 + 0.001 * std::abs(std::sin(i)));
  }
  residual[5] = kNaN;
  rotated.addBars(QStringLiteral("RMS"), voltages, residual, spread);
  ASSERT_TRUE(rotated.savePng(QStringLiteral("/tmp/plot_rotated.png"), QSize(560, 380)));

  PlotWidget empty;
  empty.setTitle(QStringLiteral("Plane residual per voltage"));
  empty.setXLabel(QStringLiteral("U"), QStringLiteral("V"));
  empty.setYLabel(QStringLiteral("Residual"), QStringLiteral("mm"));
  ASSERT_TRUE(empty.savePng(QStringLiteral("/tmp/plot_empty.png"), QSize(500, 320)));
}

}  // namespace
}  // namespace stria::widgets
