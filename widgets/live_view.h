#pragma once
// LiveView: the camera image view of the workbench. Shows 8-bit, 16-bit (any bit depth up to 16)
// and BGR camera frames, zooms with the wheel about the cursor, pans by dragging, reads out the
// pixel under the cursor and draws overlays (board corners, stripe centres, ROI, saturated
// pixels) in image coordinates so they follow zoom and pan.
//
// Coordinates: image points follow the OpenCV convention, pixel centres at integer values, so
// pixel (0,0) covers [-0.5,0.5] x [-0.5,0.5]. Widget points are continuous widget coordinates
// (the widget pixel (x,y) covers [x,x+1] x [y,y+1]); the mouse events of widget pixel (x,y)
// refer to its centre (x+0.5, y+0.5).
//
// Only touch it from the GUI thread.
#include <QFont>
#include <QImage>
#include <QPointF>
#include <QRect>
#include <QString>
#include <QVector>
#include <QWidget>

#include <opencv2/core.hpp>
#include <vector>

namespace stria::widgets {

class LiveView : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kMinZoom = 1.0 / 16.0;
  static constexpr double kMaxZoom = 32.0;
  static constexpr double kWheelStep = 1.25;  // zoom factor per wheel notch (120 units)

  explicit LiveView(QWidget* parent = nullptr);
  ~LiveView() override;

  // Shows `image`: CV_8UC1, CV_16UC1 or CV_8UC3 (BGR); an empty Mat clears the view. The data is
  // copied (the caller may reuse its buffer); buffers are reused while size and type stay the
  // same. Throws std::invalid_argument for any other type.
  void setImage(const cv::Mat& image);
  // The bit depth of 16-bit images (1..16; 0 = automatic: 16). 16-bit frames are shown scaled by
  // 255 / (2^bits - 1) and their values read out in DN of that depth. 8-bit and BGR images are
  // always 8 bit. Throws std::invalid_argument outside 0..16.
  void setBitDepth(int bits);
  // The bit depth of the current image (8 for 8-bit and BGR, the set or automatic depth for
  // 16-bit; with no image, that of a 16-bit image).
  int bitDepth() const;
  bool hasImage() const { return !raw_.empty(); }
  // The raw frame (8-bit and BGR: a view of displayImage()'s pixels; 16-bit: its own copy).
  const cv::Mat& rawImage() const { return raw_; }
  // The 8-bit image drawn (Grayscale8 or BGR888).
  const QImage& displayImage() const { return display_; }
  // The pixel value at (u, v) in DN (BGR: luminance 0.299 R + 0.587 G + 0.114 B); NaN outside.
  double pixelValue(int u, int v) const;

  // Zoom (widget pixels per image pixel), clamped to kMinZoom..kMaxZoom.
  double zoom() const { return zoom_; }
  // True while the view follows the widget size (after fitToWindow(), a double-click, or at
  // start); zooming or panning ends it.
  bool isFitToWindow() const { return fit_; }
  QPointF widgetToImage(QPointF widget_point) const;
  QPointF imageToWidget(QPointF image_point) const;

  // The text of the information box: image size, bit depth, zoom, frame rate, and on the second
  // line the hovered pixel "u, v: value".
  QString infoText() const;

  QSize sizeHint() const override { return QSize(800, 600); }
  QSize minimumSizeHint() const override { return QSize(160, 120); }

 public slots:
  // Zooms about the widget centre.
  void setZoom(double zoom);
  void fitToWindow();
  // Detected board corners in image coordinates, in detection order; `found` colours them green
  // (pattern found) or red (partial detection).
  void setCorners(const std::vector<cv::Point2f>& corners, bool found);
  void setShowCorners(bool show);
  // Stripe centres in image coordinates, drawn as cyan dots.
  void setStripePoints(const std::vector<cv::Point2f>& points);
  void setShowStripePoints(bool show);
  // Region of interest in pixel indices (QRect(x, y, w, h) covers pixels x..x+w-1), drawn as a
  // dashed yellow rectangle; an empty rect hides it.
  void setRoi(const QRect& roi);
  // Paints red the pixels at the maximum value of the bit depth (any channel for BGR).
  void setShowSaturation(bool show);
  // The information box in the bottom-left corner.
  void setShowInfo(bool show);
  // Frames per second shown in the information box; <= 0 hides it.
  void setFrameRate(double fps);

 signals:
  // The mouse moved over image pixel (u, v) of value `value` (see pixelValue()).
  void pixelHovered(int u, int v, double value);
  // A left click without drag on the image, in sub-pixel image coordinates.
  void imageClicked(double u, double v);
  void zoomChanged(double zoom);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  int maxValue() const { return (1 << bitDepth()) - 1; }
  void convertDisplay();
  void computeSaturation();
  void applyFit();
  void zoomAbout(QPointF widget_point, double zoom);
  void setHover(QPointF widget_point, bool emit_signal);
  void clearHover();
  QString valueText(int u, int v) const;
  QRect infoRect() const;
  void updateInfo();  // repaints the old and the new information box only
  void drawCorners(QPainter& painter) const;
  void drawStripePoints(QPainter& painter);
  void drawRoi(QPainter& painter) const;

  cv::Mat raw_;        // 8U/BGR: header over display_; 16U: == own16_
  cv::Mat own16_;      // storage of 16-bit frames, reused
  QImage display_;     // Grayscale8 or BGR888, reused
  QImage saturation_;  // ARGB32 premultiplied: red where saturated, transparent elsewhere
  bool saturation_valid_ = false;
  int bit_depth_ = 0;  // 0 = automatic

  double zoom_ = 1.0;
  QPointF offset_;  // widget position of the image's top-left corner (image point (-0.5,-0.5))
  bool fit_ = true;

  Qt::MouseButton drag_button_ = Qt::NoButton;
  bool panning_ = false;
  QPointF press_pos_;
  QPointF press_offset_;
  bool hovering_ = false;
  QPointF hover_widget_;
  int hover_u_ = -1;
  int hover_v_ = -1;
  QRect painted_info_;  // where the information box was last drawn
  QFont info_font_;

  std::vector<cv::Point2f> corners_;
  bool corners_found_ = false;
  std::vector<cv::Point2f> stripe_;
  QVector<QPointF> stripe_mapped_;  // reused buffer for drawing
  QRect roi_;
  bool show_corners_ = true;
  bool show_stripe_ = true;
  bool show_saturation_ = false;
  bool show_info_ = true;
  double fps_ = 0.0;
};

}  // namespace stria::widgets
