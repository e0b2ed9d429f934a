#include "widgets/plot_widget.h"

#include <QEvent>
#include <QFontMetricsF>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace stria::widgets {

namespace {

constexpr double kPad = 8.0;              // outer padding, px
constexpr double kTickLength = 4.0;       // tick marks, px
constexpr double kTickGap = 3.0;          // tick mark to tick label, px
constexpr double kBarGroup = 0.75;        // share of a category slot taken by its bars
constexpr double kMaxCategoryPx = 150.0;  // rotated category labels are elided beyond this
constexpr double kSwatchPx = 22.0;        // legend symbol width, px

const QColor kHighlight(214, 39, 40);

// A colour-blind friendly palette without red (red marks highlighted items).
const std::array<QColor, 9> kPalette = {
    QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),
    QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194),
    QColor(127, 127, 127), QColor(188, 189, 34), QColor(23, 190, 207)};

bool finite(double v) { return std::isfinite(v); }
bool finite(QPointF p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// `a` blended over `b`: t = 1 gives a, t = 0 gives b.
QColor mix(const QColor& a, const QColor& b, double t) {
  return QColor::fromRgbF(a.redF() * t + b.redF() * (1 - t), a.greenF() * t + b.greenF() * (1 - t),
                          a.blueF() * t + b.blueF() * (1 - t));
}

// Widens [lo, hi] by a margin; a zero span is opened up; a pinned end (the bar baseline) stays.
void addMargin(double& lo, double& hi, bool pin_lo, bool pin_hi) {
  if (!(lo <= hi)) {
    lo = 0.0;
    hi = 1.0;
    return;
  }
  const double span = hi - lo;
  if (span <= 0.0) {
    const double d = lo != 0.0 ? std::abs(lo) * 0.1 : 1.0;
    if (!pin_lo) lo -= d;
    if (!pin_hi) hi += d;
    if (pin_lo && pin_hi) hi += d;
    return;
  }
  const double margin = 0.05 * span;
  if (!pin_lo) lo -= margin;
  if (!pin_hi) hi += margin;
}

QString number(double v) { return QString::number(v, 'g', 5); }

// Pixel coordinates far outside the plot are not handed to QPainter (they are clipped anyway).
bool drawable(QPointF p) { return std::abs(p.x()) < 1e6 && std::abs(p.y()) < 1e6; }

}  // namespace

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent), highlight_label_(tr("Outlier")) {
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void PlotWidget::setTitle(const QString& title) {
  title_ = title;
  changed();
}

void PlotWidget::setXLabel(const QString& label, const QString& unit) {
  x_label_ = label;
  x_unit_ = unit;
  changed();
}

void PlotWidget::setYLabel(const QString& label, const QString& unit) {
  y_label_ = label;
  y_unit_ = unit;
  changed();
}

QColor PlotWidget::nextColor(const QColor& requested) {
  if (requested.isValid()) return requested;
  return kPalette[static_cast<size_t>(next_color_++) % kPalette.size()];
}

void PlotWidget::addBars(const QString& name, std::vector<QString> categories,
                         std::vector<double> values, std::vector<double> errors,
                         const QColor& color) {
  Series s;
  s.kind = Kind::Bars;
  s.name = name;
  s.color = nextColor(color);
  s.bar_group = barSeriesCount();
  const size_t n = values.size();
  errors.resize(n, std::numeric_limits<double>::quiet_NaN());
  s.category_of.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const QString category = i < categories.size() ? categories[i] : QString::number(i + 1);
    const auto it = std::find(categories_.begin(), categories_.end(), category);
    if (it == categories_.end()) {
      s.category_of.push_back(static_cast<int>(categories_.size()));
      categories_.push_back(category);
    } else {
      s.category_of.push_back(static_cast<int>(it - categories_.begin()));
    }
  }
  s.values = std::move(values);
  s.errors = std::move(errors);
  series_.push_back(std::move(s));
  changed();
}

void PlotWidget::addScatter(const QString& name, std::vector<QPointF> points, double marker_px,
                            const QColor& color) {
  Series s;
  s.kind = Kind::Scatter;
  s.name = name;
  s.color = nextColor(color);
  s.points = std::move(points);
  s.marker_px = finite(marker_px) ? std::clamp(marker_px, 1.0, 40.0) : 4.0;
  series_.push_back(std::move(s));
  changed();
}

void PlotWidget::addLine(const QString& name, std::vector<QPointF> points, bool markers,
                         const QColor& color) {
  Series s;
  s.kind = Kind::Line;
  s.name = name;
  s.color = nextColor(color);
  s.points = std::move(points);
  s.markers = markers;
  series_.push_back(std::move(s));
  changed();
}

void PlotWidget::addHorizontalLine(const QString& name, double y, Qt::PenStyle style,
                                   const QColor& color) {
  Series s;
  s.kind = Kind::HorizontalLine;
  s.name = name;
  s.color = nextColor(color);
  s.y = y;
  s.style = style == Qt::NoPen ? Qt::DashLine : style;
  series_.push_back(std::move(s));
  changed();
}

void PlotWidget::setHighlighted(const QString& name, std::vector<int> indices) {
  if (indices.empty()) {
    highlighted_.remove(name);
  } else {
    QSet<int> set;
    for (int i : indices) set.insert(i);
    highlighted_.insert(name, set);
  }
  changed();
}

void PlotWidget::setHighlightLabel(const QString& label) {
  highlight_label_ = label;
  changed();
}

void PlotWidget::clear() {
  series_.clear();
  categories_.clear();
  highlighted_.clear();
  next_color_ = 0;
  pressed_.reset();
  changed();
}

void PlotWidget::setXRange(double lo, double hi) {
  if (!finite(lo) || !finite(hi)) return;
  if (lo > hi) std::swap(lo, hi);
  if (lo == hi) addMargin(lo, hi, false, false);
  x_range_ = QPointF(lo, hi);
  changed();
}

void PlotWidget::setYRange(double lo, double hi) {
  if (!finite(lo) || !finite(hi)) return;
  if (lo > hi) std::swap(lo, hi);
  if (lo == hi) addMargin(lo, hi, false, false);
  y_range_ = QPointF(lo, hi);
  changed();
}

void PlotWidget::setEqualAspect(bool equal) {
  equal_aspect_ = equal;
  changed();
}

void PlotWidget::changed() {
  layout_.reset();
  update();
}

int PlotWidget::barSeriesCount() const {
  return static_cast<int>(std::count_if(series_.begin(), series_.end(),
                                        [](const Series& s) { return s.kind == Kind::Bars; }));
}

double PlotWidget::barWidth() const {
  const int n = std::max(1, barSeriesCount());
  return kBarGroup / n * (n > 1 ? 0.9 : 1.0);
}

double PlotWidget::barCenter(const Series& series, int slot) const {
  const int n = std::max(1, barSeriesCount());
  const double w = kBarGroup / n;
  return slot - kBarGroup / 2 + (series.bar_group + 0.5) * w;
}

bool PlotWidget::isHighlighted(const Series& series, int index) const {
  const auto it = highlighted_.constFind(series.name);
  return it != highlighted_.constEnd() && it->contains(index);
}

bool PlotWidget::anyHighlighted() const {
  for (const Series& s : series_)
    if (s.kind != Kind::HorizontalLine && !highlighted_.value(s.name).isEmpty()) return true;
  return false;
}

QString PlotWidget::axisTitle(const QString& label, const QString& unit) const {
  if (unit.isEmpty()) return label;
  if (label.isEmpty()) return tr("[%1]").arg(unit);
  return tr("%1 [%2]").arg(label, unit);
}

PlotWidget::Ranges PlotWidget::dataRanges() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double xlo = inf, xhi = -inf, ylo = inf, yhi = -inf;
  bool bars = false;
  Ranges r;
  auto addY = [&](double y) {
    ylo = std::min(ylo, y);
    yhi = std::max(yhi, y);
  };
  for (const Series& s : series_) {
    switch (s.kind) {
      case Kind::Bars:
        bars = true;
        for (size_t i = 0; i < s.values.size(); ++i) {
          const double v = s.values[i];
          if (!finite(v)) continue;
          r.has_data = true;
          addY(v);
          const double e = s.errors[i];
          if (finite(e)) {
            addY(v - std::abs(e));
            addY(v + std::abs(e));
          }
        }
        break;
      case Kind::Scatter:
      case Kind::Line:
        for (const QPointF& p : s.points) {
          if (!finite(p)) continue;
          r.has_data = true;
          xlo = std::min(xlo, p.x());
          xhi = std::max(xhi, p.x());
          addY(p.y());
        }
        break;
      case Kind::HorizontalLine:
        if (finite(s.y)) addY(s.y);
        break;
    }
  }
  if (!categories_.empty()) {  // the category axis needs no margin beyond its half slots
    const bool points = xlo <= xhi;
    xlo = std::min(points ? xlo - 0.5 : 0.0, -0.5);
    xhi = std::max(points ? xhi + 0.5 : 0.0, categories_.size() - 0.5);
  } else {
    addMargin(xlo, xhi, false, false);
  }
  bool pin_lo = false, pin_hi = false;
  if (bars) {
    addY(0.0);
    pin_lo = ylo == 0.0;
    pin_hi = yhi == 0.0;
  }
  addMargin(ylo, yhi, pin_lo, pin_hi);
  r.x0 = xlo;
  r.x1 = xhi;
  r.y0 = ylo;
  r.y1 = yhi;
  if (x_range_) {
    r.x0 = x_range_->x();
    r.x1 = x_range_->y();
  }
  if (y_range_) {
    r.y0 = y_range_->x();
    r.y1 = y_range_->y();
  }
  return r;
}

PlotWidget::Layout PlotWidget::computeLayout(QSizeF size, const QPaintDevice* device) const {
  Layout L;
  L.size = size;
  const double W = size.width(), H = size.height();
  const QFontMetricsF fm(font(), device);
  QFont title_font = font();
  title_font.setBold(true);
  if (title_font.pointSizeF() > 0)
    title_font.setPointSizeF(title_font.pointSizeF() * 1.15);
  else
    title_font.setPixelSize(qRound(title_font.pixelSize() * 1.15));
  const QFontMetricsF tfm(title_font, device);
  const double line_h = fm.height();

  double top = kPad;
  if (!title_.isEmpty()) {
    L.title = QRectF(kPad, top, std::max(0.0, W - 2 * kPad), tfm.height());
    top += tfm.height() + 4;
  }

  // Legend: rows of entries under the title, centred, wrapped to the width.
  {
    std::vector<int> entries;
    for (int i = 0; i < static_cast<int>(series_.size()); ++i)
      if (!series_[static_cast<size_t>(i)].name.isEmpty()) entries.push_back(i);
    if (anyHighlighted()) entries.push_back(-1);
    const double gap = 16, row_h = line_h + 2, avail = std::max(50.0, W - 2 * kPad);
    std::vector<std::vector<std::pair<int, double>>> rows(1);
    double row_w = 0;
    for (int e : entries) {
      const QString text = e < 0 ? highlight_label_ : series_[static_cast<size_t>(e)].name;
      const double w = kSwatchPx + 5 + std::min(220.0, fm.horizontalAdvance(text));
      if (!rows.back().empty() && row_w + gap + w > avail) {
        rows.emplace_back();
        row_w = 0;
      }
      row_w += (rows.back().empty() ? 0 : gap) + w;
      rows.back().push_back({e, w});
    }
    if (!entries.empty()) {
      for (const auto& row : rows) {
        double total = 0;
        for (const auto& item : row) total += item.second;
        total += gap * (row.size() - 1);
        double x = std::max(kPad, (W - total) / 2);
        for (const auto& item : row) {
          L.legend.push_back({item.first, QRectF(x, top, item.second, line_h)});
          x += item.second + gap;
        }
        top += row_h;
      }
      top += 4;
    }
  }

  const Ranges data = dataRanges();
  L.has_data = data.has_data;
  L.categorical = !categories_.empty();
  const double x_title_h = axisTitle(x_label_, x_unit_).isEmpty() ? 0.0 : line_h + 4;
  const double y_title_w = axisTitle(y_label_, y_unit_).isEmpty() ? 0.0 : line_h + 4;

  double left = kPad + 30, right = kPad + 6, bottom = kPad + line_h + kTickLength + kTickGap;
  auto rangesFor = [&](const QRectF& plot) {
    L.x0 = data.x0;
    L.x1 = data.x1;
    L.y0 = data.y0;
    L.y1 = data.y1;
    if (equal_aspect_ && !L.categorical) {
      const double sx = plot.width() / (L.x1 - L.x0), sy = plot.height() / (L.y1 - L.y0);
      const double s = std::min(sx, sy);
      const double cx = (L.x0 + L.x1) / 2, cy = (L.y0 + L.y1) / 2;
      const double hw = plot.width() / s / 2, hh = plot.height() / s / 2;
      L.x0 = cx - hw;
      L.x1 = cx + hw;
      L.y0 = cy - hh;
      L.y1 = cy + hh;
    }
  };
  auto yTicks = [&](const QRectF& plot) {
    const int target = std::clamp(static_cast<int>(std::lround(plot.height() / 50)), 2, 10);
    L.y_ticks = niceTicks(L.y0, L.y1, target);
    L.y_step = niceTickStep(L.y0, L.y1, target);
    double widest = 0;
    for (double t : L.y_ticks)
      widest = std::max(widest, fm.horizontalAdvance(formatTick(t, L.y_step)));
    L.y_labels_px = widest;
    return widest;
  };
  auto xTicks = [&](const QRectF& plot) {
    if (L.categorical) {
      L.x_ticks.clear();
      for (size_t i = 0; i < categories_.size(); ++i)
        if (static_cast<double>(i) >= L.x0 && static_cast<double>(i) <= L.x1)
          L.x_ticks.push_back(static_cast<double>(i));
      const double slot = plot.width() / (L.x1 - L.x0);
      double widest = 0;
      for (const QString& c : categories_) widest = std::max(widest, fm.horizontalAdvance(c));
      L.label_every = 1;
      if (widest + 6 <= slot) {
        L.label_angle = 0;
        L.label_max_px = slot;
        return line_h;
      }
      L.label_max_px = std::min(widest, kMaxCategoryPx);
      if (slot >= line_h * 1.3) {
        L.label_angle = 45;
        return (L.label_max_px + line_h) * 0.7071;
      }
      L.label_angle = 90;
      L.label_every = std::max(1, static_cast<int>(std::ceil(line_h * 1.2 / slot)));
      return L.label_max_px;
    }
    int target = std::clamp(static_cast<int>(std::lround(plot.width() / 90)), 2, 10);
    for (int attempt = 0; attempt < 3; ++attempt) {
      L.x_ticks = niceTicks(L.x0, L.x1, target);
      L.x_step = niceTickStep(L.x0, L.x1, target);
      double widest = 0;
      for (double t : L.x_ticks)
        widest = std::max(widest, fm.horizontalAdvance(formatTick(t, L.x_step)));
      const double spacing = L.x_step / (L.x1 - L.x0) * plot.width();
      right = kPad + std::max(6.0, widest / 2);
      if (widest + 14 <= spacing || target <= 1) break;
      target = std::max(1, static_cast<int>(plot.width() / (widest + 14)));
    }
    return line_h;
  };
  auto plotRectNow = [&] {
    return QRectF(left, top, std::max(20.0, W - left - right), std::max(20.0, H - top - bottom));
  };
  double min_left = 0;  // room for the first slanted category label
  for (int pass = 0; pass < 3; ++pass) {
    QRectF plot = plotRectNow();
    rangesFor(plot);
    const double widest_y = yTicks(plot);
    left = std::max(min_left, kPad + y_title_w + widest_y + kTickLength + kTickGap);
    plot = plotRectNow();
    const double label_h = xTicks(plot);
    bottom = kPad + x_title_h + label_h + kTickLength + kTickGap + 2;
    if (L.categorical && L.label_angle == 45) {
      const double first = std::min(fm.horizontalAdvance(categories_.front()), L.label_max_px);
      const double offset = (0.0 - L.x0) / (L.x1 - L.x0) * plot.width();
      min_left = std::max(min_left, kPad + (first + line_h) * 0.7071 - offset);
    }
  }
  L.plot = plotRectNow();
  rangesFor(L.plot);
  yTicks(L.plot);
  xTicks(L.plot);
  return L;
}

const PlotWidget::Layout& PlotWidget::currentLayout() const {
  if (!layout_ || layout_->size != QSizeF(size())) layout_ = computeLayout(QSizeF(size()), this);
  return *layout_;
}

QPointF PlotWidget::dataToPixel(QPointF data) const {
  const Layout& L = currentLayout();
  return {L.px(data.x()), L.py(data.y())};
}

QPointF PlotWidget::pixelToData(QPointF pixel) const {
  const Layout& L = currentLayout();
  return {L.x0 + (pixel.x() - L.plot.left()) / L.plot.width() * (L.x1 - L.x0),
          L.y0 + (L.plot.bottom() - pixel.y()) / L.plot.height() * (L.y1 - L.y0)};
}

QRectF PlotWidget::plotRect() const { return currentLayout().plot; }
QPointF PlotWidget::xRange() const { return {currentLayout().x0, currentLayout().x1}; }
QPointF PlotWidget::yRange() const { return {currentLayout().y0, currentLayout().y1}; }

void PlotWidget::paint(QPainter& painter, const Layout& L) const {
  const QColor base = palette().color(QPalette::Base);
  const QColor text = palette().color(QPalette::Text);
  painter.fillRect(QRectF(QPointF(0, 0), L.size), base);
  painter.setFont(font());
  paintAxes(painter, L);
  painter.save();
  painter.setClipRect(L.plot.adjusted(-0.5, -0.5, 0.5, 0.5));
  paintSeries(painter, L);
  painter.restore();
  // The frame on top of the data.
  painter.setRenderHint(QPainter::Antialiasing, false);
  painter.setPen(QPen(mix(text, base, 0.45), 1));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(L.plot);
  paintLegend(painter, L);
  if (!L.has_data) {
    QFont big = font();
    if (big.pointSizeF() > 0) big.setPointSizeF(big.pointSizeF() * 1.3);
    painter.setFont(big);
    painter.setPen(mix(text, base, 0.5));
    painter.drawText(L.plot, Qt::AlignCenter, tr("No data"));
    painter.setFont(font());
  }
}

void PlotWidget::paintAxes(QPainter& painter, const Layout& L) const {
  const QColor base = palette().color(QPalette::Base);
  const QColor text = palette().color(QPalette::Text);
  const QFontMetricsF fm(font(), painter.device());
  const QRectF& plot = L.plot;
  const double line_h = fm.height();

  // Grid and zero line.
  painter.setRenderHint(QPainter::Antialiasing, false);
  painter.setPen(QPen(mix(text, base, 0.12), 1));
  for (double t : L.y_ticks) {
    const double y = std::round(L.py(t));
    painter.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
  }
  if (!L.categorical)
    for (double t : L.x_ticks) {
      const double x = std::round(L.px(t));
      painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    }
  painter.setPen(QPen(mix(text, base, 0.4), 1));
  if (L.y0 < 0 && L.y1 > 0) {
    const double y = std::round(L.py(0));
    painter.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
  }
  if (!L.categorical && L.x0 < 0 && L.x1 > 0 && equal_aspect_) {
    const double x = std::round(L.px(0));
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
  }

  // Ticks and tick labels.
  const QColor tick_colour = mix(text, base, 0.45);
  const QColor label_colour = mix(text, base, 0.85);
  for (double t : L.y_ticks) {
    const double y = std::round(L.py(t));
    painter.setPen(tick_colour);
    painter.drawLine(QPointF(plot.left() - kTickLength, y), QPointF(plot.left(), y));
    painter.setPen(label_colour);
    painter.drawText(QRectF(0, y - line_h / 2, plot.left() - kTickLength - kTickGap, line_h),
                     Qt::AlignRight | Qt::AlignVCenter, formatTick(t, L.y_step));
  }
  const double label_top = plot.bottom() + kTickLength + kTickGap;
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setRenderHint(QPainter::TextAntialiasing, true);
  for (size_t k = 0; k < L.x_ticks.size(); ++k) {
    const double t = L.x_ticks[k];
    const double x = std::round(L.px(t));
    painter.setPen(tick_colour);
    painter.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + kTickLength));
    painter.setPen(label_colour);
    if (!L.categorical) {
      painter.drawText(QRectF(x - 100, label_top, 200, line_h), Qt::AlignHCenter | Qt::AlignTop,
                       formatTick(t, L.x_step));
      continue;
    }
    const int index = static_cast<int>(t);
    if (index % L.label_every != 0) continue;
    const QString& category = categories_[static_cast<size_t>(index)];
    if (L.label_angle == 0) {
      const double slot = plot.width() / (L.x1 - L.x0);
      painter.drawText(QRectF(x - slot / 2, label_top, slot, line_h),
                       Qt::AlignHCenter | Qt::AlignTop, category);
      continue;
    }
    const QString elided = fm.elidedText(category, Qt::ElideRight, L.label_max_px);
    painter.save();
    if (L.label_angle == 45)
      painter.translate(x + line_h * 0.35, label_top + line_h * 0.1);
    else
      painter.translate(x, label_top - 1);
    painter.rotate(-L.label_angle);
    painter.drawText(QRectF(-L.label_max_px - 2, -line_h / 2, L.label_max_px, line_h),
                     Qt::AlignRight | Qt::AlignVCenter, elided);
    painter.restore();
  }

  // Axis titles and the plot title.
  painter.setPen(text);
  const QString x_title = axisTitle(x_label_, x_unit_);
  if (!x_title.isEmpty())
    painter.drawText(QRectF(plot.left(), L.size.height() - kPad - line_h, plot.width(), line_h),
                     Qt::AlignCenter, fm.elidedText(x_title, Qt::ElideRight, plot.width()));
  const QString y_title = axisTitle(y_label_, y_unit_);
  if (!y_title.isEmpty()) {
    painter.save();
    const double x = plot.left() - kTickLength - kTickGap - L.y_labels_px - 4 - line_h;
    painter.translate(std::max(kPad, x), plot.center().y());
    painter.rotate(-90);
    painter.drawText(QRectF(-plot.height() / 2, 0, plot.height(), line_h), Qt::AlignCenter,
                     fm.elidedText(y_title, Qt::ElideRight, plot.height()));
    painter.restore();
  }
  if (!title_.isEmpty()) {
    QFont title_font = font();
    title_font.setBold(true);
    if (title_font.pointSizeF() > 0)
      title_font.setPointSizeF(title_font.pointSizeF() * 1.15);
    else
      title_font.setPixelSize(qRound(title_font.pixelSize() * 1.15));
    painter.setFont(title_font);
    const QFontMetricsF tfm(title_font, painter.device());
    painter.drawText(L.title, Qt::AlignCenter,
                     tfm.elidedText(title_, Qt::ElideRight, L.title.width()));
    painter.setFont(font());
  }
}

void PlotWidget::paintSeries(QPainter& painter, const Layout& L) const {
  const QColor base = palette().color(QPalette::Base);
  const QColor text = palette().color(QPalette::Text);
  painter.setRenderHint(QPainter::Antialiasing, true);

  // Bars first, so lines and points stay visible over them.
  const double baseline = L.py(std::clamp(0.0, L.y0, L.y1));
  const double half_w = barWidth() / 2;
  for (const Series& s : series_) {
    if (s.kind != Kind::Bars) continue;
    for (size_t i = 0; i < s.values.size(); ++i) {
      const double v = s.values[i];
      if (!finite(v)) continue;
      const double cx = barCenter(s, s.category_of[i]);
      double x0 = L.px(cx - half_w), x1 = L.px(cx + half_w);
      if (x1 - x0 < 1) {
        x0 = (x0 + x1) / 2 - 0.5;
        x1 = x0 + 1;
      }
      const double top = std::clamp(L.py(v), L.plot.top() - 2, L.plot.bottom() + 2);
      const QRectF bar = QRectF(QPointF(x0, top), QPointF(x1, baseline)).normalized();
      const QColor fill = isHighlighted(s, static_cast<int>(i)) ? kHighlight : s.color;
      painter.setPen(bar.width() > 4 ? QPen(fill.darker(125), 1) : QPen(Qt::NoPen));
      painter.setBrush(fill);
      painter.drawRect(bar);
      const double e = std::abs(s.errors[i]);
      if (finite(e) && e > 0) {
        const double x = (x0 + x1) / 2;
        const double cap = std::min(bar.width() * 0.25, 7.0);
        const double ylo = std::clamp(L.py(v - e), -1e5, 1e5);
        const double yhi = std::clamp(L.py(v + e), -1e5, 1e5);
        painter.setPen(QPen(mix(text, base, 0.8), 1.3));
        painter.drawLine(QPointF(x, ylo), QPointF(x, yhi));
        painter.drawLine(QPointF(x - cap, ylo), QPointF(x + cap, ylo));
        painter.drawLine(QPointF(x - cap, yhi), QPointF(x + cap, yhi));
      }
    }
  }

  for (const Series& s : series_) {
    switch (s.kind) {
      case Kind::Bars:
        break;
      case Kind::HorizontalLine: {
        if (!finite(s.y)) break;
        const double y = L.py(s.y);
        painter.setPen(QPen(s.color, 1.6, s.style, Qt::FlatCap));
        painter.drawLine(QPointF(L.plot.left(), y), QPointF(L.plot.right(), y));
        break;
      }
      case Kind::Line: {
        painter.setPen(QPen(s.color, 2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.setBrush(Qt::NoBrush);
        QPolygonF run;
        auto flush = [&] {
          if (run.size() >= 2) painter.drawPolyline(run);
          run.clear();
        };
        for (const QPointF& p : s.points) {
          const QPointF q(L.px(p.x()), L.py(p.y()));
          if (!finite(p) || !drawable(q)) {
            flush();
            continue;
          }
          run << q;
        }
        flush();
        if (s.markers) {
          for (size_t i = 0; i < s.points.size(); ++i) {
            const QPointF& p = s.points[i];
            const QPointF q(L.px(p.x()), L.py(p.y()));
            if (!finite(p) || !drawable(q)) continue;
            const bool hi = isHighlighted(s, static_cast<int>(i));
            painter.setPen(QPen(base, 1.2));
            painter.setBrush(hi ? kHighlight : s.color);
            const double r = hi ? 5.0 : 4.0;
            painter.drawEllipse(q, r, r);
          }
        } else if (s.points.size() == 1 && finite(s.points[0])) {  // a lone point stays visible
          painter.setPen(Qt::NoPen);
          painter.setBrush(s.color);
          painter.drawEllipse(QPointF(L.px(s.points[0].x()), L.py(s.points[0].y())), 3, 3);
        }
        break;
      }
      case Kind::Scatter: {
        const double r = s.marker_px / 2;
        painter.setPen(s.marker_px >= 5 ? QPen(s.color.darker(140), 0.8) : QPen(Qt::NoPen));
        painter.setBrush(s.color);
        std::vector<QPointF> highlighted;
        for (size_t i = 0; i < s.points.size(); ++i) {
          const QPointF& p = s.points[i];
          const QPointF q(L.px(p.x()), L.py(p.y()));
          if (!finite(p) || !drawable(q)) continue;
          if (isHighlighted(s, static_cast<int>(i))) {
            highlighted.push_back(q);
            continue;
          }
          painter.drawEllipse(q, r, r);
        }
        const double hr = std::max(r * 1.5, 3.5);
        painter.setPen(QPen(kHighlight.darker(140), 0.8));
        painter.setBrush(kHighlight);
        for (const QPointF& q : highlighted) painter.drawEllipse(q, hr, hr);
        break;
      }
    }
  }
}

void PlotWidget::paintLegend(QPainter& painter, const Layout& L) const {
  if (L.legend.empty()) return;
  const QColor base = palette().color(QPalette::Base);
  const QColor text = palette().color(QPalette::Text);
  const QFontMetricsF fm(font(), painter.device());
  bool highlighted_bars = false;
  for (const Series& s : series_)
    if (s.kind == Kind::Bars && !highlighted_.value(s.name).isEmpty()) highlighted_bars = true;
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (const LegendEntry& entry : L.legend) {
    const QRectF swatch(entry.rect.left(), entry.rect.top(), kSwatchPx, entry.rect.height());
    const QPointF c = swatch.center();
    Kind kind = highlighted_bars ? Kind::Bars : Kind::Scatter;
    QColor colour = kHighlight;
    QString name = highlight_label_;
    const Series* s = nullptr;
    if (entry.series >= 0) {
      s = &series_[static_cast<size_t>(entry.series)];
      kind = s->kind;
      colour = s->color;
      name = s->name;
    }
    switch (kind) {
      case Kind::Bars:
        painter.setPen(QPen(colour.darker(125), 1));
        painter.setBrush(colour);
        painter.drawRect(QRectF(c.x() - 6, c.y() - 5, 12, 10));
        break;
      case Kind::Scatter:
        painter.setPen(QPen(colour.darker(140), 0.8));
        painter.setBrush(colour);
        painter.drawEllipse(c, 3.5, 3.5);
        break;
      case Kind::Line:
        painter.setPen(QPen(colour, 2, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(QPointF(swatch.left() + 1, c.y()), QPointF(swatch.right() - 1, c.y()));
        if (s && s->markers) {
          painter.setPen(QPen(base, 1.2));
          painter.setBrush(colour);
          painter.drawEllipse(c, 4, 4);
        }
        break;
      case Kind::HorizontalLine:
        painter.setPen(QPen(colour, 1.6, s ? s->style : Qt::DashLine, Qt::FlatCap));
        painter.drawLine(QPointF(swatch.left(), c.y()), QPointF(swatch.right(), c.y()));
        break;
    }
    painter.setPen(text);
    const QRectF text_rect(swatch.right() + 5, entry.rect.top(), entry.rect.width() - kSwatchPx - 5,
                           entry.rect.height());
    painter.drawText(text_rect, Qt::AlignLeft | Qt::AlignVCenter,
                     fm.elidedText(name, Qt::ElideRight, text_rect.width() + 1));
  }
}

std::optional<PlotWidget::Hit> PlotWidget::hitTest(const Layout& L, QPointF pos) const {
  if (!L.plot.adjusted(-6, -6, 6, 6).contains(pos)) return std::nullopt;
  std::optional<Hit> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int si = 0; si < static_cast<int>(series_.size()); ++si) {
    const Series& s = series_[static_cast<size_t>(si)];
    if (s.kind != Kind::Scatter && s.kind != Kind::Line) continue;
    const double radius = s.kind == Kind::Scatter ? std::max(s.marker_px / 2, 3.0) + 3 : 6.0;
    for (size_t i = 0; i < s.points.size(); ++i) {
      const QPointF& p = s.points[i];
      if (!finite(p)) continue;
      const double d = std::hypot(L.px(p.x()) - pos.x(), L.py(p.y()) - pos.y());
      if (d <= radius && d <= best_d) {
        best_d = d;
        best = Hit{s.name, si, static_cast<int>(i)};
      }
    }
  }
  if (best) return best;
  const double baseline = L.py(std::clamp(0.0, L.y0, L.y1));
  const double half_w = barWidth() / 2;
  for (int si = 0; si < static_cast<int>(series_.size()); ++si) {
    const Series& s = series_[static_cast<size_t>(si)];
    if (s.kind != Kind::Bars) continue;
    for (size_t i = 0; i < s.values.size(); ++i) {
      const double v = s.values[i];
      if (!finite(v)) continue;
      const double cx = barCenter(s, s.category_of[i]);
      double x0 = L.px(cx - half_w), x1 = L.px(cx + half_w);
      if (x1 - x0 < 4) {  // thin bars: a few pixels to aim at
        x0 = (x0 + x1) / 2 - 2;
        x1 = x0 + 4;
      }
      double top = std::min(L.py(v), baseline), bottom = std::max(L.py(v), baseline);
      const double e = std::abs(s.errors[i]);
      if (finite(e)) {
        top = std::min(top, L.py(v + e));
        bottom = std::max(bottom, L.py(v - e));
      }
      top = std::min(top, L.py(v) - 3);  // zero-height bars can be hovered too
      bottom = std::max(bottom, L.py(v) + 3);
      if (pos.x() >= x0 && pos.x() <= x1 && pos.y() >= top && pos.y() <= bottom)
        return Hit{s.name, si, static_cast<int>(i)};
    }
  }
  return std::nullopt;
}

std::optional<PlotWidget::Hit> PlotWidget::itemAt(QPointF pos) const {
  return hitTest(currentLayout(), pos);
}

QString PlotWidget::toolTipText(const Hit& hit) const {
  const Series& s = series_[static_cast<size_t>(hit.series_index)];
  const size_t i = static_cast<size_t>(hit.index);
  auto withUnit = [this](const QString& value, const QString& unit) {
    return unit.isEmpty() ? value : tr("%1 %2").arg(value, unit);
  };
  const QString x_name = x_label_.isEmpty() ? tr("x") : x_label_;
  const QString y_name = y_label_.isEmpty() ? tr("y") : y_label_;
  QStringList lines;
  if (!s.name.isEmpty()) lines << QStringLiteral("<b>%1</b>").arg(s.name.toHtmlEscaped());
  if (s.kind == Kind::Bars) {
    const double v = s.values[i], e = s.errors[i];
    QString value = number(v);
    if (finite(e)) value = tr("%1 ± %2").arg(value, number(std::abs(e)));
    lines << categories_[static_cast<size_t>(s.category_of[i])].toHtmlEscaped();
    lines << tr("%1: %2").arg(y_name, withUnit(value, y_unit_)).toHtmlEscaped();
  } else {
    const QPointF p = s.points[i];
    QString x_value = withUnit(number(p.x()), x_unit_);
    const double rounded = std::round(p.x());
    if (!categories_.empty() && rounded == p.x() && rounded >= 0 &&
        rounded < static_cast<double>(categories_.size()))
      x_value = categories_[static_cast<size_t>(rounded)];
    lines << tr("%1: %2").arg(x_name, x_value).toHtmlEscaped();
    lines << tr("%1: %2").arg(y_name, withUnit(number(p.y()), y_unit_)).toHtmlEscaped();
  }
  if (isHighlighted(s, hit.index))
    lines << QStringLiteral("<i>%1</i>").arg(highlight_label_.toHtmlEscaped());
  return lines.join(QStringLiteral("<br/>"));
}

QImage PlotWidget::renderToImage(QSize size) const {
  if (size.isEmpty()) return {};
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  // Same DPI as the screen, so fonts and the layout match the widget.
  image.setDotsPerMeterX(qRound(logicalDpiX() / 0.0254));
  image.setDotsPerMeterY(qRound(logicalDpiY() / 0.0254));
  image.fill(palette().color(QPalette::Base));
  QPainter painter(&image);
  painter.setRenderHint(QPainter::TextAntialiasing, true);
  paint(painter, computeLayout(QSizeF(size), &image));
  painter.end();
  return image;
}

bool PlotWidget::savePng(const QString& path, QSize size) const {
  if (size.isEmpty())
    size = isVisible() && width() >= 400 && height() >= 250 ? this->size() : QSize(800, 500);
  const QImage image = renderToImage(size);
  return !image.isNull() && image.save(path, "PNG");
}

void PlotWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::TextAntialiasing, true);
  paint(painter, currentLayout());
}

void PlotWidget::resizeEvent(QResizeEvent* event) {
  layout_.reset();
  QWidget::resizeEvent(event);
}

void PlotWidget::changeEvent(QEvent* event) {
  if (event->type() == QEvent::FontChange || event->type() == QEvent::PaletteChange ||
      event->type() == QEvent::StyleChange)
    changed();
  QWidget::changeEvent(event);
}

bool PlotWidget::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(event);
    if (const auto hit = itemAt(help->pos()))
      QToolTip::showText(help->globalPos(), toolTipText(*hit), this);
    else
      QToolTip::hideText();
    return true;
  }
  return QWidget::event(event);
}

void PlotWidget::mouseMoveEvent(QMouseEvent* event) {
  if (itemAt(event->localPos()))
    setCursor(Qt::PointingHandCursor);
  else
    unsetCursor();
  QWidget::mouseMoveEvent(event);
}

void PlotWidget::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    pressed_ = itemAt(event->localPos());
    if (pressed_) {
      event->accept();
      return;
    }
  }
  QWidget::mousePressEvent(event);
}

void PlotWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && pressed_) {
    const auto hit = itemAt(event->localPos());
    const Hit pressed = *pressed_;
    pressed_.reset();
    if (hit && hit->series_index == pressed.series_index && hit->index == pressed.index) {
      event->accept();
      emit itemClicked(hit->series, hit->index);
      return;
    }
  }
  QWidget::mouseReleaseEvent(event);
}

void PlotWidget::leaveEvent(QEvent* event) {
  unsetCursor();
  QWidget::leaveEvent(event);
}

}  // namespace stria::widgets
