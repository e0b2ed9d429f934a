#include "core/sim/render_scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace stria::sim::render {

std::vector<PreparedSurface> prepareSurfaces(const Scene& scene) {
  std::vector<PreparedSurface> out;
  out.reserve(scene.surfaces.size());
  for (const Surface& s : scene.surfaces) {
    PreparedSurface p;
    p.surface = &s;
    p.normal = s.T_cam_surface.linear().col(2);
    p.origin = s.T_cam_surface.translation();
    p.n_dot_o = p.normal.dot(p.origin);
    p.to_local = s.T_cam_surface.linear().transpose().topRows<2>();
    p.never_hit = !(std::abs(p.n_dot_o) > 0) || s.polygon.size() < 3;
    if (!p.never_hit) {
      // t = n.o / (n.r); local = R^T (t r - o) = t (R^T r - R^T o (n.r) / n.o).
      const Eigen::Vector3d n = p.normal / p.n_dot_o;
      p.inv_depth = {n.x(), n.y(), n.z()};
      const Eigen::Vector3d gx =
          p.to_local.row(0).transpose() - p.to_local.row(0).dot(p.origin) * n;
      const Eigen::Vector3d gy =
          p.to_local.row(1).transpose() - p.to_local.row(1).dot(p.origin) * n;
      p.gx = {gx.x(), gx.y(), gx.z()};
      p.gy = {gy.x(), gy.y(), gy.z()};
    }
    // Orientation-independent inside test: make every edge face the centroid.
    const size_t count = s.polygon.size();
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const auto& v : s.polygon) centroid += v;
    if (count > 0) centroid /= static_cast<double>(count);
    for (size_t i = 0; i < count; ++i) {
      const Eigen::Vector2d a = s.polygon[i], b = s.polygon[(i + 1) % count];
      Eigen::Vector3d e(-(b.y() - a.y()), b.x() - a.x(), 0);
      e.z() = -(e.x() * a.x() + e.y() * a.y());
      if (e.x() * centroid.x() + e.y() * centroid.y() + e.z() < 0) e = -e;
      p.local_edges.push_back(e);
      // e.x lx + e.y ly + e.z >= 0, times 1/t > 0: e.x gx(r) + e.y gy(r) + e.z inv_depth(r) >= 0.
      const auto lin = [&](auto member) {
        return e.x() * (p.gx.*member) + e.y() * (p.gy.*member) + e.z() * (p.inv_depth.*member);
      };
      p.edges.push_back({lin(&Linear::a), lin(&Linear::b), lin(&Linear::c)});
    }
    if (s.pattern == Pattern::Uniform) {
      p.kind = PatternKind::Uniform;
    } else if (s.pattern == Pattern::Chessboard && s.spacing > 0) {
      p.kind = PatternKind::Chessboard;
      p.inv_spacing = 1.0 / s.spacing;
    }
    p.circles = s.pattern == Pattern::Circles || s.pattern == Pattern::AsymmetricCircles;
    // Bounds: the polygon's vertices projected, when they all lie in front of the camera (a
    // convex polygon then projects to the convex hull of their projections). A polygon behind
    // the camera is never hit; one across the camera's plane has no bounds.
    if (!p.never_hit) {
      int front = 0;
      Bounds b;
      for (const auto& v : s.polygon) {
        const Eigen::Vector3d c = s.T_cam_surface * Eigen::Vector3d(v.x(), v.y(), 0);
        if (c.z() > 1e-6) {
          ++front;
          b.add(c.x() / c.z(), c.y() / c.z());
        } else if (c.z() > 0) {
          break;  // too close to the camera's plane for a finite box
        }
      }
      if (front == static_cast<int>(count)) {
        // A margin for the rounding of the corner rays and of the tests.
        const double m =
            1e-9 * (1 + std::max({std::abs(b.x0), std::abs(b.x1), std::abs(b.y0), std::abs(b.y1)}));
        b.x0 -= m;
        b.y0 -= m;
        b.x1 += m;
        b.y1 += m;
        p.bounded = true;
        p.bounds = b;
      } else {
        bool all_behind = true;
        for (const auto& v : s.polygon)
          all_behind = all_behind && (s.T_cam_surface * Eigen::Vector3d(v.x(), v.y(), 0)).z() <= 0;
        p.never_hit = all_behind;
      }
    }
    out.push_back(std::move(p));
  }
  return out;
}

TileGrid makeTileGrid(int width, int height, const std::vector<Eigen::Vector2d>& corner_rays) {
  TileGrid g;
  g.width = width;
  g.height = height;
  g.cols = (width + TileGrid::kTile - 1) / TileGrid::kTile;
  g.rows = (height + TileGrid::kTile - 1) / TileGrid::kTile;
  g.bounds.resize(static_cast<size_t>(g.cols) * g.rows);
  for (int ty = 0; ty < g.rows; ++ty)
    for (int tx = 0; tx < g.cols; ++tx) {
      Bounds& b = g.bounds[static_cast<size_t>(ty) * g.cols + tx];
      const int i1 = std::min(width, (tx + 1) * TileGrid::kTile);
      const int j1 = std::min(height, (ty + 1) * TileGrid::kTile);
      for (int j = ty * TileGrid::kTile; j <= j1; ++j)
        for (int i = tx * TileGrid::kTile; i <= i1; ++i) {
          const Eigen::Vector2d& r = corner_rays[static_cast<size_t>(j) * (width + 1) + i];
          b.add(r.x(), r.y());
        }
    }
  g.centre_inv_norm.resize(static_cast<size_t>(width) * height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const size_t c = static_cast<size_t>(j) * (width + 1) + i;
      const Eigen::Vector2d r =
          0.5 * (0.5 * corner_rays[c] + 0.5 * corner_rays[c + 1]) +
          0.5 * (0.5 * corner_rays[c + width + 1] + 0.5 * corner_rays[c + width + 2]);
      g.centre_inv_norm[static_cast<size_t>(j) * width + i] =
          static_cast<float>(1.0 / std::sqrt(r.squaredNorm() + 1));
    }
  return g;
}

namespace {
// The linear function is surely >= 0 (> 0 beyond rounding) at (x, y).
bool surelyPositive(const Linear& l, double x, double y) {
  const double v = l(x, y);
  return v > 1e-12 * (std::abs(l.a * x) + std::abs(l.b * y) + std::abs(l.c));
}
bool surelyNegative(const Linear& l, double x, double y) {
  const double v = l(x, y);
  return v < -1e-12 * (std::abs(l.a * x) + std::abs(l.b * y) + std::abs(l.c));
}
}  // namespace

TileSurfaces tileSurfaces(const TileGrid& grid, const std::vector<PreparedSurface>& surfaces) {
  TileSurfaces t;
  t.offset.reserve(grid.bounds.size() + 1);
  t.offset.push_back(0);
  std::vector<int> cand;
  std::vector<uint8_t> covers, keep;
  for (const Bounds& b : grid.bounds) {
    // A linear function's extremes over the tile's box are at its corners.
    const double bx[4] = {b.x0, b.x1, b.x0, b.x1}, by[4] = {b.y0, b.y0, b.y1, b.y1};
    auto all = [&](const Linear& l, bool (*test)(const Linear&, double, double)) {
      for (int k = 0; k < 4; ++k)
        if (!test(l, bx[k], by[k])) return false;
      return true;
    };
    cand.clear();
    covers.clear();
    for (size_t k = 0; k < surfaces.size(); ++k) {
      const PreparedSurface& s = surfaces[k];
      if (s.never_hit || (s.bounded && !s.bounds.overlaps(b))) continue;
      bool out = false, in = all(s.inv_depth, surelyPositive);
      for (const Linear& e : s.edges) {
        if (all(e, surelyNegative)) out = true;
        if (!all(e, surelyPositive)) in = false;
      }
      if (out) continue;
      cand.push_back(static_cast<int>(k));
      covers.push_back(in ? 1 : 0);
    }
    // Surfaces behind one that covers the tile are never seen in it.
    keep.assign(cand.size(), 1);
    for (size_t a = 0; a < cand.size(); ++a) {
      if (!covers[a]) continue;
      const PreparedSurface& sa = surfaces[static_cast<size_t>(cand[a])];
      for (size_t q = 0; q < cand.size(); ++q)
        if (q != a && keep[q] &&
            all(sa.inv_depth - surfaces[static_cast<size_t>(cand[q])].inv_depth, surelyPositive))
          keep[q] = 0;
    }
    for (size_t a = 0; a < cand.size(); ++a)
      if (keep[a]) {
        t.ids.push_back(static_cast<int16_t>(cand[a]));
        t.covers.push_back(covers[a]);
      }
    t.offset.push_back(static_cast<int>(t.ids.size()));
  }
  return t;
}

bool sameSurface(const Surface& a, const Surface& b) {
  return a.T_cam_surface.matrix() == b.T_cam_surface.matrix() && a.polygon == b.polygon &&
         a.pattern == b.pattern && a.albedo == b.albedo && a.dark_albedo == b.dark_albedo &&
         a.cols == b.cols && a.rows == b.rows && a.spacing == b.spacing && a.radius == b.radius &&
         a.marker == b.marker && a.marker_cells == b.marker_cells && a.marker_bits == b.marker_bits;
}

}  // namespace stria::sim::render
