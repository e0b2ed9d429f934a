// SceneView: rendering, picking (organized indices with NaNs), frames, colouring, camera presets.
// Needs a real X server (xvfb-run); the offscreen Qt platform does not render VTK.
#include <gtest/gtest.h>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <QElapsedTimer>
#include <QTest>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "gui/gui_test_support.h"
#include "widgets/scene_view.h"

namespace stria::widgets {
namespace {

using stria::test::nonBackgroundPixels;
using stria::test::waitUntil;

// Shows the view and waits until VTK has a GL context and a sized render window.
void showAndWait(SceneView& view, int w = 800, int h = 600) {
  view.resize(w, h);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  ASSERT_TRUE(waitUntil([&] {
    const int* size = view.renderWindow()->GetSize();
    return size[0] >= w * 0.9 && size[1] >= h * 0.9 && view.renderWindow()->GetReadyForRendering();
  }));
  view.render();
  QCoreApplication::processEvents();
}

// A view whose empty scene is a single colour: flat background, no marker, no frame label.
void makePlain(SceneView& view) {
  view.setGradientBackground(false);
  view.setOrientationMarkerVisible(false);
  view.setDisplayFrameName("");
}

int differingPixels(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return std::numeric_limits<int>::max();
  int count = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.pixel(x, y) != b.pixel(x, y)) ++count;
  return count;
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();

// A tilted grid cloud in the z ~ height plane, spacing `step` mm, with NaN holes: every 7th
// point and the whole of row 3 (so vtk point ids and organized indices differ).
OrganizedCloud gridCloud(int width, int height, double step, double z0 = 0,
                         bool with_holes = true) {
  OrganizedCloud cloud(width, height, "base");
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const size_t i = cloud.index(r, c);
      const bool hole = with_holes && (i % 7 == 3 || r == 3);
      const float x = static_cast<float>((c - width / 2.0) * step);
      const float y = static_cast<float>((r - height / 2.0) * step);
      cloud.xyz[i] = hole ? Eigen::Vector3f(kNaN, kNaN, kNaN)
                          : Eigen::Vector3f(x, y, static_cast<float>(z0 + 0.2 * x + 0.3 * y));
      cloud.intensity[i] = hole ? 0.f : static_cast<float>(40 + 200.0 * c / width);
      cloud.quality[i] = hole ? 0.f : 1.f;
    }
  return cloud;
}

Eigen::Vector3d point(const OrganizedCloud& cloud, size_t i) { return cloud.xyz[i].cast<double>(); }

TEST(SceneView, EmptyPlainSceneIsOneColourAndCloudRendersPoints) {
  SceneView view;
  makePlain(view);
  showAndWait(view);
  const QImage empty = view.renderToImage();
  ASSERT_FALSE(empty.isNull());
  EXPECT_EQ(empty.width(), view.renderWindow()->GetSize()[0]);
  EXPECT_EQ(nonBackgroundPixels(empty), 0);

  const OrganizedCloud cloud = gridCloud(60, 40, 3.0);
  view.setCloud("scan", cloud);
  EXPECT_TRUE(view.hasCloud("scan"));
  EXPECT_EQ(view.renderedPointCount("scan"), static_cast<int>(cloud.validCount()));
  view.viewTop();
  const QImage with_cloud = view.renderToImage();
  const int drawn = nonBackgroundPixels(with_cloud);
  // At least one pixel per valid point (they are several pixels apart), plus the scalar bar.
  EXPECT_GT(drawn, static_cast<int>(cloud.validCount()));
  // The projected centre point is drawn (not the background colour).
  const size_t centre = cloud.index(20, 31);
  ASSERT_TRUE(cloud.valid(centre));
  const QPoint c = view.projectToWidget(point(cloud, centre));
  EXPECT_NE(with_cloud.pixel(c), with_cloud.pixel(0, 0));

  view.removeCloud("scan");
  EXPECT_FALSE(view.hasCloud("scan"));
  EXPECT_EQ(nonBackgroundPixels(view.renderToImage()), 0);
}

TEST(SceneView, ContentSetBeforeShowRendersOnceShown) {
  SceneView view;
  makePlain(view);
  const OrganizedCloud cloud = gridCloud(30, 20, 5.0);
  view.setCloud("scan", cloud);
  view.setFrame("base", Eigen::Isometry3d::Identity(), 30);
  QCoreApplication::processEvents();  // the deferred render must not touch GL yet
  EXPECT_TRUE(view.renderToImage().isNull());
  showAndWait(view);
  const QImage image = view.renderToImage();
  ASSERT_FALSE(image.isNull());
  EXPECT_GT(nonBackgroundPixels(image), static_cast<int>(cloud.validCount()));
}

TEST(SceneView, ProjectToWidgetAgreesWithVtk) {
  SceneView view;
  showAndWait(view, 640, 480);
  view.setCloud("scan", gridCloud(20, 20, 5.0));
  view.viewIsometric();
  view.render();
  const Eigen::Vector3d p(12.0, -7.0, 3.0);
  vtkRenderer* ren = view.renderer();
  ren->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  ren->WorldToDisplay();
  double d[3];
  ren->GetDisplayPoint(d);
  const QPoint w = view.projectToWidget(p);
  const double dpr = view.vtkWidget()->devicePixelRatioF();
  EXPECT_NEAR(w.x(), d[0] / dpr, 1.0);
  EXPECT_NEAR(w.y(), (view.renderWindow()->GetSize()[1] - d[1]) / dpr, 1.0);
}

TEST(SceneView, PickAtProjectedPointReturnsOrganizedIndex) {
  SceneView view;
  showAndWait(view);
  const OrganizedCloud cloud = gridCloud(40, 30, 4.0);
  view.setCloud("scan", cloud);
  view.viewTop();
  view.render();

  int checked = 0;
  for (size_t i : {cloud.index(5, 8), cloud.index(10, 20), cloud.index(29, 39), cloud.index(4, 0),
                   cloud.index(17, 33)}) {
    ASSERT_TRUE(cloud.valid(i)) << i;
    const QPoint w = view.projectToWidget(point(cloud, i));
    ASSERT_TRUE(view.rect().contains(w)) << i;
    const auto hit = view.pickAt(w);
    ASSERT_TRUE(hit.has_value()) << i;
    EXPECT_EQ(hit->first, "scan");
    EXPECT_EQ(hit->second, static_cast<int>(i));
    ++checked;
  }
  EXPECT_EQ(checked, 5);
  // Where a NaN point would be, the pick is a valid neighbour, never the hole itself.
  size_t nan_index = cloud.index(10, 5);
  while (cloud.valid(nan_index)) ++nan_index;  // the next hole in row 10 (every 7th point)
  const int r = static_cast<int>(nan_index) / cloud.width,
            c = static_cast<int>(nan_index) % cloud.width;
  const size_t left = cloud.index(r, c - 1), right = cloud.index(r, c + 1);
  const Eigen::Vector3d where = 0.5 * (point(cloud, left) + point(cloud, right));
  EXPECT_FALSE(view.pickAt(view.projectToWidget(where)).has_value());  // 4 mm ~ 11 px away
  view.setPickTolerance(15);
  const auto near_hole = view.pickAt(view.projectToWidget(where));
  view.setPickTolerance(6);
  ASSERT_TRUE(near_hole.has_value());
  EXPECT_NE(near_hole->second, static_cast<int>(nan_index));
  EXPECT_TRUE(cloud.valid(static_cast<size_t>(near_hole->second)));
  // Far outside the cloud: nothing.
  EXPECT_FALSE(view.pickAt(QPoint(3, 3)).has_value());

  // A real left click (press + release, no drag) emits pointPicked with index and point.
  QString picked_cloud;
  int picked_index = -1;
  Eigen::Vector3d picked_point = Eigen::Vector3d::Zero();
  QObject::connect(&view, &SceneView::pointPicked, [&](QString name, int index, Eigen::Vector3d p) {
    picked_cloud = name;
    picked_index = index;
    picked_point = p;
  });
  const size_t target = cloud.index(22, 13);
  ASSERT_TRUE(cloud.valid(target));
  QTest::mouseClick(view.vtkWidget(), Qt::LeftButton, Qt::NoModifier,
                    view.projectToWidget(point(cloud, target)));
  EXPECT_EQ(picked_cloud, QString("scan"));
  EXPECT_EQ(picked_index, static_cast<int>(target));
  EXPECT_LT((picked_point - point(cloud, target)).norm(), 1e-4);
  // With picking disabled a click emits nothing.
  picked_index = -1;
  view.setPickingEnabled(false);
  QTest::mouseClick(view.vtkWidget(), Qt::LeftButton, Qt::NoModifier,
                    view.projectToWidget(point(cloud, target)));
  EXPECT_EQ(picked_index, -1);
}

TEST(SceneView, PickPrefersTheFrontSurface) {
  SceneView view;
  showAndWait(view);
  // Two clouds at the same (x, y), 40 mm apart in z; seen from the top the upper one is in front.
  const OrganizedCloud lower = gridCloud(20, 20, 5.0, 0.0, false);
  const OrganizedCloud upper = gridCloud(20, 20, 5.0, 40.0, false);
  view.setCloud("lower", lower);
  view.setCloud("upper", upper);
  view.viewTop();
  view.render();
  const size_t i = upper.index(9, 9);
  const auto hit = view.pickAt(view.projectToWidget(point(upper, i)));
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->first, "upper");
  EXPECT_EQ(hit->second, static_cast<int>(i));
  // Hiding the upper cloud exposes the lower one.
  view.setCloudVisible("upper", false);
  view.render();
  const auto hit_lower = view.pickAt(view.projectToWidget(point(lower, i)));
  ASSERT_TRUE(hit_lower.has_value());
  EXPECT_EQ(hit_lower->first, "lower");
  EXPECT_EQ(hit_lower->second, static_cast<int>(i));
}

TEST(SceneView, FramesAddAndRemoveActors) {
  SceneView view;
  makePlain(view);
  showAndWait(view);
  const int base_count = view.sceneActorCount();
  const QImage empty = view.renderToImage();

  view.setFrame("base", Eigen::Isometry3d::Identity(), 100);
  EXPECT_TRUE(view.hasFrame("base"));
  const int one = view.sceneActorCount();
  EXPECT_EQ(one, base_count + 2);  // triad + label
  Eigen::Isometry3d T_base_cam = Eigen::Isometry3d::Identity();
  T_base_cam.translation() << 300, 100, 500;
  T_base_cam.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  view.setFrame("cam", T_base_cam, 80);
  EXPECT_EQ(view.sceneActorCount(), base_count + 4);
  view.setFrame("cam", T_base_cam * Eigen::Translation3d(10, 0, 0), 80);  // replaces
  EXPECT_EQ(view.sceneActorCount(), base_count + 4);
  view.viewFit();
  EXPECT_GT(differingPixels(view.renderToImage(), empty), 500);

  view.removeFrame("cam");
  EXPECT_FALSE(view.hasFrame("cam"));
  EXPECT_EQ(view.sceneActorCount(), one);
  view.removeFrame("base");
  view.removeFrame("never-added");  // no-op
  EXPECT_EQ(view.sceneActorCount(), base_count);
  EXPECT_EQ(differingPixels(view.renderToImage(), empty), 0);
}

TEST(SceneView, ColoringSwitchChangesImageAndScalarBar) {
  SceneView view;
  showAndWait(view);
  OrganizedCloud cloud = gridCloud(80, 60, 2.0);
  view.setCloud("scan", cloud);
  view.viewTop();

  view.setCloudColoring(CloudColoring::Intensity);
  const QImage by_intensity = view.renderToImage();
  EXPECT_TRUE(view.colorQuantity().contains("Intensity")) << view.colorQuantity().toStdString();
  EXPECT_GT(view.colorRange().first, 35.0);
  EXPECT_LT(view.colorRange().second, 245.0);

  view.setCloudColoring(CloudColoring::Height);
  const QImage by_height = view.renderToImage();
  EXPECT_TRUE(view.colorQuantity().contains("Height")) << view.colorQuantity().toStdString();
  // z = 0.2 x + 0.3 y over x in [-80, 78], y in [-60, 58]: about [-34, 33].
  EXPECT_NEAR(view.colorRange().first, -33.0, 4.0);
  EXPECT_NEAR(view.colorRange().second, 32.0, 4.0);
  EXPECT_GT(differingPixels(by_intensity, by_height), 1000);

  // FitError without scalars falls back to intensity.
  view.setCloudColoring(CloudColoring::FitError);
  EXPECT_TRUE(view.colorQuantity().contains("Intensity"));
  EXPECT_EQ(differingPixels(view.renderToImage(), by_intensity), 0);

  // Signed scalars: a symmetric range and a different image.
  std::vector<float> residual(cloud.size(), kNaN);
  for (size_t i = 0; i < cloud.size(); ++i)
    if (cloud.valid(i)) residual[i] = 0.05f * std::sin(0.3f * static_cast<float>(i % 80));
  view.setCloudScalars("scan", residual, "Distance to plane (mm)");
  EXPECT_EQ(view.colorQuantity(), QString("Distance to plane (mm)"));
  EXPECT_NEAR(view.colorRange().first, -view.colorRange().second, 1e-9);
  EXPECT_NEAR(view.colorRange().second, 0.05, 0.005);
  const QImage by_fit = view.renderToImage();
  EXPECT_GT(differingPixels(by_fit, by_intensity), 1000);
  EXPECT_GT(differingPixels(by_fit, by_height), 1000);

  EXPECT_THROW(view.setCloudScalars("scan", std::vector<float>(10, 0.f)), std::invalid_argument);
  EXPECT_THROW(view.setCloudScalars("nope", residual), std::invalid_argument);
}

TEST(SceneView, ViewPresetsChangeTheCamera) {
  SceneView view;
  showAndWait(view);
  view.setCloud("scan", gridCloud(30, 30, 4.0));
  view.setFrame("base", Eigen::Isometry3d::Identity(), 40);
  double dir[3], up[3];
  auto* cam = view.renderer()->GetActiveCamera();

  view.viewTop();
  cam->GetDirectionOfProjection(dir);
  cam->GetViewUp(up);
  EXPECT_NEAR(dir[2], -1.0, 1e-9);
  EXPECT_NEAR(up[1], 1.0, 1e-9);
  const QImage top = view.renderToImage();

  view.viewFront();
  cam->GetDirectionOfProjection(dir);
  cam->GetViewUp(up);
  EXPECT_NEAR(dir[1], 1.0, 1e-9);
  EXPECT_NEAR(up[2], 1.0, 1e-9);
  const QImage front = view.renderToImage();
  EXPECT_GT(differingPixels(top, front), 1000);

  view.viewFromCamera();
  cam->GetDirectionOfProjection(dir);
  EXPECT_NEAR(dir[2], 1.0, 1e-9);

  // viewFit centres the content: the focal point is the centre of the cloud's bounds.
  view.viewTop();
  double f[3];
  cam->GetFocalPoint(f);
  EXPECT_NEAR(f[0], -2.0, 3.0);
  EXPECT_NEAR(f[1], -2.0, 3.0);
}

TEST(SceneView, SceneWithPlanesRobotAndMarkersScreenshot) {
  SceneView view;
  showAndWait(view, 1000, 700);
  view.setDisplayFrameName("base");
  const int base_count = view.sceneActorCount();

  // A scanned "workpiece": a roof-shaped prism on a table, in base, 400 x 300 mm.
  OrganizedCloud cloud(200, 150, "base");
  for (int r = 0; r < cloud.height; ++r)
    for (int c = 0; c < cloud.width; ++c) {
      const size_t i = cloud.index(r, c);
      const double x = 500 + (c - 100) * 2.0, y = (r - 75) * 2.0;
      const double roof =
          std::max(0.0, 60.0 - 1.2 * std::abs(x - 500)) * (std::abs(y) < 80 ? 1.0 : 0.0);
      const bool hole = (r * 31 + c * 17) % 23 == 0;
      cloud.xyz[i] =
          hole ? Eigen::Vector3f(kNaN, kNaN, kNaN) : Eigen::Vector3d(x, y, roof).cast<float>();
      cloud.intensity[i] = hole ? 0.f : static_cast<float>(120 + roof);
    }
  view.setCloud("scan", cloud);
  view.setCloudColoring(CloudColoring::Height);

  auto pose = [](double x, double y, double z, const Eigen::Matrix3d& R) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() << x, y, z;
    return T;
  };
  const Eigen::Matrix3d down = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  view.setFrame("base", Eigen::Isometry3d::Identity(), 120);
  view.setFrame("cam", pose(450, -350, 700, down), 60);
  view.setFrame("galvo", pose(550, -350, 690, down), 50);
  view.setFrame("flange", pose(300, 250, 450, down), 50);
  view.setFrame("tool", pose(300, 250, 350, down), 40);
  view.setFrame("target", pose(500, 0, 60, Eigen::Matrix3d::Identity()), 40);

  // Laser planes fanning from the galvo axis down to the table.
  std::vector<Quad> planes;
  for (int k = 0; k < 5; ++k) {
    const double xt = 380 + 60 * k;
    Quad q;
    q.corners = {Eigen::Vector3d(550, -200, 690), Eigen::Vector3d(550, 200, 690),
                 Eigen::Vector3d(xt, 200, 0), Eigen::Vector3d(xt, -200, 0)};
    q.color = QColor::fromHsv(20 + 10 * k, 255, 255);
    q.opacity = 0.18;
    planes.push_back(q);
  }
  view.setPlanes("laser planes", planes);
  view.setLine("galvo axis", Eigen::Vector3d(550, -260, 690), Eigen::Vector3d(550, 260, 690),
               QColor(255, 255, 0));
  const std::vector<Eigen::Vector3d> joints = {{0, 0, 0},      {0, 0, 400},     {50, 0, 400},
                                               {50, 0, 400},   {150, 150, 800}, {300, 250, 700},
                                               {300, 250, 450}};
  view.setRobotLinks(joints);
  view.setRobotGhost(
      {{0, 0, 0}, {0, 0, 400}, {50, 0, 400}, {250, 50, 750}, {500, 0, 500}, {500, 0, 160}});
  view.setMarker("vertex", Eigen::Vector3d(500, 40, 60), QColor(255, 0, 255), 6);
  EXPECT_TRUE(view.hasGroup("laser planes"));
  EXPECT_TRUE(view.hasGroup("galvo axis"));
  EXPECT_TRUE(view.hasRobot());
  EXPECT_TRUE(view.hasRobotGhost());
  EXPECT_TRUE(view.hasMarker("vertex"));
  // cloud 1 + frames 6*2 + planes 5*2 + line 1 + robot 2 + ghost 2 + marker 1
  EXPECT_EQ(view.sceneActorCount(), base_count + 1 + 12 + 10 + 1 + 2 + 2 + 1);

  view.viewIsometric();
  const QImage shot = view.renderToImage();
  ASSERT_FALSE(shot.isNull());
  EXPECT_TRUE(shot.save("/tmp/scene_view.png"));
  // The marker is drawn (more magenta than without it) at its projection.
  const QPoint marker_px = view.projectToWidget({500, 40, 60});
  const QColor with_marker = shot.pixelColor(marker_px);
  view.removeMarker("vertex");
  const QColor without_marker = view.renderToImage().pixelColor(marker_px);
  EXPECT_GT(with_marker.blue() - with_marker.green(),
            without_marker.blue() - without_marker.green() + 20)
      << with_marker.name().toStdString() << " vs " << without_marker.name().toStdString();
  view.setMarker("vertex", Eigen::Vector3d(500, 40, 60), QColor(255, 0, 255), 6);

  view.removeGroup("laser planes");
  view.clearRobotGhost();
  view.removeMarker("vertex");
  EXPECT_FALSE(view.hasGroup("laser planes"));
  EXPECT_FALSE(view.hasRobotGhost());
  EXPECT_EQ(view.sceneActorCount(), base_count + 1 + 12 + 1 + 2);
  EXPECT_GT(differingPixels(view.renderToImage(), shot), 1000);
  view.clearScene();
  EXPECT_EQ(view.sceneActorCount(), base_count);
}

TEST(SceneView, HandlesAFullScanCloud) {
  SceneView view;
  showAndWait(view);
  // 400 frames x 1280 columns = 512k points, ~5% invalid.
  OrganizedCloud cloud(1280, 400, "base");
  for (int r = 0; r < cloud.height; ++r)
    for (int c = 0; c < cloud.width; ++c) {
      const size_t i = cloud.index(r, c);
      if ((i * 2654435761u) % 100 < 5) {
        cloud.xyz[i] = Eigen::Vector3f(kNaN, kNaN, kNaN);
        continue;
      }
      const float x = 0.4f * c, y = 0.5f * r;
      cloud.xyz[i] = Eigen::Vector3f(x, y, 20.f * std::sin(x / 60.f) * std::cos(y / 40.f));
      cloud.intensity[i] = 100.f + 0.1f * c;
    }
  const QImage empty = view.renderToImage();
  QElapsedTimer timer;
  timer.start();
  view.setCloud("scan", cloud);
  view.viewTop();
  const QImage first = view.renderToImage();
  const qint64 load_ms = timer.elapsed();
  timer.restart();
  view.setCloudColoring(CloudColoring::Height);
  view.render();
  const qint64 recolor_ms = timer.elapsed();
  timer.restart();
  const size_t i = cloud.index(200, 640);
  ASSERT_TRUE(cloud.valid(i));
  const auto hit = view.pickAt(view.projectToWidget(point(cloud, i)));
  const qint64 pick_ms = timer.elapsed();

  // Dragging the camera draws a decimated cloud; releasing restores full detail.
  const QPoint centre = view.vtkWidget()->rect().center();
  QTest::mousePress(view.vtkWidget(), Qt::LeftButton, Qt::NoModifier, centre);
  EXPECT_TRUE(view.interactivePreviewActive());
  timer.restart();
  view.render();
  const qint64 preview_ms = timer.elapsed();
  const QImage preview = view.renderToImage();
  QTest::mouseRelease(view.vtkWidget(), Qt::LeftButton, Qt::NoModifier, centre);
  EXPECT_FALSE(view.interactivePreviewActive());
  timer.restart();
  view.render();
  const qint64 full_ms = timer.elapsed();
  EXPECT_GT(differingPixels(preview, view.renderToImage()), 1000);  // fewer points drawn
  std::printf(
      "512k points: load+render %lld ms, recolour+render %lld ms, pick %lld ms, "
      "render %lld ms, interactive render %lld ms\n",
      static_cast<long long>(load_ms), static_cast<long long>(recolor_ms),
      static_cast<long long>(pick_ms), static_cast<long long>(full_ms),
      static_cast<long long>(preview_ms));
  EXPECT_EQ(view.renderedPointCount("scan"), static_cast<int>(cloud.validCount()));
  EXPECT_GT(differingPixels(first, empty), 50000);
  ASSERT_TRUE(hit.has_value());
  // The points are denser than pixels here: the pick is the point or a neighbour within a pixel.
  const Eigen::Vector3d picked = point(cloud, static_cast<size_t>(hit->second));
  EXPECT_LT((picked - point(cloud, i)).head<2>().norm(), 2.0);
  // Generous bounds for llvmpipe on shared CI cores; they catch accidental O(n^2) work.
  EXPECT_LT(load_ms, 15000);
  EXPECT_LT(pick_ms, 1000);
}

}  // namespace
}  // namespace stria::widgets
