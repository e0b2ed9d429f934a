#include "core/sim/view_plan.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/sim/scene.h"

namespace stria::sim {

std::vector<Eigen::Vector3d> boardOutline(const SimBoard& board) {
  const Surface s = boardSurface(board, Pose::Identity());
  std::vector<Eigen::Vector3d> out;
  for (const auto& v : s.polygon) out.emplace_back(v.x(), v.y(), 0.0);
  return out;
}

bool boardFullyVisible(const Rig& rig, const Pose& T_cam_board, double margin_px) {
  const CameraModel& cam = rig.camera.model;
  // Printed face is the board's -z side: it faces the camera when board z points away from it.
  const Eigen::Vector3d z = T_cam_board.linear().col(2);
  const Eigen::Vector3d to_board = T_cam_board.translation().normalized();
  if (z.dot(to_board) < std::cos(75.0 * M_PI / 180.0)) return false;
  for (const auto& p : boardOutline(rig.board)) {
    const Eigen::Vector3d pc = T_cam_board * p;
    if (pc.z() < 100) return false;
    // Check the undistorted direction too, so strong distortion cannot fold points back in.
    if (std::abs(pc.x() / pc.z()) > 1.5 || std::abs(pc.y() / pc.z()) > 1.5) return false;
    const Eigen::Vector2d uv = cam.project(pc);
    if (uv.x() < margin_px || uv.y() < margin_px || uv.x() > cam.width - 1 - margin_px ||
        uv.y() > cam.height - 1 - margin_px)
      return false;
  }
  return true;
}

std::vector<Pose> planBoardViews(const Rig& rig, const BoardViewPlanOptions& o,
                                 const std::function<bool(const Pose&)>& feasible) {
  if (o.views < 1) throw std::invalid_argument("board view plan: views must be >= 1");
  const CameraModel& cam = rig.camera.model;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int gx = static_cast<int>(std::ceil(std::sqrt(o.views * 1.25)));
  const int gy = (o.views + gx - 1) / gx;
  // Board centre in its own frame: the middle of the outline.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : boardOutline(rig.board)) centre += p / 4.0;
  constexpr double kDeg = M_PI / 180.0;
  std::vector<Pose> views;
  for (int k = 0; k < o.views; ++k) {
    const int cx = k % gx, cy = (k / gx) % gy;
    bool placed = false;
    for (int attempt = 0; attempt < 400 && !placed; ++attempt) {
      // Later attempts drift toward the image centre: big tilted boards fit there more easily.
      const double pull = std::min(1.0, attempt / 200.0);
      const double fu = (cx + unit(rng)) / gx, fv = (cy + unit(rng)) / gy;
      const double u = cam.width * (0.5 + (1 - pull) * (0.8 * fu - 0.4));
      const double v = cam.height * (0.5 + (1 - pull) * (0.8 * fv - 0.4));
      const double dist = o.min_distance_mm + unit(rng) * (o.max_distance_mm - o.min_distance_mm);
      const double tilt = (o.min_tilt_deg + unit(rng) * (o.max_tilt_deg - o.min_tilt_deg)) * kDeg;
      const double axis_angle = unit(rng) * 2 * M_PI;
      const double inplane = (2 * unit(rng) - 1) * o.max_inplane_deg * kDeg;
      const Eigen::Vector3d axis(std::cos(axis_angle), std::sin(axis_angle), 0);
      const Eigen::Matrix3d R =
          (Eigen::AngleAxisd(tilt, axis) * Eigen::AngleAxisd(inplane, Eigen::Vector3d::UnitZ()))
              .matrix();
      const Eigen::Vector3d p_centre = cam.ray({u, v}) * dist;
      Pose T = Pose::Identity();
      T.linear() = R;
      T.translation() = p_centre - R * centre;
      if (boardFullyVisible(rig, T, o.image_margin_px) && (!feasible || feasible(T))) {
        views.push_back(T);
        placed = true;
      }
    }
    if (!placed)
      throw std::runtime_error("board view plan: could not place view " + std::to_string(k) +
                               " (board fully visible and reachable) after 400 attempts");
  }
  return views;
}

}  // namespace stria::sim
