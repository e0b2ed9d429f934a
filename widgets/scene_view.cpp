#include "widgets/scene_view.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGlyph3D.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <QEvent>
#include <QMetaType>
#include <QMouseEvent>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

namespace stria::widgets {

namespace {

constexpr double kPointSize = 2.0;  // cloud points, pixels
// Per cloud while the camera moves: larger clouds draw every k-th point.
constexpr vtkIdType kPointBudget = 150000;

template <class T>
using Ptr = vtkSmartPointer<T>;

template <class T>
Ptr<T> make() {
  return Ptr<T>::New();
}

// Trackball camera without the VTK keyboard shortcuts that surprise users of a workbench
// (w/s wireframe, 3 stereo, e/q exit, p pick, j/t style); `r` fits the scene.
class SceneInteractorStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static SceneInteractorStyle* New();
  vtkTypeMacro(SceneInteractorStyle, vtkInteractorStyleTrackballCamera);
  std::function<void()> on_fit;
  void OnChar() override {
    const char key = this->Interactor ? this->Interactor->GetKeyCode() : 0;
    if ((key == 'r' || key == 'R') && on_fit) on_fit();
  }
};
vtkStandardNewMacro(SceneInteractorStyle);

// The actor of a polydata with a plain mapper.
Ptr<vtkActor> actorFor(vtkPolyData* poly) {
  auto mapper = make<vtkPolyDataMapper>();
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  auto actor = make<vtkActor>();
  actor->SetMapper(mapper);
  return actor;
}

void setColor(vtkActor* actor, const QColor& color, double opacity = 1.0) {
  actor->GetProperty()->SetColor(color.redF(), color.greenF(), color.blueF());
  actor->GetProperty()->SetOpacity(opacity);
}

// Flat, unlit colour (translucent planes, lines).
void setFlat(vtkActor* actor) {
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetSpecular(0.0);
}

// Low and high percentile of `values` (NaNs ignored), on a subsample for large inputs.
std::pair<double, double> robustRange(const std::vector<const std::vector<float>*>& sets,
                                      double low_fraction, double high_fraction) {
  size_t total = 0;
  for (const auto* s : sets) total += s->size();
  if (total == 0) return {0, 0};
  const size_t stride = std::max<size_t>(1, total / 200000);
  std::vector<float> sample;
  sample.reserve(total / stride + sets.size());
  for (const auto* s : sets)
    for (size_t i = 0; i < s->size(); i += stride)
      if (std::isfinite((*s)[i])) sample.push_back((*s)[i]);
  if (sample.empty()) return {0, 0};
  auto at = [&](double fraction) {
    const size_t k = std::min(sample.size() - 1,
                              static_cast<size_t>(std::lround(fraction * (sample.size() - 1))));
    std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(k), sample.end());
    return static_cast<double>(sample[k]);
  };
  double lo = at(low_fraction), hi = at(high_fraction);
  if (!(hi > lo)) {
    const double pad = std::max(1e-3, std::abs(lo) * 1e-3);
    lo -= pad;
    hi += pad;
  }
  return {lo, hi};
}

void fillLut(vtkLookupTable* lut, const std::function<void(double t, double rgb[3])>& colour) {
  const int n = 256;
  lut->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    double rgb[3];
    colour(static_cast<double>(i) / (n - 1), rgb);
    lut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  lut->SetNanColor(0.45, 0.45, 0.45, 1.0);
  lut->SetUseBelowRangeColor(false);
  lut->SetUseAboveRangeColor(false);
  lut->Build();
}

// Piecewise-linear colour map through `stops` (t in [0,1]).
void interpolateStops(const std::vector<std::array<double, 4>>& stops, double t, double rgb[3]) {
  for (size_t k = 1; k < stops.size(); ++k) {
    if (t <= stops[k][0] || k + 1 == stops.size()) {
      const double span = stops[k][0] - stops[k - 1][0];
      const double s = span > 0 ? std::clamp((t - stops[k - 1][0]) / span, 0.0, 1.0) : 0.0;
      for (int c = 0; c < 3; ++c)
        rgb[c] = stops[k - 1][c + 1] + s * (stops[k][c + 1] - stops[k - 1][c + 1]);
      return;
    }
  }
}

// Turbo-like rainbow for heights and unsigned errors.
void rainbow(double t, double rgb[3]) {
  static const std::vector<std::array<double, 4>> stops = {
      {0.00, 0.19, 0.07, 0.23}, {0.15, 0.27, 0.42, 0.93}, {0.35, 0.11, 0.81, 0.83},
      {0.50, 0.40, 0.98, 0.42}, {0.65, 0.88, 0.87, 0.21}, {0.82, 0.98, 0.49, 0.13},
      {1.00, 0.73, 0.09, 0.02}};
  interpolateStops(stops, t, rgb);
}

// Blue - white - red for signed errors.
void diverging(double t, double rgb[3]) {
  static const std::vector<std::array<double, 4>> stops = {
      {0.0, 0.23, 0.30, 0.75}, {0.5, 0.87, 0.87, 0.87}, {1.0, 0.71, 0.02, 0.15}};
  interpolateStops(stops, t, rgb);
}

void greys(double t, double rgb[3]) {
  const double v = 0.18 + 0.82 * t;
  rgb[0] = rgb[1] = rgb[2] = v;
}

std::string utf8(const QString& s) { return s.toUtf8().toStdString(); }

// Vertex cells for points 0, stride, 2*stride, ... < count, built directly (much faster than
// vtkVertexGlyphFilter for half a million points).
Ptr<vtkCellArray> vertexCells(vtkIdType count, vtkIdType stride) {
  const vtkIdType n = (count + stride - 1) / stride;
  auto offsets = make<vtkIdTypeArray>();
  offsets->SetNumberOfTuples(n + 1);
  auto connectivity = make<vtkIdTypeArray>();
  connectivity->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i * stride);
  }
  offsets->SetValue(n, n);
  auto cells = make<vtkCellArray>();
  cells->SetData(offsets.Get(), connectivity.Get());
  return cells;
}

Ptr<vtkPolyDataMapper> cloudMapper(vtkPolyData* poly) {
  auto mapper = make<vtkPolyDataMapper>();
  mapper->SetInputData(poly);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToMapScalars();
  return mapper;
}

// Joint chain without consecutive duplicates (the tube filter cannot orient zero-length links).
std::vector<Eigen::Vector3d> distinctChain(const std::vector<Eigen::Vector3d>& joints) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : joints) {
    if (!p.allFinite()) continue;
    if (out.empty() || (p - out.back()).norm() > 1e-6) out.push_back(p);
  }
  return out;
}

}  // namespace

struct SceneView::CloudEntry {
  Ptr<vtkPolyData> poly;
  Ptr<vtkPolyDataMapper> mapper;
  Ptr<vtkActor> actor;
  size_t organized_size = 0;      // cloud.size()
  std::vector<int> organized;     // vtk point id -> organized index
  std::vector<float> intensity;   // per vtk point
  std::vector<float> height;      // per vtk point: z
  std::vector<float> fit;         // per vtk point, empty without setCloudScalars
  Ptr<vtkPolyData> preview_poly;  // decimated, for interaction; null for small clouds
  Ptr<vtkPolyDataMapper> preview_mapper;
  QString fit_quantity;
  bool visible = true;
};

struct SceneView::Impl {
  Ptr<vtkGenericOpenGLRenderWindow> window;
  Ptr<vtkRenderer> renderer;
  Ptr<SceneInteractorStyle> style;
  Ptr<vtkOrientationMarkerWidget> marker_widget;
  Ptr<vtkAxesActor> marker_axes;
  Ptr<vtkScalarBarActor> scalar_bar;
  Ptr<vtkLookupTable> primary_lut;
  Ptr<vtkLookupTable> grey_lut;
  Ptr<vtkTextActor> frame_label;
  bool render_pending = false;
  bool preview_active = false;
  std::vector<unsigned long> style_observers;

  std::map<std::string, CloudEntry> clouds;
  struct FrameEntry {
    Ptr<vtkAxesActor> axes;
    Ptr<vtkTextActor> label;  // 2D overlay anchored at the origin: never hidden by geometry
    Eigen::Vector3d origin;
    double length;
  };
  std::map<std::string, FrameEntry> frames;
  struct GroupEntry {
    std::vector<Ptr<vtkActor>> actors;
  };
  std::map<std::string, GroupEntry> groups;
  std::map<std::string, Ptr<vtkActor>> markers;
  std::vector<Ptr<vtkActor>> robot, ghost;

  void add(vtkProp* prop) { renderer->AddViewProp(prop); }
  void remove(vtkProp* prop) { renderer->RemoveViewProp(prop); }

  // Tubes along the chain plus spheres at the joints.
  std::vector<Ptr<vtkActor>> makeRobot(const std::vector<Eigen::Vector3d>& joints, double radius,
                                       const QColor& link_color, const QColor& joint_color,
                                       double opacity) {
    std::vector<Ptr<vtkActor>> actors;
    const auto chain = distinctChain(joints);
    if (chain.empty()) return actors;
    if (radius <= 0) {
      double length = 0;
      for (size_t i = 1; i < chain.size(); ++i) length += (chain[i] - chain[i - 1]).norm();
      radius = std::clamp(0.025 * length, 2.0, 60.0);
    }
    auto points = make<vtkPoints>();
    for (const auto& p : chain) points->InsertNextPoint(p.x(), p.y(), p.z());
    if (chain.size() >= 2) {
      auto lines = make<vtkCellArray>();
      lines->InsertNextCell(static_cast<vtkIdType>(chain.size()));
      for (size_t i = 0; i < chain.size(); ++i) lines->InsertCellPoint(static_cast<vtkIdType>(i));
      auto poly = make<vtkPolyData>();
      poly->SetPoints(points);
      poly->SetLines(lines);
      auto tube = make<vtkTubeFilter>();
      tube->SetInputData(poly);
      tube->SetRadius(radius);
      tube->SetNumberOfSides(20);
      tube->CappingOn();
      tube->Update();
      auto out = make<vtkPolyData>();
      out->ShallowCopy(tube->GetOutput());
      auto links = actorFor(out);
      setColor(links, link_color, opacity);
      links->GetProperty()->SetSpecular(0.3);
      actors.push_back(links);
    }
    auto centres = make<vtkPolyData>();
    centres->SetPoints(points);
    auto sphere = make<vtkSphereSource>();
    sphere->SetRadius(radius * 1.45);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(14);
    auto glyph = make<vtkGlyph3D>();
    glyph->SetInputData(centres);
    glyph->SetSourceConnection(sphere->GetOutputPort());
    glyph->SetScaleModeToDataScalingOff();
    glyph->Update();
    auto out = make<vtkPolyData>();
    out->ShallowCopy(glyph->GetOutput());
    auto spheres = actorFor(out);
    setColor(spheres, joint_color, opacity);
    actors.push_back(spheres);
    return actors;
  }
};

SceneView::SceneView(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  qRegisterMetaType<Eigen::Vector3d>("Eigen::Vector3d");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  vtk_widget_ = new QVTKOpenGLNativeWidget(this);
  layout->addWidget(vtk_widget_);
  setMinimumSize(200, 150);

  auto& d = *impl_;
  d.window = make<vtkGenericOpenGLRenderWindow>();
  vtk_widget_->setRenderWindow(d.window);
  d.renderer = make<vtkRenderer>();
  d.window->AddRenderer(d.renderer);
  setGradientBackground(true);

  d.style = make<SceneInteractorStyle>();
  d.style->on_fit = [this] { viewFit(); };
  d.style->SetDefaultRenderer(d.renderer);
  d.window->GetInteractor()->SetInteractorStyle(d.style);
  d.style_observers.push_back(d.style->AddObserver(vtkCommand::StartInteractionEvent, this,
                                                   &SceneView::beginInteractivePreview));
  d.style_observers.push_back(d.style->AddObserver(vtkCommand::EndInteractionEvent, this,
                                                   &SceneView::endInteractivePreview));

  d.marker_axes = make<vtkAxesActor>();
  d.marker_widget = make<vtkOrientationMarkerWidget>();
  d.marker_widget->SetOrientationMarker(d.marker_axes);
  d.marker_widget->SetInteractor(d.window->GetInteractor());
  d.marker_widget->SetViewport(0.0, 0.0, 0.16, 0.2);
  d.marker_widget->SetEnabled(1);
  d.marker_widget->InteractiveOff();

  d.primary_lut = make<vtkLookupTable>();
  d.grey_lut = make<vtkLookupTable>();
  fillLut(d.grey_lut, greys);
  d.scalar_bar = make<vtkScalarBarActor>();
  d.scalar_bar->SetLookupTable(d.primary_lut);
  d.scalar_bar->SetNumberOfLabels(5);
  d.scalar_bar->SetLabelFormat("%-#6.4g");
  d.scalar_bar->SetMaximumWidthInPixels(150);
  d.scalar_bar->SetPosition(0.84, 0.1);
  d.scalar_bar->SetWidth(0.14);
  d.scalar_bar->SetHeight(0.78);
  d.scalar_bar->SetBarRatio(0.22);
  d.scalar_bar->SetVerticalTitleSeparation(8);
  d.scalar_bar->UnconstrainedFontSizeOn();
  d.scalar_bar->GetTitleTextProperty()->SetFontSize(13);
  d.scalar_bar->GetTitleTextProperty()->ItalicOff();
  d.scalar_bar->GetTitleTextProperty()->ShadowOff();
  d.scalar_bar->GetLabelTextProperty()->SetFontSize(12);
  d.scalar_bar->GetLabelTextProperty()->ItalicOff();
  d.scalar_bar->GetLabelTextProperty()->ShadowOff();
  d.scalar_bar->VisibilityOff();
  d.renderer->AddViewProp(d.scalar_bar);

  d.frame_label = make<vtkTextActor>();
  d.frame_label->GetTextProperty()->SetFontSize(13);
  d.frame_label->GetTextProperty()->SetColor(0.85, 0.85, 0.85);
  d.frame_label->GetTextProperty()->SetJustificationToLeft();
  d.frame_label->GetTextProperty()->SetVerticalJustificationToTop();
  d.frame_label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  d.frame_label->SetPosition(0.012, 0.985);  // top left; the orientation marker is bottom left
  d.renderer->AddViewProp(d.frame_label);
  setDisplayFrameName(display_frame_);

  vtk_widget_->installEventFilter(this);
  viewIsometric();
  camera_fitted_ = false;
}

SceneView::~SceneView() {
  for (unsigned long id : impl_->style_observers) impl_->style->RemoveObserver(id);
  impl_->style->on_fit = nullptr;
  if (impl_->marker_widget) impl_->marker_widget->SetEnabled(0);
}

void SceneView::beginInteractivePreview() {
  for (auto& [name, e] : impl_->clouds)
    if (e.preview_mapper) e.actor->SetMapper(e.preview_mapper);
  impl_->preview_active = true;
}

void SceneView::endInteractivePreview() {
  for (auto& [name, e] : impl_->clouds) e.actor->SetMapper(e.mapper);
  impl_->preview_active = false;
}

bool SceneView::interactivePreviewActive() const { return impl_->preview_active; }

vtkRenderer* SceneView::renderer() const { return impl_->renderer; }
vtkGenericOpenGLRenderWindow* SceneView::renderWindow() const { return impl_->window; }

int SceneView::sceneActorCount() const {
  return impl_->renderer->GetViewProps()->GetNumberOfItems();
}

// ---------------------------------------------------------------------------------------------
// Clouds

void SceneView::setCloud(const std::string& name, const stria::OrganizedCloud& cloud) {
  auto& d = *impl_;
  removeCloud(name);
  CloudEntry e;
  e.organized_size = cloud.xyz.size();
  const size_t n = cloud.xyz.size();
  const bool has_intensity = cloud.intensity.size() == n;
  size_t valid = 0;
  for (size_t i = 0; i < n; ++i)
    if (cloud.xyz[i].allFinite()) ++valid;
  e.organized.reserve(valid);
  e.intensity.reserve(valid);
  e.height.reserve(valid);
  auto coords = make<vtkFloatArray>();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(static_cast<vtkIdType>(valid));
  float* c = coords->GetPointer(0);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = cloud.xyz[i];
    if (!p.allFinite()) continue;
    *c++ = p.x();
    *c++ = p.y();
    *c++ = p.z();
    e.organized.push_back(static_cast<int>(i));
    e.intensity.push_back(has_intensity ? cloud.intensity[i] : 0.0f);
    e.height.push_back(p.z());
  }
  auto points = make<vtkPoints>();
  points->SetData(coords);
  const auto count = static_cast<vtkIdType>(valid);
  e.poly = make<vtkPolyData>();
  e.poly->SetPoints(points);
  e.poly->SetVerts(vertexCells(count, 1));
  e.mapper = cloudMapper(e.poly);
  // A decimated copy (same points and scalars, every k-th vertex) drawn while the camera moves,
  // so rotating stays fluid on software OpenGL too.
  if (count > kPointBudget) {
    e.preview_poly = make<vtkPolyData>();
    e.preview_poly->SetPoints(points);
    e.preview_poly->SetVerts(vertexCells(count, (count + kPointBudget - 1) / kPointBudget));
    e.preview_mapper = cloudMapper(e.preview_poly);
  }
  e.actor = make<vtkActor>();
  e.actor->SetMapper(e.mapper);
  e.actor->GetProperty()->SetPointSize(static_cast<float>(kPointSize));
  e.actor->GetProperty()->SetRepresentationToPoints();
  e.actor->GetProperty()->LightingOff();
  d.add(e.actor);
  d.clouds.emplace(name, std::move(e));
  updateColoring();
  contentAdded();
}

void SceneView::removeCloud(const std::string& name) {
  auto& d = *impl_;
  auto it = d.clouds.find(name);
  if (it == d.clouds.end()) return;
  d.remove(it->second.actor);
  d.clouds.erase(it);
  updateColoring();
  requestRender();
}

void SceneView::setCloudScalars(const std::string& name, std::vector<float> scalars,
                                const QString& quantity) {
  auto it = impl_->clouds.find(name);
  if (it == impl_->clouds.end())
    throw std::invalid_argument("SceneView::setCloudScalars: no cloud named '" + name + "'");
  CloudEntry& e = it->second;
  if (scalars.size() != e.organized_size)
    throw std::invalid_argument("SceneView::setCloudScalars: cloud '" + name + "' has " +
                                std::to_string(e.organized_size) + " points (organized), got " +
                                std::to_string(scalars.size()) + " scalars");
  e.fit.resize(e.organized.size());
  for (size_t k = 0; k < e.organized.size(); ++k) e.fit[k] = scalars[e.organized[k]];
  e.fit_quantity = quantity;
  updateColoring();
  requestRender();
}

void SceneView::setCloudVisible(const std::string& name, bool visible) {
  auto it = impl_->clouds.find(name);
  if (it == impl_->clouds.end()) return;
  it->second.visible = visible;
  it->second.actor->SetVisibility(visible);
  updateColoring();
  requestRender();
}

bool SceneView::hasCloud(const std::string& name) const { return impl_->clouds.count(name) > 0; }

std::vector<std::string> SceneView::cloudNames() const {
  std::vector<std::string> names;
  for (const auto& [name, e] : impl_->clouds) names.push_back(name);
  return names;
}

int SceneView::renderedPointCount(const std::string& name) const {
  auto it = impl_->clouds.find(name);
  return it == impl_->clouds.end() ? 0 : static_cast<int>(it->second.organized.size());
}

void SceneView::setCloudColoring(CloudColoring coloring) {
  coloring_ = coloring;
  updateColoring();
  requestRender();
}

void SceneView::updateColoring() {
  auto& d = *impl_;
  // Which values each cloud shows, and whether it uses the primary (coloured) map.
  std::vector<const std::vector<float>*> primary_sets;
  QString fit_quantity;
  bool any_fit = false;
  for (auto& [name, e] : d.clouds)
    if (e.visible && !e.fit.empty()) {
      any_fit = true;
      if (fit_quantity.isEmpty()) fit_quantity = e.fit_quantity;
    }
  const CloudColoring effective =
      coloring_ == CloudColoring::FitError && !any_fit ? CloudColoring::Intensity : coloring_;
  auto valuesOf = [&](const CloudEntry& e) -> const std::vector<float>& {
    switch (effective) {
      case CloudColoring::Height:
        return e.height;
      case CloudColoring::FitError:
        return e.fit.empty() ? e.intensity : e.fit;
      case CloudColoring::Intensity:
        break;
    }
    return e.intensity;
  };
  for (auto& [name, e] : d.clouds)
    if (e.visible && (effective != CloudColoring::FitError || !e.fit.empty()))
      primary_sets.push_back(&valuesOf(e));

  std::pair<double, double> range{0, 0};
  switch (effective) {
    case CloudColoring::Intensity:
      range = robustRange(primary_sets, 0.01, 0.99);
      fillLut(d.primary_lut, greys);
      color_quantity_ = tr("Intensity (DN)");
      break;
    case CloudColoring::Height:
      range = robustRange(primary_sets, 0.005, 0.995);
      fillLut(d.primary_lut, rainbow);
      color_quantity_ = tr("Height z in %1 (mm)").arg(QString::fromStdString(display_frame_));
      break;
    case CloudColoring::FitError: {
      range = robustRange(primary_sets, 0.01, 0.99);
      if (range.first < 0 && range.second > 0) {
        const double m = std::max(-range.first, range.second);
        range = {-m, m};
        fillLut(d.primary_lut, diverging);
      } else {
        fillLut(d.primary_lut, rainbow);
      }
      color_quantity_ = fit_quantity.isEmpty() ? tr("Fit error (mm)") : fit_quantity;
      break;
    }
  }
  d.primary_lut->SetTableRange(range.first, range.second);
  color_range_ = primary_sets.empty() ? std::pair<double, double>{0, 0} : range;
  if (primary_sets.empty()) color_quantity_.clear();

  // Clouds falling back to intensity in FitError mode are drawn grey on their own range.
  std::vector<const std::vector<float>*> fallback_sets;
  for (auto& [name, e] : d.clouds)
    if (e.visible && effective == CloudColoring::FitError && e.fit.empty())
      fallback_sets.push_back(&e.intensity);
  const auto fallback_range = robustRange(fallback_sets, 0.01, 0.99);
  d.grey_lut->SetTableRange(fallback_range.first, fallback_range.second);

  for (auto& [name, e] : d.clouds) {
    const bool fallback = effective == CloudColoring::FitError && e.fit.empty();
    const std::vector<float>& values = valuesOf(e);
    auto scalars = make<vtkFloatArray>();
    scalars->SetName("scalars");
    scalars->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    if (!values.empty()) std::memcpy(scalars->GetPointer(0), values.data(), values.size() * 4);
    vtkLookupTable* lut = fallback ? d.grey_lut.Get() : d.primary_lut.Get();
    for (vtkPolyDataMapper* mapper : {e.mapper.Get(), e.preview_mapper.Get()}) {
      if (!mapper) continue;
      mapper->GetInput()->GetPointData()->SetScalars(scalars);
      mapper->SetLookupTable(lut);
      mapper->UseLookupTableScalarRangeOn();
      mapper->ScalarVisibilityOn();
      mapper->Modified();
    }
  }
  d.scalar_bar->SetTitle(utf8(color_quantity_).c_str());
  d.scalar_bar->SetVisibility(!primary_sets.empty());
  d.scalar_bar->Modified();
}

// ---------------------------------------------------------------------------------------------
// Frames, groups, robot, markers

void SceneView::setFrame(const std::string& name, const Eigen::Isometry3d& T_display_frame,
                         double axis_length_mm) {
  auto& d = *impl_;
  removeFrame(name);
  Impl::FrameEntry f;
  f.length = axis_length_mm > 0 ? axis_length_mm : 50;
  f.origin = T_display_frame.translation();
  f.axes = make<vtkAxesActor>();
  f.axes->SetTotalLength(f.length, f.length, f.length);
  f.axes->SetShaftTypeToCylinder();
  f.axes->SetCylinderRadius(0.025);
  f.axes->SetConeRadius(0.3);
  f.axes->SetNormalizedTipLength(0.18, 0.18, 0.18);
  f.axes->SetNormalizedShaftLength(0.82, 0.82, 0.82);
  f.axes->AxisLabelsOff();
  auto m = make<vtkMatrix4x4>();
  const Eigen::Matrix4d T = T_display_frame.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, T(r, c));
  f.axes->SetUserMatrix(m);
  auto anchor = make<vtkCoordinate>();
  anchor->SetCoordinateSystemToWorld();
  anchor->SetValue(f.origin.x(), f.origin.y(), f.origin.z());
  f.label = make<vtkTextActor>();
  f.label->SetInput(name.c_str());
  f.label->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  f.label->GetPositionCoordinate()->SetReferenceCoordinate(anchor);
  f.label->GetPositionCoordinate()->SetValue(6, 6);
  f.label->GetTextProperty()->SetFontSize(15);
  f.label->GetTextProperty()->SetColor(1.0, 1.0, 0.85);
  f.label->GetTextProperty()->BoldOn();
  f.label->GetTextProperty()->ShadowOn();
  d.add(f.axes);
  d.add(f.label);
  d.frames.emplace(name, f);
  contentAdded();
}

void SceneView::removeFrame(const std::string& name) {
  auto& d = *impl_;
  auto it = d.frames.find(name);
  if (it == d.frames.end()) return;
  d.remove(it->second.axes);
  d.remove(it->second.label);
  d.frames.erase(it);
  requestRender();
}

bool SceneView::hasFrame(const std::string& name) const { return impl_->frames.count(name) > 0; }

void SceneView::setPlanes(const std::string& group, const std::vector<Quad>& quads) {
  auto& d = *impl_;
  removeGroup(group);
  Impl::GroupEntry g;
  for (const Quad& q : quads) {
    bool finite = true;
    for (const auto& p : q.corners) finite = finite && p.allFinite();
    if (!finite) continue;
    auto points = make<vtkPoints>();
    for (const auto& p : q.corners) points->InsertNextPoint(p.x(), p.y(), p.z());
    auto polys = make<vtkCellArray>();
    const vtkIdType ids[4] = {0, 1, 2, 3};
    polys->InsertNextCell(4, ids);
    auto poly = make<vtkPolyData>();
    poly->SetPoints(points);
    poly->SetPolys(polys);
    auto fill = actorFor(poly);
    setColor(fill, q.color, std::clamp(q.opacity, 0.0, 1.0));
    setFlat(fill);
    fill->PickableOff();
    g.actors.push_back(fill);
    // The outline, more opaque, so the plane's extent reads when seen edge-on.
    auto loop = make<vtkCellArray>();
    const vtkIdType loop_ids[5] = {0, 1, 2, 3, 0};
    loop->InsertNextCell(5, loop_ids);
    auto edge_poly = make<vtkPolyData>();
    edge_poly->SetPoints(points);
    edge_poly->SetLines(loop);
    auto edge = actorFor(edge_poly);
    setColor(edge, q.color, std::clamp(q.opacity * 2.5, 0.3, 1.0));
    setFlat(edge);
    edge->GetProperty()->SetLineWidth(1.5f);
    edge->PickableOff();
    g.actors.push_back(edge);
  }
  for (auto& a : g.actors) d.add(a);
  d.groups.emplace(group, std::move(g));
  contentAdded();
}

void SceneView::setLine(const std::string& name, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const QColor& color, double width_px) {
  auto& d = *impl_;
  removeGroup(name);
  Impl::GroupEntry g;
  if (a.allFinite() && b.allFinite()) {
    auto points = make<vtkPoints>();
    points->InsertNextPoint(a.x(), a.y(), a.z());
    points->InsertNextPoint(b.x(), b.y(), b.z());
    auto lines = make<vtkCellArray>();
    const vtkIdType ids[2] = {0, 1};
    lines->InsertNextCell(2, ids);
    auto poly = make<vtkPolyData>();
    poly->SetPoints(points);
    poly->SetLines(lines);
    auto actor = actorFor(poly);
    setColor(actor, color);
    setFlat(actor);
    actor->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, width_px)));
    actor->PickableOff();
    g.actors.push_back(actor);
    d.add(actor);
  }
  d.groups.emplace(name, std::move(g));
  contentAdded();
}

void SceneView::removeGroup(const std::string& name) {
  auto& d = *impl_;
  auto it = d.groups.find(name);
  if (it == d.groups.end()) return;
  for (auto& a : it->second.actors) d.remove(a);
  d.groups.erase(it);
  requestRender();
}

bool SceneView::hasGroup(const std::string& name) const { return impl_->groups.count(name) > 0; }

void SceneView::setRobotLinks(const std::vector<Eigen::Vector3d>& joint_positions,
                              double link_radius_mm) {
  auto& d = *impl_;
  clearRobotLinks();
  d.robot = d.makeRobot(joint_positions, link_radius_mm, QColor(240, 130, 20),
                        QColor(150, 150, 155), 1.0);
  for (auto& a : d.robot) d.add(a);
  contentAdded();
}

void SceneView::clearRobotLinks() {
  for (auto& a : impl_->robot) impl_->remove(a);
  impl_->robot.clear();
  requestRender();
}

void SceneView::setRobotGhost(const std::vector<Eigen::Vector3d>& joint_positions,
                              double link_radius_mm) {
  auto& d = *impl_;
  clearRobotGhost();
  d.ghost =
      d.makeRobot(joint_positions, link_radius_mm, QColor(90, 200, 255), QColor(90, 200, 255), 0.3);
  for (auto& a : d.ghost) {
    a->PickableOff();
    d.add(a);
  }
  contentAdded();
}

void SceneView::clearRobotGhost() {
  for (auto& a : impl_->ghost) impl_->remove(a);
  impl_->ghost.clear();
  requestRender();
}

bool SceneView::hasRobot() const { return !impl_->robot.empty(); }
bool SceneView::hasRobotGhost() const { return !impl_->ghost.empty(); }

void SceneView::setMarker(const std::string& name, const Eigen::Vector3d& position,
                          const QColor& color, double radius_mm) {
  auto& d = *impl_;
  removeMarker(name);
  auto sphere = make<vtkSphereSource>();
  sphere->SetCenter(position.x(), position.y(), position.z());
  sphere->SetRadius(radius_mm > 0 ? radius_mm : 3);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  auto poly = make<vtkPolyData>();
  poly->ShallowCopy(sphere->GetOutput());
  auto actor = actorFor(poly);
  setColor(actor, color);
  actor->PickableOff();
  d.add(actor);
  d.markers.emplace(name, actor);
  contentAdded();
}

void SceneView::removeMarker(const std::string& name) {
  auto& d = *impl_;
  auto it = d.markers.find(name);
  if (it == d.markers.end()) return;
  d.remove(it->second);
  d.markers.erase(it);
  requestRender();
}

bool SceneView::hasMarker(const std::string& name) const { return impl_->markers.count(name) > 0; }

void SceneView::clearScene() {
  for (const auto& name : cloudNames()) removeCloud(name);
  while (!impl_->frames.empty()) removeFrame(impl_->frames.begin()->first);
  while (!impl_->groups.empty()) removeGroup(impl_->groups.begin()->first);
  while (!impl_->markers.empty()) removeMarker(impl_->markers.begin()->first);
  clearRobotLinks();
  clearRobotGhost();
  camera_fitted_ = false;
}

void SceneView::contentAdded() {
  // The first content frames itself; later additions keep the user's camera.
  if (!camera_fitted_) {
    viewFit();
    return;
  }
  impl_->renderer->ResetCameraClippingRange();
  requestRender();
}

// ---------------------------------------------------------------------------------------------
// Picking

namespace {

struct Projector {
  Eigen::Matrix4d M;  // world -> clip
  double width = 0, height = 0;
  Eigen::Vector3d camera_position, view_direction;
  bool parallel = false;
  double view_angle_rad = 0, parallel_scale = 1;

  Projector(vtkRenderer* renderer) {
    vtkCamera* cam = renderer->GetActiveCamera();
    const int* size = renderer->GetSize();
    width = size[0];
    height = size[1];
    const double aspect = renderer->GetTiledAspectRatio();
    vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) M(r, c) = m->GetElement(r, c);
    double pos[3], dir[3];
    cam->GetPosition(pos);
    cam->GetDirectionOfProjection(dir);
    camera_position = Eigen::Vector3d(pos[0], pos[1], pos[2]);
    view_direction = Eigen::Vector3d(dir[0], dir[1], dir[2]).normalized();
    parallel = cam->GetParallelProjection() != 0;
    view_angle_rad = cam->GetViewAngle() * EIGEN_PI / 180.0;
    parallel_scale = cam->GetParallelScale();
  }

  // Display coordinates (device pixels, origin bottom left, continuous); false behind the camera.
  bool toDisplay(const Eigen::Vector3d& p, double& dx, double& dy) const {
    const Eigen::Vector4d clip = M * p.homogeneous();
    if (clip.w() <= 1e-12) return false;
    dx = (clip.x() / clip.w() + 1.0) * 0.5 * width;
    dy = (clip.y() / clip.w() + 1.0) * 0.5 * height;
    return true;
  }

  // World size of one pixel at view depth `depth`.
  double pixelSize(double depth) const {
    if (height <= 0) return 1;
    return parallel ? 2 * parallel_scale / height
                    : 2 * depth * std::tan(view_angle_rad / 2) / height;
  }
};

}  // namespace

QPoint SceneView::projectToWidget(const Eigen::Vector3d& p) const {
  const Projector proj(impl_->renderer);
  double dx = 0, dy = 0;
  if (!proj.toDisplay(p, dx, dy)) return QPoint(-1, -1);
  const double dpr = vtk_widget_->devicePixelRatioF();
  return QPoint(static_cast<int>(std::floor(dx / dpr)),
                static_cast<int>(std::floor((proj.height - dy) / dpr)));
}

std::optional<std::pair<std::string, int>> SceneView::pickAt(QPoint widget_pos) const {
  const Projector proj(impl_->renderer);
  if (proj.width <= 0 || proj.height <= 0) return std::nullopt;
  const double dpr = vtk_widget_->devicePixelRatioF();
  const double cx = (widget_pos.x() + 0.5) * dpr;
  const double cy = proj.height - (widget_pos.y() + 0.5) * dpr;
  const double radius = std::max(1, pick_tolerance_px_) * dpr;
  const double r2 = radius * radius;

  struct Candidate {
    const std::string* cloud;
    int id;
    double pixel_d2, depth;
  };
  std::vector<Candidate> candidates;
  const Eigen::Matrix4d& M = proj.M;
  for (const auto& [name, e] : impl_->clouds) {
    if (!e.visible) continue;
    auto* coords = vtkFloatArray::SafeDownCast(e.poly->GetPoints()->GetData());
    if (!coords) continue;
    const float* c = coords->GetPointer(0);
    const int n = static_cast<int>(e.organized.size());
    for (int i = 0; i < n; ++i) {
      const double x = c[3 * i], y = c[3 * i + 1], z = c[3 * i + 2];
      const double w = M(3, 0) * x + M(3, 1) * y + M(3, 2) * z + M(3, 3);
      if (w <= 1e-12) continue;
      const double px =
          ((M(0, 0) * x + M(0, 1) * y + M(0, 2) * z + M(0, 3)) / w + 1.0) * 0.5 * proj.width;
      const double ddx = px - cx;
      if (ddx * ddx > r2) continue;
      const double py =
          ((M(1, 0) * x + M(1, 1) * y + M(1, 2) * z + M(1, 3)) / w + 1.0) * 0.5 * proj.height;
      const double ddy = py - cy;
      const double d2 = ddx * ddx + ddy * ddy;
      if (d2 > r2) continue;
      const double ndc_z = (M(2, 0) * x + M(2, 1) * y + M(2, 2) * z + M(2, 3)) / w;
      if (ndc_z < -1.0 || ndc_z > 1.0) continue;  // clipped away: not drawn
      const double depth =
          (Eigen::Vector3d(x, y, z) - proj.camera_position).dot(proj.view_direction);
      candidates.push_back({&name, i, d2, depth});
    }
  }
  if (candidates.empty()) return std::nullopt;
  // The front-most surface under the cursor: candidates within a few pixel widths (in depth) of
  // the nearest one; among them the one closest to the cursor.
  double front = std::numeric_limits<double>::infinity();
  for (const auto& c : candidates) front = std::min(front, c.depth);
  const double band = proj.pixelSize(std::max(front, 0.0)) * (2 * radius + kPointSize);
  const Candidate* best = nullptr;
  for (const auto& c : candidates) {
    if (c.depth > front + band) continue;
    if (!best || c.pixel_d2 < best->pixel_d2 ||
        (c.pixel_d2 == best->pixel_d2 && c.depth < best->depth))
      best = &c;
  }
  const CloudEntry& e = impl_->clouds.at(*best->cloud);
  return std::make_pair(*best->cloud, e.organized[static_cast<size_t>(best->id)]);
}

bool SceneView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == vtk_widget_ && picking_enabled_) {
    switch (event->type()) {
      case QEvent::MouseButtonPress: {
        auto* me = static_cast<QMouseEvent*>(event);
        press_active_ = me->button() == Qt::LeftButton;
        press_moved_ = false;
        press_pos_ = me->pos();
        break;
      }
      case QEvent::MouseMove: {
        auto* me = static_cast<QMouseEvent*>(event);
        if (press_active_ && (me->pos() - press_pos_).manhattanLength() > 4) press_moved_ = true;
        break;
      }
      case QEvent::MouseButtonRelease: {
        auto* me = static_cast<QMouseEvent*>(event);
        if (me->button() == Qt::LeftButton && press_active_ && !press_moved_ &&
            (me->pos() - press_pos_).manhattanLength() <= 4) {
          press_active_ = false;
          if (auto hit = pickAt(me->pos())) {
            const CloudEntry& e = impl_->clouds.at(hit->first);
            // organized index -> vtk id via binary search (organized is increasing)
            const auto pos = std::lower_bound(e.organized.begin(), e.organized.end(), hit->second);
            const vtkIdType id = static_cast<vtkIdType>(pos - e.organized.begin());
            double p[3];
            e.poly->GetPoint(id, p);
            emit pointPicked(QString::fromStdString(hit->first), hit->second,
                             Eigen::Vector3d(p[0], p[1], p[2]));
          }
        }
        press_active_ = false;
        break;
      }
      default:
        break;
    }
  }
  return QWidget::eventFilter(watched, event);
}

// ---------------------------------------------------------------------------------------------
// Camera

void SceneView::viewFit() {
  auto& d = *impl_;
  double b[6] = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                 std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                 std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  auto grow = [&](const double* pb) {
    if (!pb || pb[0] > pb[1]) return;
    for (int k = 0; k < 3; ++k) {
      b[2 * k] = std::min(b[2 * k], pb[2 * k]);
      b[2 * k + 1] = std::max(b[2 * k + 1], pb[2 * k + 1]);
    }
  };
  bool any = false;
  // Scene content only: 3D actors (text labels and 2D overlays have no meaningful bounds).
  for (const auto& [name, e] : d.clouds)
    if (e.visible && !e.organized.empty()) {
      grow(e.actor->GetBounds());
      any = true;
    }
  for (const auto& [name, f] : d.frames) {
    grow(f.axes->GetBounds());
    any = true;
  }
  auto growActors = [&](const std::vector<Ptr<vtkActor>>& actors) {
    for (const auto& a : actors)
      if (a->GetVisibility()) {
        grow(a->GetBounds());
        any = true;
      }
  };
  for (const auto& [name, g] : d.groups) growActors(g.actors);
  growActors(d.robot);
  growActors(d.ghost);
  for (const auto& [name, m] : d.markers) {
    grow(m->GetBounds());
    any = true;
  }
  if (any && b[0] <= b[1]) {
    // Pad degenerate (flat) boxes so the camera distance stays sensible.
    double extent = std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4], 1.0});
    for (int k = 0; k < 3; ++k)
      if (b[2 * k + 1] - b[2 * k] < 1e-3 * extent) {
        b[2 * k] -= 0.5e-3 * extent;
        b[2 * k + 1] += 0.5e-3 * extent;
      }
    d.renderer->ResetCamera(b);
    camera_fitted_ = true;
  } else {
    d.renderer->ResetCamera(-100, 100, -100, 100, -100, 100);
  }
  d.renderer->ResetCameraClippingRange();
  requestRender();
}

namespace {

void orient(vtkRenderer* renderer, const Eigen::Vector3d& direction, const Eigen::Vector3d& up) {
  vtkCamera* cam = renderer->GetActiveCamera();
  double f[3];
  cam->GetFocalPoint(f);
  const double distance = std::max(cam->GetDistance(), 1.0);
  const Eigen::Vector3d focal(f[0], f[1], f[2]);
  const Eigen::Vector3d pos = focal - distance * direction.normalized();
  cam->SetPosition(pos.x(), pos.y(), pos.z());
  cam->SetFocalPoint(focal.x(), focal.y(), focal.z());
  cam->SetViewUp(up.x(), up.y(), up.z());
  cam->OrthogonalizeViewUp();
}

}  // namespace

void SceneView::viewFront() {
  orient(impl_->renderer, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  viewFit();
}

void SceneView::viewTop() {
  orient(impl_->renderer, -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY());
  viewFit();
}

void SceneView::viewFromCamera() {
  orient(impl_->renderer, Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY());
  viewFit();
}

void SceneView::viewIsometric() {
  orient(impl_->renderer, Eigen::Vector3d(-1, 1, -0.8), Eigen::Vector3d::UnitZ());
  viewFit();
}

void SceneView::setDisplayFrameName(const std::string& name) {
  display_frame_ = name;
  impl_->frame_label->SetInput(
      utf8(tr("Display frame: %1").arg(QString::fromStdString(name))).c_str());
  impl_->frame_label->SetVisibility(!name.empty());
  if (coloring_ == CloudColoring::Height) updateColoring();
  requestRender();
}

// ---------------------------------------------------------------------------------------------
// Look and rendering

void SceneView::setGradientBackground(bool on) {
  auto& r = *impl_->renderer;
  r.SetBackground(0.13, 0.135, 0.145);  // bottom (or the flat colour)
  r.SetBackground2(0.34, 0.35, 0.37);   // top
  r.SetGradientBackground(on);
  requestRender();
}

void SceneView::setOrientationMarkerVisible(bool visible) {
  impl_->marker_widget->SetEnabled(visible ? 1 : 0);
  if (visible) impl_->marker_widget->InteractiveOff();
  requestRender();
}

void SceneView::requestRender() {
  // Coalesce: many scene edits in one event-loop pass give one render.
  if (impl_->render_pending) return;
  impl_->render_pending = true;
  QTimer::singleShot(0, this, [this] {
    if (impl_->render_pending) render();
  });
}

void SceneView::render() {
  impl_->render_pending = false;
  impl_->renderer->ResetCameraClippingRange();
  impl_->window->Render();
}

QImage SceneView::renderToImage() {
  // No GL context until the widget has been shown and initialised: nothing to read.
  if (!impl_->window->GetReadyForRendering()) return QImage();
  render();
  auto grab = make<vtkWindowToImageFilter>();
  grab->SetInput(impl_->window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] <= 0 || dims[1] <= 0) return QImage();
  auto* data = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!data || data->GetNumberOfComponents() != 3) return QImage();
  QImage out(dims[0], dims[1], QImage::Format_RGB888);
  const unsigned char* src = data->GetPointer(0);
  for (int y = 0; y < dims[1]; ++y)  // VTK rows go bottom-up
    std::memcpy(out.scanLine(dims[1] - 1 - y), src + static_cast<size_t>(y) * dims[0] * 3,
                static_cast<size_t>(dims[0]) * 3);
  return out;
}

}  // namespace stria::widgets
