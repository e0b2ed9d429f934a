#include "core/robot/keep_out.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace stria {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string fmtPoint(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.1f, %.1f, %.1f) mm", p.x(), p.y(), p.z());
  return buf;
}

}  // namespace

double KeepOutBox::penetration(const Eigen::Vector3d& p, double clearance_mm) const {
  // Smallest distance to leave the grown box through any face; negative when outside.
  double depth = 1e300;
  for (int k = 0; k < 3; ++k)
    depth = std::min({depth, p[k] - (min[k] - clearance_mm), (max[k] + clearance_mm) - p[k]});
  return depth;
}

KeepOutBox KeepOutBox::parse(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument(
        "keep-out '" + text + "': " + why +
        " (expected NAME:xmin,ymin,zmin,xmax,ymax,zmax in mm, base frame)");
  };
  const size_t colon = text.find(':');
  if (colon == std::string::npos || colon == 0) throw bad("no name");
  KeepOutBox b;
  b.name = text.substr(0, colon);
  std::stringstream ss(text.substr(colon + 1));
  std::vector<double> v;
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (item.find_first_not_of(" \t", used) != std::string::npos) throw bad("'" + item + "'");
    } catch (const std::logic_error&) {
      throw bad("'" + item + "' is not a number");
    }
  }
  if (v.size() != 6) throw bad("needs 6 numbers, got " + std::to_string(v.size()));
  b.min = Eigen::Vector3d(v[0], v[1], v[2]);
  b.max = Eigen::Vector3d(v[3], v[4], v[5]);
  if ((b.min.array() > b.max.array()).any()) throw bad("min must be <= max on every axis");
  return b;
}

std::string KeepOutBox::toString() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s:%g,%g,%g,%g,%g,%g", name.c_str(), min.x(), min.y(), min.z(),
                max.x(), max.y(), max.z());
  return buf;
}

std::optional<std::string> keepOutHit(const KeepOut& k, const Pose& T,
                                      const std::vector<Eigen::Vector3d>& carried,
                                      const std::string& carried_name) {
  for (const KeepOutBox& box : k.boxes) {
    const Eigen::Vector3d flange = T.translation();
    double depth = box.penetration(flange, k.clearance_mm);
    if (depth > 0)
      return "the flange would be within " + std::to_string(static_cast<int>(k.clearance_mm)) +
             " mm of keep-out '" + box.name + "' at " + fmtPoint(flange);
    for (const Eigen::Vector3d& c : carried) {
      const Eigen::Vector3d p = T * c;
      depth = box.penetration(p, k.clearance_mm);
      if (depth > 0) {
        char buf[80];
        std::snprintf(buf, sizeof buf, "%.1f mm", depth);
        return carried_name + " would come " + buf + " too close to keep-out '" + box.name +
               "' (clearance " + std::to_string(static_cast<int>(k.clearance_mm)) + " mm) at " +
               fmtPoint(p);
      }
    }
  }
  return std::nullopt;
}

namespace {

// The first hit along a move sampled at n + 1 poses (`poseAt(s)`, s in [0, 1]). A move that
// starts inside may leave: samples count from the first clear one on, and the end always.
template <class PoseAt>
std::optional<std::string> firstHitAlong(const KeepOut& k, int n, const PoseAt& poseAt,
                                         const std::vector<Eigen::Vector3d>& carried,
                                         const std::string& carried_name) {
  bool leaving = true;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    auto hit = keepOutHit(k, poseAt(s), carried, carried_name);
    if (!hit) leaving = false;
    if (hit && (!leaving || i == n)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (%.0f %% along the move)", 100 * s);
      return *hit + buf;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> jointPathKeepOutHit(const KeepOut& k, const DhRobot& robot,
                                               const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                               const std::vector<Eigen::Vector3d>& carried,
                                               const std::string& carried_name, double step_deg) {
  if (k.boxes.empty()) return std::nullopt;
  const double dq = (q1 - q0).cwiseAbs().maxCoeff() / kDeg;
  const int n = std::max(2, static_cast<int>(std::ceil(dq / step_deg)));
  return firstHitAlong(
      k, n, [&](double s) { return robot.forward(q0 + s * (q1 - q0)); }, carried, carried_name);
}

std::optional<std::string> linearPathKeepOutHit(const KeepOut& k, const Pose& T0, const Pose& T1,
                                                const std::vector<Eigen::Vector3d>& carried,
                                                const std::string& carried_name, double step_mm,
                                                double step_deg) {
  if (k.boxes.empty()) return std::nullopt;
  const Eigen::Quaterniond r0(T0.linear()), r1(T1.linear());
  const double dist = (T1.translation() - T0.translation()).norm();
  const double angle = r0.angularDistance(r1) / kDeg;
  const int n =
      std::max(2, static_cast<int>(std::ceil(std::max(dist / step_mm, angle / step_deg))));
  return firstHitAlong(
      k, n,
      [&](double s) {
        Pose T = Pose::Identity();
        T.linear() = r0.slerp(s, r1).toRotationMatrix();
        T.translation() = T0.translation() + s * (T1.translation() - T0.translation());
        return T;
      },
      carried, carried_name);
}

std::vector<Eigen::Vector3d> rectanglePoints(const Pose& T, double x0, double y0, double x1,
                                             double y1, int grid) {
  std::vector<Eigen::Vector3d> out;
  grid = std::max(grid, 2);
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      const double x = x0 + (x1 - x0) * i / (grid - 1), y = y0 + (y1 - y0) * j / (grid - 1);
      out.push_back(T * Eigen::Vector3d(x, y, 0));
    }
  return out;
}

void requireKeepOutDeclared(const KeepOut& k, const std::string& who) {
  if (k.declared) return;
  throw std::runtime_error(
      who +
      ": no keep-out volumes are declared for this robot, so a planned pose cannot be checked "
      "against the table and fixtures (a tilted board can reach below the flange). Declare them "
      "in the devices file (keep_out: - {name: table, min: [x,y,z], max: [x,y,z]}, mm in the "
      "robot base frame) or in Devices > Settings; keep_out: [] declares that nothing is there");
}

}  // namespace stria
