// MainWindow: what the 3D view shows. Display frame: the robot base when an eye-to-hand
// calibration exists (then the robot, flange, tool and board are drawn too), else the camera.
#include <QLabel>

#include "app/gui/main_window.h"
#include "core/robot/positioning.h"
#include "widgets/scene_view.h"

namespace stria::gui {
namespace {

// A laser-plane patch around the field of view: spanned by the galvo axis and the in-plane
// direction across it, centred where the plane passes nearest a point ~800 mm in front of the
// camera.
widgets::Quad planeQuad(const GalvoModel& model, double voltage, const Pose& T_display_cam) {
  const Plane plane = model.planeAt(voltage);
  const Eigen::Vector3d n = plane.normal.normalized();
  const Eigen::Vector3d axis = model.T_cam_galvo.linear().col(0);
  const Eigen::Vector3d a = (axis - axis.dot(n) * n).normalized();
  const Eigen::Vector3d b = n.cross(a);
  const Eigen::Vector3d c0(0, 0, 800);
  const Eigen::Vector3d c = c0 - (n.dot(c0) + plane.d) * n;
  widgets::Quad q;
  q.corners = {T_display_cam * (c - 250 * a - 200 * b), T_display_cam * (c + 250 * a - 200 * b),
               T_display_cam * (c + 250 * a + 200 * b), T_display_cam * (c - 250 * a + 200 * b)};
  q.color = QColor(255, 60, 30);
  q.opacity = 0.12;
  return q;
}

}  // namespace

std::optional<Pose> MainWindow::displayFromCam() const {
  const auto& c = workbench_.calibration();
  if (c && c->handeye && c->handeye->eyeToHand()) return c->handeye->X;
  return std::nullopt;
}

void MainWindow::refreshScene() {
  const auto& calib = workbench_.calibration();
  const auto T_base_cam = displayFromCam();
  const Pose T_display_cam = T_base_cam.value_or(Pose::Identity());
  scene_view_->setDisplayFrameName(T_base_cam ? "base" : "cam");
  scene_view_->setFrame("cam", T_display_cam, 80);
  if (T_base_cam)
    scene_view_->setFrame("base", Pose::Identity(), 150);
  else
    scene_view_->removeFrame("base");
  if (calib && calib->galvo) {
    const GalvoModel& model = calib->galvo->model;
    scene_view_->setFrame("galvo", T_display_cam * model.T_cam_galvo, 60);
    std::vector<widgets::Quad> quads;
    const auto& volts = calib->galvo->voltages;
    const size_t step = std::max<size_t>(1, volts.size() / 6);
    for (size_t i = 0; i < volts.size(); i += step)
      quads.push_back(planeQuad(model, volts[i], T_display_cam));
    scene_view_->setPlanes("laser_planes", quads);
    const Eigen::Vector3d o = model.T_cam_galvo.translation();
    const Eigen::Vector3d x = model.T_cam_galvo.linear().col(0);
    scene_view_->setLine("galvo_axis", T_display_cam * (o - 150 * x), T_display_cam * (o + 150 * x),
                         QColor(255, 200, 0));
  } else {
    scene_view_->removeFrame("galvo");
    scene_view_->removeGroup("laser_planes");
    scene_view_->removeGroup("galvo_axis");
  }
  if (const OrganizedCloud* cloud = workbench_.cloud()) {
    if (cloud->frame == "cam" && T_base_cam)
      scene_view_->setCloud("scan", transformCloud(*cloud, *T_base_cam, "base"));
    else
      scene_view_->setCloud("scan", *cloud);
  } else {
    scene_view_->removeCloud("scan");
  }
  if (located_target_) scene_view_->setFrame("target", *located_target_, 40);
  updateRobot();
  scene_view_->render();
}

void MainWindow::updateRobot() {
  const auto d = workbench_.devices();
  if (!d.robot) {
    robot_status_->setText(tr("Robot: disconnected"));
    return;
  }
  const devices::RobotStatus st = d.robot->status();
  const RotationConvention convention = parseRotationConvention(d.robot->convention());
  robot_status_->setText(
      tr("Robot %1: %2")
          .arg(QString::fromStdString(st.mode),
               QString::fromStdString(formatPose(st.T_base_flange, convention))));
  // The arm is drawn in base, so only once the camera is placed in base by the hand-eye.
  if (!displayFromCam() || tabs_->currentIndex() != 1) return;
  std::vector<Eigen::Vector3d> joints;
  for (const Pose& T : d.robot->kinematics().linkFrames(st.joints))
    joints.push_back(T.translation());
  scene_view_->setRobotLinks(joints);
  scene_view_->setFrame("flange", st.T_base_flange, 50);
  const auto& calib = workbench_.calibration();
  if (calib && calib->tool)
    scene_view_->setFrame("tool", st.T_base_flange * calib->tool->T_flange_tool, 40);
  if (calib && calib->handeye)
    scene_view_->setFrame("board", st.T_base_flange * calib->handeye->Y, 40);
  scene_view_->render();
}

}  // namespace stria::gui
