#pragma once
// Synthetic line-scanner clouds of a table with convex solids (prisms, boxes) on it, for the
// target tests. Surfaces are sampled on jittered grids; a point is kept when it faces and is not
// occluded from both the camera and the laser (so the scene has real shadows), then noise,
// holes and outliers are added and everything is moved into the cloud frame.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/geometry/transform.h"

namespace stria::test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

struct Polygon {
  std::vector<Eigen::Vector3d> v;  // convex, planar
  Eigen::Vector3d n;               // outward unit normal
};

struct Solid {
  std::vector<Polygon> faces;
  // Strictly inside (deeper than eps behind every face).
  bool contains(const Eigen::Vector3d& p, double eps = 1e-7) const {
    for (const auto& f : faces)
      if (f.n.dot(p - f.v[0]) > -eps) return false;
    return true;
  }
  // Does the open segment p -> q pass through the interior?
  bool blocks(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const {
    double lo = 1e-9, hi = 1;
    const double eps = 1e-7;
    for (const auto& f : faces) {
      const double d0 = f.n.dot(p - f.v[0]), d1 = f.n.dot(q - f.v[0]);
      if (d1 == d0) {
        if (d0 >= -eps) return false;
        continue;
      }
      const double t = (-eps - d0) / (d1 - d0);
      if (d1 > d0)
        hi = std::min(hi, t);
      else
        lo = std::max(lo, t);
      if (lo >= hi) return false;
    }
    return lo < hi;
  }
};

inline Polygon polygon(const Pose& T, std::vector<Eigen::Vector3d> local, Eigen::Vector3d n) {
  Polygon poly;
  for (auto& p : local) poly.v.push_back(T * p);
  poly.n = T.linear() * n.normalized();
  return poly;
}

// Prism frame: x along the ridge from the "near" end face (x = 0) to the far one (x = L), the
// triangle in y-z with its base on z = 0 from y = -W/2 to W/2 and the apex at (y, z) = (0, H).
inline Solid prismSolid(double W, double H, double L, const Pose& T_world_prism) {
  const double w = W / 2;
  const Eigen::Vector3d a0(0, -w, 0), b0(0, w, 0), c0(0, 0, H);
  const Eigen::Vector3d a1(L, -w, 0), b1(L, w, 0), c1(L, 0, H);
  const Pose& T = T_world_prism;
  Solid s;
  s.faces.push_back(polygon(T, {a0, a1, c1, c0}, Eigen::Vector3d(0, -H, w)));  // left (-y)
  s.faces.push_back(polygon(T, {b0, c0, c1, b1}, Eigen::Vector3d(0, H, w)));   // right (+y)
  s.faces.push_back(polygon(T, {a0, c0, b0}, Eigen::Vector3d(-1, 0, 0)));      // near end
  s.faces.push_back(polygon(T, {a1, b1, c1}, Eigen::Vector3d(1, 0, 0)));       // far end
  s.faces.push_back(polygon(T, {a0, b0, b1, a1}, Eigen::Vector3d(0, 0, -1)));  // base
  return s;
}

// Box frame: base centred at the origin on z = 0.
inline Solid boxSolid(double dx, double dy, double dz, const Pose& T_world_box) {
  const double x = dx / 2, y = dy / 2;
  auto P = [&](double sx, double sy, double sz) {
    return Eigen::Vector3d(sx * x, sy * y, sz * dz);
  };
  const Pose& T = T_world_box;
  Solid s;
  s.faces.push_back(polygon(T, {P(-1, -1, 1), P(1, -1, 1), P(1, 1, 1), P(-1, 1, 1)}, {0, 0, 1}));
  s.faces.push_back(polygon(T, {P(-1, -1, 0), P(-1, 1, 0), P(1, 1, 0), P(1, -1, 0)}, {0, 0, -1}));
  s.faces.push_back(polygon(T, {P(1, -1, 0), P(1, 1, 0), P(1, 1, 1), P(1, -1, 1)}, {1, 0, 0}));
  s.faces.push_back(polygon(T, {P(-1, -1, 0), P(-1, -1, 1), P(-1, 1, 1), P(-1, 1, 0)}, {-1, 0, 0}));
  s.faces.push_back(polygon(T, {P(-1, 1, 0), P(-1, 1, 1), P(1, 1, 1), P(1, 1, 0)}, {0, 1, 0}));
  s.faces.push_back(polygon(T, {P(-1, -1, 0), P(1, -1, 0), P(1, -1, 1), P(-1, -1, 1)}, {0, -1, 0}));
  return s;
}

inline Pose yawAt(double x, double y, double yaw_rad) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0);
  return T;
}

struct ScanOptions {
  double spacing_mm = 1.0;
  double noise_mm = 0.05;          // isotropic Gaussian, per axis
  double outlier_fraction = 0.01;  // uniform in the scene's bounding box
  double table_half_x = 160, table_half_y = 160;
  Eigen::Vector3d camera{-350, -50, 650};  // world frame (table z = 0)
  Eigen::Vector3d laser{-350, 100, 700};
  // Points of solid faces within edge_band_mm of the face's border move edge_bias_mm towards
  // the camera (the mixed-pixel effect of a real scanner at edges).
  double edge_bias_mm = 0, edge_band_mm = 1.0;
  std::function<bool(const Eigen::Vector3d& p_world)> drop;  // holes, shadow bands
  // Keep a point with probability cos(incidence at the camera), as a scanner sampling in image
  // space does: oblique faces get sparser.
  bool incidence_density = false;
  Pose T_cloud_world = Pose::Identity();
  uint64_t seed = 1;
};

// An arbitrary sensor-like pose: the table is nowhere near axis-aligned in the cloud frame.
inline Pose arbitraryPose() {
  Pose T = Pose::Identity();
  T.linear() =
      Eigen::AngleAxisd(2.3, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(120, -80, 900);
  return T;
}

namespace detail {

inline double segmentDistance2d(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Calls fn(point, distance to the polygon's border) on a jittered grid over the polygon.
template <typename F>
void samplePolygon(const Polygon& poly, double s, std::mt19937_64& rng, F&& fn) {
  const Eigen::Vector3d o = poly.v[0];
  const Eigen::Vector3d u = (poly.v[1] - o).normalized(), w = poly.n.cross(u);
  std::vector<Eigen::Vector2d> q;
  for (const auto& v : poly.v) q.emplace_back(u.dot(v - o), w.dot(v - o));
  Eigen::Vector2d lo = q[0], hi = q[0];
  for (const auto& p : q) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  std::uniform_real_distribution<double> jitter(-0.3 * s, 0.3 * s);
  for (double a = lo.x() + s / 2; a < hi.x(); a += s)
    for (double b = lo.y() + s / 2; b < hi.y(); b += s) {
      const Eigen::Vector2d p(a + jitter(rng), b + jitter(rng));
      int pos = 0, neg = 0;
      double border = 1e300;
      for (size_t i = 0; i < q.size(); ++i) {
        const Eigen::Vector2d e0 = q[i], e1 = q[(i + 1) % q.size()];
        const Eigen::Vector2d e = e1 - e0, r = p - e0;
        (e.x() * r.y() - e.y() * r.x() >= 0 ? pos : neg)++;
        border = std::min(border, segmentDistance2d(p, e0, e1));
      }
      if (pos && neg) continue;
      fn(Eigen::Vector3d(o + p.x() * u + p.y() * w), border);
    }
}

}  // namespace detail

inline std::vector<Eigen::Vector3d> scanScene(const std::vector<Solid>& solids,
                                              const ScanOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> noise(0, o.noise_mm > 0 ? o.noise_mm : 1);
  const double noise_scale = o.noise_mm > 0 ? 1 : 0;
  std::vector<Eigen::Vector3d> world;
  std::uniform_real_distribution<double> unit(0, 1);
  auto visible = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    if (n.dot(o.camera - p) <= 0 || n.dot(o.laser - p) <= 0) return false;
    if (o.incidence_density && unit(rng) > n.dot((o.camera - p).normalized())) return false;
    for (const auto& s : solids)
      if (s.blocks(p, o.camera) || s.blocks(p, o.laser)) return false;
    return !(o.drop && o.drop(p));
  };
  auto add = [&](const Eigen::Vector3d& p) {
    world.push_back(p + noise_scale * Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  };
  const double X = o.table_half_x, Y = o.table_half_y;
  const Polygon table{{{-X, -Y, 0}, {X, -Y, 0}, {X, Y, 0}, {-X, Y, 0}}, {0, 0, 1}};
  detail::samplePolygon(table, o.spacing_mm, rng, [&](const Eigen::Vector3d& p, double) {
    for (const auto& s : solids)
      if (s.contains(p + Eigen::Vector3d(0, 0, 1e-3))) return;
    if (visible(p, table.n)) add(p);
  });
  for (const auto& s : solids)
    for (const auto& f : s.faces)
      detail::samplePolygon(f, o.spacing_mm, rng, [&](const Eigen::Vector3d& p, double border) {
        if (!visible(p, f.n)) return;
        if (border < o.edge_band_mm && o.edge_bias_mm != 0)
          add(p + o.edge_bias_mm * (o.camera - p).normalized());
        else
          add(p);
      });
  Eigen::AlignedBox3d box;
  for (const auto& p : world) box.extend(p);
  box.min() -= Eigen::Vector3d::Constant(20);
  box.max() += Eigen::Vector3d::Constant(20);
  const size_t n_out = static_cast<size_t>(o.outlier_fraction * world.size());
  std::uniform_real_distribution<double> ux(box.min().x(), box.max().x()),
      uy(box.min().y(), box.max().y()), uz(box.min().z(), box.max().z());
  for (size_t i = 0; i < n_out; ++i) world.emplace_back(ux(rng), uy(rng), uz(rng));
  std::shuffle(world.begin(), world.end(), rng);
  for (auto& p : world) p = o.T_cloud_world * p;
  return world;
}

// Ground truth of a prism placed by prismSolid().
struct PrismTruth {
  double W = 60, H = 40, L = 80;
  Pose T_world_prism = Pose::Identity();
  // Target frame (core/target/prism.h convention) at the near (x = 0) or far (x = L) end.
  Pose T_world_target(bool far_end) const {
    Pose T_prism_target = Pose::Identity();
    if (far_end) {
      T_prism_target.linear() = Eigen::Vector3d(-1, -1, 1).asDiagonal();
      T_prism_target.translation() = Eigen::Vector3d(L, 0, H);
    } else {
      T_prism_target.translation() = Eigen::Vector3d(0, 0, H);
    }
    return T_world_prism * T_prism_target;
  }
};

// A prism of W x H x L centred at (x, y) on the table, ridge at yaw_rad.
inline PrismTruth placePrism(double W, double H, double L, double x, double y, double yaw_rad) {
  PrismTruth t;
  t.W = W, t.H = H, t.L = L;
  Pose centre_to_end = Pose::Identity();
  centre_to_end.translation() = Eigen::Vector3d(-L / 2, 0, 0);
  t.T_world_prism = yawAt(x, y, yaw_rad) * centre_to_end;
  return t;
}

// Angle (rad) between corresponding columns of two rotations: axis errors x, y, z.
inline Eigen::Vector3d axisErrors(const Pose& a, const Pose& b) {
  Eigen::Vector3d e;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d u = a.linear().col(i), v = b.linear().col(i);
    e[i] = std::atan2(u.cross(v).norm(), u.dot(v));
  }
  return e;
}

// Runs `f`, expecting an exception of type E whose message contains every needle.
template <typename E, typename F>
std::string expectThrowWith(F f, const std::vector<std::string>& needles) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one containing \"" << needles.front() << "\"";
  } catch (const E& e) {
    for (const auto& n : needles)
      EXPECT_NE(std::string(e.what()).find(n), std::string::npos)
          << "missing \"" << n << "\" in: " << e.what();
    return e.what();
  }
  return {};
}

}  // namespace stria::test
