#include "widgets/live_view.h"

#include <QApplication>
#include <QFontDatabase>
#include <QFontMetrics>
#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QPolygonF>
#include <QWheelEvent>

#include <opencv2/core/check.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace stria::widgets {
namespace {

const QColor kBackground(48, 48, 52);
const QColor kCornersFound(0, 230, 0);
const QColor kCornersNotFound(255, 60, 60);
const QColor kStripe(0, 255, 255);
const QColor kRoi(255, 230, 0);
const QRgb kSaturated = qRgb(255, 0, 0);
constexpr int kInfoMargin = 6;          // widget pixels between the information box and the edges
constexpr int kInfoPadding = 4;         // inside the box
constexpr double kLabelSpacing = 28.0;  // minimum widget pixels between corner labels

// The continuous widget point of the mouse at widget pixel `pos`: that pixel's centre.
QPointF pixelCentre(QPointF pos) { return pos + QPointF(0.5, 0.5); }

double clampZoom(double zoom) {
  if (!std::isfinite(zoom)) return 1.0;
  return std::clamp(zoom, LiveView::kMinZoom, LiveView::kMaxZoom);
}

// Replaces `image` by an uninitialised one of the given size and format unless it has them.
void ensureImage(QImage& image, int width, int height, QImage::Format format) {
  if (image.width() != width || image.height() != height || image.format() != format)
    image = QImage(width, height, format);
}

// An OpenCV header over the pixels of `image` (no copy).
cv::Mat matView(QImage& image, int type) {
  return cv::Mat(image.height(), image.width(), type, image.bits(),
                 static_cast<size_t>(image.bytesPerLine()));
}

}  // namespace

LiveView::LiveView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);  // paintEvent fills everything it is asked to paint
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setCursor(Qt::CrossCursor);
  info_font_ = QFontDatabase::systemFont(QFontDatabase::FixedFont);
}

LiveView::~LiveView() = default;

// ---------------------------------------------------------------------------------------------
// Image

void LiveView::setImage(const cv::Mat& image) {
  if (image.empty()) {
    raw_.release();
    own16_.release();
    display_ = QImage();
    saturation_ = QImage();
    saturation_valid_ = false;
    hover_u_ = hover_v_ = -1;
    update();
    return;
  }
  const int type = image.type();
  if (type != CV_8UC1 && type != CV_16UC1 && type != CV_8UC3)
    throw std::invalid_argument("LiveView::setImage: unsupported image type " +
                                cv::typeToString(type) +
                                "; expected CV_8UC1, CV_16UC1 or CV_8UC3 (BGR)");
  const bool size_changed = image.cols != raw_.cols || image.rows != raw_.rows;
  if (type == CV_16UC1) {
    image.copyTo(own16_);  // reuses own16_'s buffer while the size stays the same
    raw_ = own16_;
    ensureImage(display_, image.cols, image.rows, QImage::Format_Grayscale8);
    convertDisplay();
  } else {
    const bool gray = type == CV_8UC1;
    ensureImage(display_, image.cols, image.rows,
                gray ? QImage::Format_Grayscale8 : QImage::Format_BGR888);
    cv::Mat view = matView(display_, type);
    image.copyTo(view);  // same size and type: writes into display_, no allocation
    raw_ = view;
    own16_.release();
  }
  saturation_valid_ = false;
  if (show_saturation_) computeSaturation();
  if (size_changed && fit_) applyFit();
  if (hovering_) setHover(hover_widget_, false);
  update();
}

void LiveView::setBitDepth(int bits) {
  if (bits < 0 || bits > 16)
    throw std::invalid_argument("LiveView::setBitDepth: " + std::to_string(bits) +
                                " bits; expected 1..16, or 0 for automatic");
  if (bits == bit_depth_) return;
  bit_depth_ = bits;
  if (hasImage() && raw_.depth() == CV_16U) {
    convertDisplay();
    saturation_valid_ = false;
    if (show_saturation_) computeSaturation();
    update();
  }
}

int LiveView::bitDepth() const {
  if (hasImage() && raw_.depth() == CV_8U) return 8;
  return bit_depth_ > 0 ? bit_depth_ : 16;
}

double LiveView::pixelValue(int u, int v) const {
  if (!hasImage() || u < 0 || v < 0 || u >= raw_.cols || v >= raw_.rows)
    return std::numeric_limits<double>::quiet_NaN();
  switch (raw_.type()) {
    case CV_8UC1:
      return raw_.at<std::uint8_t>(v, u);
    case CV_16UC1:
      return raw_.at<std::uint16_t>(v, u);
    default: {
      const cv::Vec3b& bgr = raw_.at<cv::Vec3b>(v, u);
      return 0.114 * bgr[0] + 0.587 * bgr[1] + 0.299 * bgr[2];
    }
  }
}

void LiveView::convertDisplay() {
  // 16-bit only: scale the bit depth's range to 0..255 (values above it saturate).
  cv::Mat view = matView(display_, CV_8UC1);
  raw_.convertTo(view, CV_8U, 255.0 / maxValue());
}

void LiveView::computeSaturation() {
  if (!hasImage()) return;
  ensureImage(saturation_, raw_.cols, raw_.rows, QImage::Format_ARGB32_Premultiplied);
  const int max_value = maxValue();
  for (int y = 0; y < raw_.rows; ++y) {
    auto* out = reinterpret_cast<QRgb*>(saturation_.scanLine(y));
    switch (raw_.type()) {
      case CV_8UC1: {
        const auto* in = raw_.ptr<std::uint8_t>(y);
        for (int x = 0; x < raw_.cols; ++x) out[x] = in[x] >= 255 ? kSaturated : 0u;
        break;
      }
      case CV_16UC1: {
        const auto* in = raw_.ptr<std::uint16_t>(y);
        for (int x = 0; x < raw_.cols; ++x) out[x] = in[x] >= max_value ? kSaturated : 0u;
        break;
      }
      default: {
        const auto* in = raw_.ptr<std::uint8_t>(y);
        for (int x = 0; x < raw_.cols; ++x, in += 3)
          out[x] = (in[0] == 255 || in[1] == 255 || in[2] == 255) ? kSaturated : 0u;
        break;
      }
    }
  }
  saturation_valid_ = true;
}

void LiveView::setFrameRate(double fps) {
  if (!(fps > 0.0)) fps = 0.0;
  // Repaint only when the shown text changes (it has one decimal).
  const bool visible_change = std::lround(fps * 10.0) != std::lround(fps_ * 10.0);
  fps_ = fps;
  if (visible_change) updateInfo();
}

// ---------------------------------------------------------------------------------------------
// View

QPointF LiveView::widgetToImage(QPointF widget_point) const {
  return (widget_point - offset_) / zoom_ - QPointF(0.5, 0.5);
}

QPointF LiveView::imageToWidget(QPointF image_point) const {
  return offset_ + (image_point + QPointF(0.5, 0.5)) * zoom_;
}

void LiveView::setZoom(double zoom) {
  fit_ = false;
  zoomAbout(QPointF(width() / 2.0, height() / 2.0), zoom);
}

void LiveView::fitToWindow() {
  fit_ = true;
  applyFit();
}

void LiveView::applyFit() {
  if (!hasImage() || width() <= 0 || height() <= 0) return;
  const double old_zoom = zoom_;
  zoom_ = clampZoom(std::min(static_cast<double>(width()) / raw_.cols,
                             static_cast<double>(height()) / raw_.rows));
  offset_ = QPointF(std::round((width() - zoom_ * raw_.cols) / 2.0),
                    std::round((height() - zoom_ * raw_.rows) / 2.0));
  update();
  if (zoom_ != old_zoom) emit zoomChanged(zoom_);
  if (hovering_) setHover(hover_widget_, false);
}

void LiveView::zoomAbout(QPointF widget_point, double zoom) {
  const double old_zoom = zoom_;
  const QPointF fixed = widgetToImage(widget_point);
  zoom_ = clampZoom(zoom);
  offset_ = widget_point - (fixed + QPointF(0.5, 0.5)) * zoom_;
  update();
  if (zoom_ != old_zoom) emit zoomChanged(zoom_);
  if (hovering_) setHover(hover_widget_, true);
}

// ---------------------------------------------------------------------------------------------
// Overlays

void LiveView::setCorners(const std::vector<cv::Point2f>& corners, bool found) {
  if (corners.empty() && corners_.empty()) return;
  corners_ = corners;
  corners_found_ = found;
  if (show_corners_) update();
}

void LiveView::setShowCorners(bool show) {
  if (show == show_corners_) return;
  show_corners_ = show;
  if (!corners_.empty()) update();
}

void LiveView::setStripePoints(const std::vector<cv::Point2f>& points) {
  if (points.empty() && stripe_.empty()) return;
  stripe_ = points;
  if (show_stripe_) update();
}

void LiveView::setShowStripePoints(bool show) {
  if (show == show_stripe_) return;
  show_stripe_ = show;
  if (!stripe_.empty()) update();
}

void LiveView::setRoi(const QRect& roi) {
  const QRect normalized = roi.isEmpty() ? QRect() : roi;
  if (normalized == roi_) return;
  roi_ = normalized;
  update();
}

void LiveView::setShowSaturation(bool show) {
  if (show == show_saturation_) return;
  show_saturation_ = show;
  if (show && !saturation_valid_) computeSaturation();
  if (hasImage()) update();
}

void LiveView::setShowInfo(bool show) {
  if (show == show_info_) return;
  show_info_ = show;
  update(painted_info_.united(infoRect()));
}

// ---------------------------------------------------------------------------------------------
// Pixel readout and the information box

QString LiveView::valueText(int u, int v) const {
  if (raw_.type() == CV_8UC3) {
    const cv::Vec3b& bgr = raw_.at<cv::Vec3b>(v, u);
    return tr("R %1 G %2 B %3").arg(bgr[2]).arg(bgr[1]).arg(bgr[0]);
  }
  return QString::number(static_cast<int>(pixelValue(u, v)));
}

QString LiveView::infoText() const {
  if (!hasImage()) return tr("No image");
  const QString depth = raw_.type() == CV_8UC3 ? tr("8-bit BGR") : tr("%1-bit").arg(bitDepth());
  QString text = tr("%1 x %2, %3, zoom %4x")
                     .arg(raw_.cols)
                     .arg(raw_.rows)
                     .arg(depth)
                     .arg(QString::number(zoom_, 'g', 3));
  if (fps_ > 0.0) text += tr(", %1 fps").arg(fps_, 0, 'f', 1);
  if (hover_u_ >= 0)
    text += QLatin1Char('\n') +
            tr("%1, %2: %3").arg(hover_u_).arg(hover_v_).arg(valueText(hover_u_, hover_v_));
  return text;
}

QRect LiveView::infoRect() const {
  if (!show_info_) return QRect();
  const QFontMetrics metrics(info_font_);
  const QRect text =
      metrics.boundingRect(QRect(0, 0, 100000, 100000), Qt::AlignLeft | Qt::AlignTop, infoText());
  const int box_height = text.height() + 2 * kInfoPadding;
  return QRect(kInfoMargin, height() - kInfoMargin - box_height, text.width() + 2 * kInfoPadding,
               box_height);
}

void LiveView::updateInfo() {
  const QRect now = infoRect();
  const QRect dirty = now.united(painted_info_);
  painted_info_ = now;
  if (!dirty.isEmpty()) update(dirty);
}

void LiveView::setHover(QPointF widget_point, bool emit_signal) {
  hovering_ = true;
  hover_widget_ = widget_point;
  int u = -1;
  int v = -1;
  if (hasImage()) {
    const QPointF p = widgetToImage(widget_point);
    const double fu = std::floor(p.x() + 0.5);
    const double fv = std::floor(p.y() + 0.5);
    if (fu >= 0 && fv >= 0 && fu < raw_.cols && fv < raw_.rows) {
      u = static_cast<int>(fu);
      v = static_cast<int>(fv);
    }
  }
  const bool changed = u != hover_u_ || v != hover_v_;
  hover_u_ = u;
  hover_v_ = v;
  if (changed) updateInfo();
  if (u >= 0 && emit_signal) emit pixelHovered(u, v, pixelValue(u, v));
}

void LiveView::clearHover() {
  hovering_ = false;
  if (hover_u_ >= 0) {
    hover_u_ = hover_v_ = -1;
    updateInfo();
  }
}

// ---------------------------------------------------------------------------------------------
// Events

void LiveView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (fit_) applyFit();
}

void LiveView::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (!hasImage() || notches == 0.0) {
    event->ignore();
    return;
  }
  fit_ = false;
  const QPointF at = pixelCentre(event->position());
  hovering_ = true;
  hover_widget_ = at;
  zoomAbout(at, zoom_ * std::pow(kWheelStep, notches));
  event->accept();
}

void LiveView::mousePressEvent(QMouseEvent* event) {
  if (drag_button_ == Qt::NoButton &&
      (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton)) {
    drag_button_ = event->button();
    press_pos_ = pixelCentre(event->localPos());
    press_offset_ = offset_;
    panning_ = drag_button_ == Qt::MiddleButton;  // the left button pans once it moved
    if (panning_) setCursor(Qt::ClosedHandCursor);
    event->accept();
    return;
  }
  QWidget::mousePressEvent(event);
}

void LiveView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF at = pixelCentre(event->localPos());
  if (drag_button_ != Qt::NoButton) {
    const QPointF moved = at - press_pos_;
    if (!panning_ && moved.manhattanLength() >= QApplication::startDragDistance()) {
      panning_ = true;
      setCursor(Qt::ClosedHandCursor);
    }
    if (panning_) {
      fit_ = false;
      offset_ = press_offset_ + moved;
      update();
    }
  }
  setHover(at, true);
  event->accept();
}

void LiveView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != drag_button_ || drag_button_ == Qt::NoButton) {
    QWidget::mouseReleaseEvent(event);
    return;
  }
  const bool click = drag_button_ == Qt::LeftButton && !panning_;
  drag_button_ = Qt::NoButton;
  panning_ = false;
  setCursor(Qt::CrossCursor);
  event->accept();
  if (click && hasImage()) {
    const QPointF p = widgetToImage(press_pos_);
    if (p.x() >= -0.5 && p.y() >= -0.5 && p.x() < raw_.cols - 0.5 && p.y() < raw_.rows - 0.5)
      emit imageClicked(p.x(), p.y());
  }
}

void LiveView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
    fitToWindow();
    event->accept();
    return;
  }
  QWidget::mouseDoubleClickEvent(event);
}

void LiveView::leaveEvent(QEvent* event) {
  clearHover();
  QWidget::leaveEvent(event);
}

// ---------------------------------------------------------------------------------------------
// Painting

void LiveView::paintEvent(QPaintEvent* event) {
  QPainter painter(this);
  const QRect dirty = event->rect();
  painter.fillRect(dirty, kBackground);

  if (hasImage()) {
    // Only the image pixels inside the dirty rectangle are drawn (keeps the coordinates small at
    // high zoom and partial repaints cheap).
    const QPointF a = widgetToImage(QPointF(dirty.left(), dirty.top()));
    const QPointF b =
        widgetToImage(QPointF(dirty.left() + dirty.width(), dirty.top() + dirty.height()));
    const int x0 = static_cast<int>(std::clamp(std::floor(a.x() + 0.5), 0.0, double(raw_.cols)));
    const int y0 = static_cast<int>(std::clamp(std::floor(a.y() + 0.5), 0.0, double(raw_.rows)));
    const int x1 =
        static_cast<int>(std::clamp(std::floor(b.x() + 0.5) + 1, 0.0, double(raw_.cols)));
    const int y1 =
        static_cast<int>(std::clamp(std::floor(b.y() + 0.5) + 1, 0.0, double(raw_.rows)));
    if (x1 > x0 && y1 > y0) {
      const QRect source(x0, y0, x1 - x0, y1 - y0);
      const QRectF target(imageToWidget(QPointF(x0 - 0.5, y0 - 0.5)),
                          QSizeF(source.width() * zoom_, source.height() * zoom_));
      // Nearest neighbour when zoomed in (pixels stay visible), smooth when zoomed out.
      painter.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 1.0);
      painter.drawImage(target, display_, source);
      if (show_saturation_ && saturation_valid_) painter.drawImage(target, saturation_, source);
      painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
    }
    painter.setRenderHint(QPainter::Antialiasing, true);
    drawRoi(painter);
    if (show_stripe_) drawStripePoints(painter);
    if (show_corners_) drawCorners(painter);
    painter.setRenderHint(QPainter::Antialiasing, false);
  }

  painted_info_ = infoRect();
  if (show_info_ && painted_info_.intersects(dirty)) {
    painter.fillRect(painted_info_, QColor(0, 0, 0, 170));
    painter.setPen(Qt::white);
    painter.setFont(info_font_);
    painter.drawText(
        painted_info_.adjusted(kInfoPadding, kInfoPadding, -kInfoPadding, -kInfoPadding),
        Qt::AlignLeft | Qt::AlignTop, infoText());
  }
}

void LiveView::drawRoi(QPainter& painter) const {
  if (roi_.isEmpty()) return;
  const QRectF rect(imageToWidget(QPointF(roi_.left() - 0.5, roi_.top() - 0.5)),
                    imageToWidget(QPointF(roi_.right() + 0.5, roi_.bottom() + 0.5)));
  QPen pen(kRoi, 1.5, Qt::DashLine);
  painter.setPen(pen);
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(rect);
}

void LiveView::drawStripePoints(QPainter& painter) {
  if (stripe_.empty()) return;
  stripe_mapped_.resize(static_cast<int>(stripe_.size()));
  for (size_t i = 0; i < stripe_.size(); ++i)
    stripe_mapped_[static_cast<int>(i)] = imageToWidget(QPointF(stripe_[i].x, stripe_[i].y));
  painter.setPen(QPen(kStripe, std::clamp(0.6 * zoom_, 2.5, 6.0), Qt::SolidLine, Qt::RoundCap));
  painter.drawPoints(stripe_mapped_.constData(), stripe_mapped_.size());
}

void LiveView::drawCorners(QPainter& painter) const {
  if (corners_.empty()) return;
  const QColor color = corners_found_ ? kCornersFound : kCornersNotFound;
  QPolygonF points;
  points.reserve(static_cast<int>(corners_.size()));
  for (const cv::Point2f& c : corners_) points << imageToWidget(QPointF(c.x, c.y));

  // The order: a polyline through the corners.
  QColor line = color;
  line.setAlpha(150);
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(line, 1.0));
  painter.drawPolyline(points);

  // Crosses, a little larger when zoomed in.
  const double arm = std::clamp(1.5 * zoom_, 4.0, 9.0);
  for (const QPen& pen : {QPen(QColor(0, 0, 0, 160), 3.5), QPen(color, 1.5)}) {
    painter.setPen(pen);  // a dark halo first, so the crosses stand out on any background
    for (const QPointF& p : points) {
      painter.drawLine(p - QPointF(arm, 0), p + QPointF(arm, 0));
      painter.drawLine(p - QPointF(0, arm), p + QPointF(0, arm));
    }
  }

  // Index labels: every corner from 1x up, else every n-th so they stay kLabelSpacing apart.
  int stride = 1;
  if (zoom_ < 1.0 && points.size() > 1) {
    std::vector<double> steps;
    steps.reserve(points.size() - 1);
    for (int i = 1; i < points.size(); ++i) {
      const QPointF d = points[i] - points[i - 1];
      steps.push_back(std::hypot(d.x(), d.y()));
    }
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    const double spacing = std::max(steps[steps.size() / 2], 1e-3);
    stride = std::max(1, static_cast<int>(std::ceil(kLabelSpacing / spacing)));
  }
  QFont font = painter.font();
  font.setPixelSize(11);
  painter.setFont(font);
  const QPointF label_offset(arm + 1, -arm - 1);
  const int last = points.size() - 1;
  for (int i = 1; i <= last; ++i) {
    if (i % stride != 0 && i != last) continue;
    const QPointF at = points[i] + label_offset;
    painter.setPen(Qt::black);
    painter.drawText(at + QPointF(1, 1), QString::number(i));
    painter.setPen(color);
    painter.drawText(at, QString::number(i));
  }

  // Corner 0: a circle and a bold "0".
  painter.setPen(QPen(color, 2.0));
  painter.drawEllipse(points[0], 7.0, 7.0);
  font.setBold(true);
  font.setPixelSize(13);
  painter.setFont(font);
  const QPointF at0 = points[0] + QPointF(9, -9);
  painter.setPen(Qt::black);
  painter.drawText(at0 + QPointF(1, 1), QStringLiteral("0"));
  painter.setPen(color);
  painter.drawText(at0, QStringLiteral("0"));
}

}  // namespace stria::widgets
