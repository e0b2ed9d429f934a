#include "core/sim/rig_collision.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/sim/scene.h"

namespace stria::sim {
namespace {

constexpr double kTableDepthMm = 100;

// How deep `p` (object frame) is inside the object; <= 0 outside.
double depthInside(const SimObject& o, const Eigen::Vector3d& p) {
  if (o.type == ObjectType::Plane) {
    const double hx = o.size_x_mm / 2, hy = o.size_y_mm / 2;
    if (std::abs(p.x()) > hx || std::abs(p.y()) > hy || p.z() < -kTableDepthMm) return 0;
    return -p.z();
  }
  // Prism: triangle (-w/2, 0), (w/2, 0), (0, h) in x-z, along y over [-L/2, L/2].
  const double hw = o.width_mm / 2, h = o.height_mm, hl = o.length_mm / 2;
  if (std::abs(p.y()) > hl || p.z() < 0 || p.z() > h) return 0;
  const double half_width_at_z = hw * (1 - p.z() / h);
  const double side = half_width_at_z - std::abs(p.x());
  if (side <= 0) return 0;
  return std::min({side * h / std::hypot(h, hw), p.z(), hl - std::abs(p.y())});
}

std::vector<Eigen::Vector3d> objectCorners(const SimObject& o) {
  std::vector<Eigen::Vector3d> c;
  if (o.type == ObjectType::Plane) {
    const double hx = o.size_x_mm / 2, hy = o.size_y_mm / 2;
    for (double x : {-hx, hx})
      for (double y : {-hy, hy})
        for (double z : {-kTableDepthMm, 0.0}) c.emplace_back(x, y, z);
  } else {
    const double hw = o.width_mm / 2, h = o.height_mm, hl = o.length_mm / 2;
    for (double y : {-hl, hl}) {
      c.emplace_back(-hw, y, 0);
      c.emplace_back(hw, y, 0);
      c.emplace_back(0, y, h);
    }
  }
  return c;
}

}  // namespace

std::optional<std::string> rigCollision(const Rig& rig, const Pose& T_base_flange) {
  const Surface board = boardSurface(rig.board, Pose::Identity());
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Eigen::Vector2d& v : board.polygon) {
    x0 = std::min(x0, v.x()), y0 = std::min(y0, v.y());
    x1 = std::max(x1, v.x()), y1 = std::max(y1, v.y());
  }
  std::vector<Eigen::Vector3d> points =
      rectanglePoints(rig.robot.T_flange_board, x0, y0, x1, y1, 9);
  points.push_back(Eigen::Vector3d::Zero());  // the flange itself
  for (const SimObject& o : rig.objects) {
    const Pose to_object = o.T_base_object.inverse();
    for (const Eigen::Vector3d& p_flange : points) {
      const Eigen::Vector3d p = T_base_flange * p_flange;
      const double depth = depthInside(o, to_object * p);
      if (depth > 0) {
        char buf[200];
        std::snprintf(buf, sizeof buf, " would be %.1f mm into '%s' at (%.1f, %.1f, %.1f) mm",
                      depth, o.name.c_str(), p.x(), p.y(), p.z());
        return (p_flange.isZero() ? std::string("the flange") : std::string("the board")) + buf;
      }
    }
  }
  return std::nullopt;
}

KeepOut rigKeepOut(const Rig& rig) {
  KeepOut k;
  k.declared = true;
  for (const SimObject& o : rig.objects) {
    KeepOutBox box;
    box.name = o.name;
    box.min = Eigen::Vector3d::Constant(1e300);
    box.max = Eigen::Vector3d::Constant(-1e300);
    for (const Eigen::Vector3d& c : objectCorners(o)) {
      const Eigen::Vector3d p = o.T_base_object * c;
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
    k.boxes.push_back(box);
  }
  return k;
}

}  // namespace stria::sim
