#pragma once
// PlotWidget: a small 2D plot drawn with plain QPainter (no Qt Charts). Bars per category with
// optional error bars, scatter markers, polylines and horizontal reference lines, with a title,
// axis labels with units, 1-2-5 ticks and grid, a legend, highlighted (outlier) items, hover
// tooltips, click signals and PNG export.
//
// Coordinates: with bar series the x axis is categorical: category i (in order of first
// appearance over all bar series) is centred at x = i, and lines or points added to the same plot
// use that index space. Non-finite values are skipped (a polyline is broken at them).
#include <QColor>
#include <QHash>
#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QSet>
#include <QString>
#include <QWidget>
#include <optional>
#include <vector>

#include "widgets/plot_ticks.h"

namespace stria::widgets {

class PlotWidget : public QWidget {
  Q_OBJECT

 public:
  // The item under a widget position: the series (by name and by position in the add order) and
  // the index in the vectors that series was added with.
  struct Hit {
    QString series;
    int series_index = -1;
    int index = -1;
  };

  explicit PlotWidget(QWidget* parent = nullptr);

  void setTitle(const QString& title);
  // Axis labels; a non-empty unit is shown as "label [unit]" and in the tooltips.
  void setXLabel(const QString& label, const QString& unit = {});
  void setYLabel(const QString& label, const QString& unit = {});
  QString title() const { return title_; }

  // Series. An invalid colour picks the next one of a fixed palette (which contains no red: red
  // marks highlighted items). `errors`, when given, are the ± half-lengths of error bars.
  void addBars(const QString& name, std::vector<QString> categories, std::vector<double> values,
               std::vector<double> errors = {}, const QColor& color = {});
  void addScatter(const QString& name, std::vector<QPointF> points, double marker_px = 4,
                  const QColor& color = {});
  void addLine(const QString& name, std::vector<QPointF> points, bool markers = false,
               const QColor& color = {});
  void addHorizontalLine(const QString& name, double y, Qt::PenStyle style = Qt::DashLine,
                         const QColor& color = {});
  // Draws the bars / points `indices` of the series called `name` in the warning colour (red);
  // replaces that series' previous highlight. May be called before the series is added.
  void setHighlighted(const QString& name, std::vector<int> indices);
  // Legend text of the highlight entry (shown while anything is highlighted); default "Outlier".
  void setHighlightLabel(const QString& label);
  // Removes all series and highlights; title, labels, ranges and aspect settings stay.
  void clear();
  int seriesCount() const { return static_cast<int>(series_.size()); }

  // Fixed axis ranges instead of the automatic ones (data bounds plus a small margin).
  void setXRange(double lo, double hi);
  void setYRange(double lo, double hi);
  // Same pixels per unit on both axes (numeric x axes only): the ranges are widened to fit.
  void setEqualAspect(bool equal);

  // Mapping between data and widget pixel coordinates for the widget's current size.
  QPointF dataToPixel(QPointF data) const;
  QPointF pixelToData(QPointF pixel) const;
  // The data area in widget pixels and the ranges shown, for the current size.
  QRectF plotRect() const;
  QPointF xRange() const;  // (lo, hi)
  QPointF yRange() const;  // (lo, hi)

  // The bar or point under `pos` (widget pixels), if any.
  std::optional<Hit> itemAt(QPointF pos) const;

  // Paints the plot into an image of `size` (logical pixels, same fonts as on screen).
  QImage renderToImage(QSize size) const;
  // Saves renderToImage() as PNG: at `size`, or at the widget size (800 x 500 when the widget is
  // hidden or smaller than 400 x 250).
  bool savePng(const QString& path, QSize size = {}) const;

  QSize sizeHint() const override { return {520, 340}; }
  QSize minimumSizeHint() const override { return {240, 160}; }

 signals:
  // A left click on a bar or point: its series name and index.
  void itemClicked(const QString& series, int index);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;
  bool event(QEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  enum class Kind { Bars, Scatter, Line, HorizontalLine };
  struct Series {
    Kind kind = Kind::Scatter;
    QString name;
    QColor color;
    std::vector<double> values, errors;  // bars
    std::vector<int> category_of;        // bars: category index of each value
    int bar_group = 0;                   // bars: position among the bar series
    std::vector<QPointF> points;         // scatter, line
    double marker_px = 4;
    bool markers = false;
    double y = 0;  // horizontal line
    Qt::PenStyle style = Qt::DashLine;
  };
  struct LegendEntry {
    int series = -1;  // -1: the highlight entry
    QRectF rect;
  };
  struct Layout {
    QSizeF size;
    QRectF plot, title;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    std::vector<double> x_ticks, y_ticks;
    double x_step = 0, y_step = 0;
    bool categorical = false;
    int label_angle = 0;  // category labels: 0, 45 or 90 degrees
    int label_every = 1;  // category labels: every n-th one
    double label_max_px = 0;
    double y_labels_px = 0;  // widest y tick label
    std::vector<LegendEntry> legend;
    bool has_data = false;
    double px(double x) const { return plot.left() + (x - x0) / (x1 - x0) * plot.width(); }
    double py(double y) const { return plot.bottom() - (y - y0) / (y1 - y0) * plot.height(); }
  };
  struct Ranges {
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    bool has_data = false;
  };

  QColor nextColor(const QColor& requested);
  void changed();
  Ranges dataRanges() const;
  Layout computeLayout(QSizeF size, const QPaintDevice* device) const;
  const Layout& currentLayout() const;
  void paint(QPainter& painter, const Layout& layout) const;
  void paintAxes(QPainter& painter, const Layout& layout) const;
  void paintSeries(QPainter& painter, const Layout& layout) const;
  void paintLegend(QPainter& painter, const Layout& layout) const;
  std::optional<Hit> hitTest(const Layout& layout, QPointF pos) const;
  QString toolTipText(const Hit& hit) const;
  bool isHighlighted(const Series& series, int index) const;
  bool anyHighlighted() const;
  int barSeriesCount() const;
  double barCenter(const Series& series, int slot) const;
  double barWidth() const;
  QString axisTitle(const QString& label, const QString& unit) const;

  QString title_, x_label_, x_unit_, y_label_, y_unit_, highlight_label_;
  std::vector<Series> series_;
  std::vector<QString> categories_;
  QHash<QString, QSet<int>> highlighted_;
  std::optional<QPointF> x_range_, y_range_;
  bool equal_aspect_ = false;
  int next_color_ = 0;
  mutable std::optional<Layout> layout_;
  std::optional<Hit> pressed_;
};

}  // namespace stria::widgets
