#include "app/gui/wizards/galvo_scene.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QColor>
#include <algorithm>
#include <limits>
#include <string>

#include "widgets/scene_view.h"

namespace stria::gui {
namespace {

// The printed pattern's outline (outer squares) in the board frame.
std::vector<Eigen::Vector3d> patternOutline(const BoardSpec& b) {
  const double s = b.spacing_mm;
  const double x1 = (b.type == BoardType::AsymmetricCircles ? 2 * b.cols - 1 : b.cols) * s;
  const double y1 = b.rows * s;
  return {{-s, -s, 0}, {x1, -s, 0}, {x1, y1, 0}, {-s, y1, 0}};
}

QColor planeColor(double t) {  // t in [0, 1]: red to yellow along the voltages
  return QColor::fromHsvF(std::clamp(0.0 + 0.16 * t, 0.0, 1.0), 0.9, 1.0);
}

}  // namespace

void showGalvoScene(widgets::SceneView& view, const GalvoModel& model,
                    const std::vector<double>& voltages, const std::vector<Pose>& boards_cam,
                    const BoardSpec& board) {
  view.clearScene();
  view.setDisplayFrameName("cam");
  view.setFrame("cam", Pose::Identity(), 80);
  view.setFrame("galvo", model.T_cam_galvo, 80);

  std::vector<Eigen::Vector3d> board_points;
  std::vector<widgets::Quad> board_quads;
  for (const Pose& T : boards_cam) {
    widgets::Quad q;
    const auto outline = patternOutline(board);
    for (int i = 0; i < 4; ++i) q.corners[i] = T * outline[i];
    q.color = QColor(200, 200, 200);
    q.opacity = 0.2;
    board_quads.push_back(q);
    board_points.insert(board_points.end(), q.corners.begin(), q.corners.end());
  }
  if (!board_quads.empty()) view.setPlanes("boards", board_quads);

  const Eigen::Vector3d axis = model.T_cam_galvo.linear().col(0);
  const Eigen::Vector3d origin = model.T_cam_galvo.translation();
  std::vector<widgets::Quad> quads;
  double axis_lo = -150, axis_hi = 150;  // extent along the axis, mm from the galvo origin
  for (size_t i = 0; i < voltages.size(); ++i) {
    const Plane plane = model.planeAt(voltages[i]);
    const Eigen::Vector3d n = plane.normal.normalized();
    Eigen::Vector3d a = axis - axis.dot(n) * n;  // the axis direction within the plane
    a.normalize();
    Eigen::Vector3d b = n.cross(a);  // across the fan, in the plane
    const Eigen::Vector3d o = origin - plane.signedDistance(origin) * n;  // axis foot on the plane
    if (b.dot(model.T_cam_galvo.linear().col(2)) < 0) b = -b;             // towards the scene
    double s0 = -150, s1 = 150, t0 = 0, t1 = 900;
    if (!board_points.empty()) {
      s0 = t0 = std::numeric_limits<double>::infinity();
      s1 = t1 = -s0;
      for (const auto& p : board_points) {
        s0 = std::min(s0, (p - o).dot(a));
        s1 = std::max(s1, (p - o).dot(a));
        t0 = std::min(t0, (p - o).dot(b));
        t1 = std::max(t1, (p - o).dot(b));
      }
    }
    axis_lo = std::min(axis_lo, s0);
    axis_hi = std::max(axis_hi, s1);
    widgets::Quad q;
    q.corners = {o + s0 * a + t0 * b, o + s1 * a + t0 * b, o + s1 * a + t1 * b,
                 o + s0 * a + t1 * b};
    q.color = planeColor(voltages.size() > 1 ? static_cast<double>(i) / (voltages.size() - 1) : 0);
    q.opacity = 0.22;
    quads.push_back(q);
    // The beam from the axis to the area it was measured on: the fan is visible from above.
    const double s_mid = 0.5 * (s0 + s1);
    view.setLine("beam " + std::to_string(i), o + s_mid * a, o + s_mid * a + t0 * b, q.color, 1);
  }
  view.setPlanes("laser planes", quads);
  view.setLine("galvo axis", origin + axis_lo * axis, origin + axis_hi * axis, QColor(80, 200, 255),
               3);
  // From above and behind the camera (cam: x right, y down, z forward), far side up, so the fan
  // of planes around the axis shows.
  vtkCamera* camera = view.renderer()->GetActiveCamera();
  const Eigen::Vector3d direction = Eigen::Vector3d(0.25, 0.8, 0.55).normalized();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(-1000 * direction.x(), -1000 * direction.y(), -1000 * direction.z());
  camera->SetViewUp(0, 0, 1);
  camera->OrthogonalizeViewUp();
  view.viewFit();
}

}  // namespace stria::gui
