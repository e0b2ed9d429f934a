#pragma once
// The 3D scene view: point clouds, coordinate frames, laser planes, the galvo axis, the robot
// (and a translucent preview "ghost" of it) and markers, in one display frame (mm). Everything
// handed to it is already expressed in that display frame (usually `base` or `cam`); the frame's
// name is only a label. The view shows what core/ops computed; it computes nothing itself.
//
// Mouse: VTK trackball camera (left drag rotates, Shift+left drag or middle drag pans, wheel or
// right drag zooms, Ctrl+left drag spins). A plain left click without drag (press and release
// within a few pixels) picks the nearest visible cloud point under the cursor and emits
// pointPicked(). Key `r` fits the view to the scene.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QColor>
#include <QImage>
#include <QPoint>
#include <QString>
#include <QWidget>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/scan/cloud.h"

class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace stria::widgets {

// What the cloud colours show. Height is z of the display frame. FitError is the per-point scalar
// given by SceneView::setCloudScalars (e.g. signed distance to a fitted plane); a cloud without
// such scalars falls back to its intensity (drawn in grey).
enum class CloudColoring { Intensity, Height, FitError };

// One translucent quadrilateral (e.g. a laser plane patch), corners in order around the edge.
struct Quad {
  std::array<Eigen::Vector3d, 4> corners;
  QColor color = QColor(255, 80, 40);
  double opacity = 0.25;
};

class SceneView : public QWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  // ---- Clouds. Invalid (NaN) points are skipped; picks report organized indices.
  // Replaces the cloud `name` (and drops its scalars from setCloudScalars).
  void setCloud(const std::string& name, const stria::OrganizedCloud& cloud);
  void removeCloud(const std::string& name);
  // Per-point scalars for CloudColoring::FitError, one per organized point (NaN = no value, drawn
  // grey). `quantity` is the scalar bar title (default "Fit error (mm)"). Throws
  // std::invalid_argument for an unknown cloud or a size different from cloud.size().
  void setCloudScalars(const std::string& name, std::vector<float> scalars,
                       const QString& quantity = QString());
  void setCloudVisible(const std::string& name, bool visible);
  bool hasCloud(const std::string& name) const;
  std::vector<std::string> cloudNames() const;
  int renderedPointCount(const std::string& name) const;  // valid points drawn; 0 if unknown
  void setCloudColoring(CloudColoring coloring);
  CloudColoring cloudColoring() const { return coloring_; }
  // While the camera is being dragged, clouds of more than 150000 points draw every k-th point
  // only (full detail again on release).
  bool interactivePreviewActive() const;
  // The colour range and quantity (scalar bar title) currently shown; (0, 0) and empty without
  // clouds.
  std::pair<double, double> colorRange() const { return color_range_; }
  QString colorQuantity() const { return color_quantity_; }

  // ---- Frames: an RGB = xyz triad with the frame's name, pose T_display_frame.
  void setFrame(const std::string& name, const Eigen::Isometry3d& T_display_frame,
                double axis_length_mm = 50);
  void removeFrame(const std::string& name);
  bool hasFrame(const std::string& name) const;

  // ---- Groups: translucent quads (laser planes) or a line (galvo axis), replaced by name.
  void setPlanes(const std::string& group, const std::vector<Quad>& quads);
  void setLine(const std::string& name, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
               const QColor& color, double width_px = 2);
  void removeGroup(const std::string& name);
  bool hasGroup(const std::string& name) const;

  // ---- Robot: tubes between consecutive joint origins (base .. flange) with spheres at the
  // joints. link_radius_mm <= 0 picks a radius from the chain's length.
  void setRobotLinks(const std::vector<Eigen::Vector3d>& joint_positions,
                     double link_radius_mm = 0);
  void clearRobotLinks();
  // The same, translucent, for a preview pose ("move to target").
  void setRobotGhost(const std::vector<Eigen::Vector3d>& joint_positions,
                     double link_radius_mm = 0);
  void clearRobotGhost();
  bool hasRobot() const;
  bool hasRobotGhost() const;

  // ---- Markers: small spheres (picked points, the located vertex).
  void setMarker(const std::string& name, const Eigen::Vector3d& position, const QColor& color,
                 double radius_mm = 3);
  void removeMarker(const std::string& name);
  bool hasMarker(const std::string& name) const;

  // Removes everything above.
  void clearScene();

  // ---- Picking.
  // The visible cloud point nearest to widget position `widget_pos` (logical pixels, origin top
  // left) within the pick tolerance, preferring the front-most surface: (cloud name, organized
  // index = row * width + col). Uses the camera of the last render.
  std::optional<std::pair<std::string, int>> pickAt(QPoint widget_pos) const;
  // World (display frame) point to widget pixel (logical pixels, origin top left); may lie
  // outside the widget. (-1, -1) when the point is behind the camera.
  QPoint projectToWidget(const Eigen::Vector3d& p) const;
  void setPickingEnabled(bool enabled) { picking_enabled_ = enabled; }
  void setPickTolerance(int pixels) { pick_tolerance_px_ = pixels; }

  // ---- Camera presets (display frame axes): front looks along +y with z up, top looks down -z
  // with y up, camera looks along +z with y down (the view of a `cam` frame). Each then fits.
  void viewFront();
  void viewTop();
  void viewFromCamera();
  void viewIsometric();
  void viewFit();  // all visible scene content (not the orientation marker or the scalar bar)
  void setDisplayFrameName(const std::string& name);  // shown top left; "" hides the label

  // ---- Look. Defaults: dark grey gradient and the orientation marker on. A flat background
  // without the marker makes an empty scene a single colour (for pixel tests).
  void setGradientBackground(bool on);
  void setOrientationMarkerVisible(bool visible);

  // ---- Rendering.
  void render();
  // Renders and reads the render window (device pixels) into an RGB image; a null image before
  // the widget has been shown (VTK has no GL context until then).
  QImage renderToImage();

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  QVTKOpenGLNativeWidget* vtkWidget() const { return vtk_widget_; }
  int sceneActorCount() const;  // props in the scene renderer, for tests

 signals:
  // A plain left click picked point `index` (organized) of cloud `cloud_name` at `point`.
  void pointPicked(QString cloud_name, int index, Eigen::Vector3d point);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Impl;
  struct CloudEntry;
  void updateColoring();
  void beginInteractivePreview();
  void endInteractivePreview();
  void contentAdded();
  void requestRender();

  std::unique_ptr<Impl> impl_;
  QVTKOpenGLNativeWidget* vtk_widget_ = nullptr;
  CloudColoring coloring_ = CloudColoring::Intensity;
  std::pair<double, double> color_range_{0, 0};
  QString color_quantity_;
  std::string display_frame_ = "base";
  bool picking_enabled_ = true;
  int pick_tolerance_px_ = 6;
  bool camera_fitted_ = false;
  bool press_active_ = false;
  bool press_moved_ = false;
  QPoint press_pos_;
};

}  // namespace stria::widgets
