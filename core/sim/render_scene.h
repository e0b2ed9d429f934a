#pragma once
// The renderer's form of a scene (internal to core/sim). A camera ray is r = (x, y, 1) in
// normalized image coordinates; on a plane the hit's inverse depth 1/t, the hit's local
// coordinates times 1/t, and the polygon's edge tests are all linear in r. So every "is this ray
// on that side" question (inside a polygon, in front of another surface, across a chessboard
// line) is the sign of a x + b y + c, and over a pixel (whose sample rays are bilinear in the
// pixel's corner rays) its sign changes at most once along a row of samples. Each surface also
// gets its bounds in normalized coordinates, and each image tile the list of surfaces a ray
// through it can hit.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/sim/scene.h"

namespace stria::sim::render {

// a x + b y + c at the ray (x, y, 1).
struct Linear {
  double a = 0, b = 0, c = 0;
  double operator()(double x, double y) const { return a * x + b * y + c; }
  Linear operator-(const Linear& o) const { return {a - o.a, b - o.b, c - o.c}; }
};

// An axis-aligned box in normalized image coordinates.
struct Bounds {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  void add(double x, double y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
  bool overlaps(const Bounds& o) const {
    return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1;
  }
};

enum class PatternKind { Uniform, Chessboard, Other };

struct PreparedSurface {
  const Surface* surface = nullptr;
  Eigen::Vector3d normal, origin;  // camera frame
  double n_dot_o = 0;
  Eigen::Matrix<double, 2, 3> to_local;      // first two rows of R^T
  Linear inv_depth;                          // 1 / t of the hit (> 0: in front of the camera)
  Linear gx, gy;                             // local x, y of the hit = (gx, gy)(r) / inv_depth(r)
  std::vector<Linear> edges;                 // >= 0 inside the polygon (where inv_depth > 0)
  std::vector<Eigen::Vector3d> local_edges;  // the same in local coordinates: a x + b y + c
  PatternKind kind = PatternKind::Other;
  bool circles = false;
  double inv_spacing = 0;  // chessboard
  bool never_hit = false;  // behind the camera or through its centre
  bool bounded = false;    // `bounds` holds every ray that can hit it
  Bounds bounds;
};

// The surfaces of `scene` (which must outlive the result).
std::vector<PreparedSurface> prepareSurfaces(const Scene& scene);

// Where a ray hits a surface (surface -1: nothing).
struct RayHit {
  int surface = -1;
  double t = 0;         // depth (camera z) of the hit
  double x = 0, y = 0;  // local coordinates
};

// The surfaces a ray through one tile can hit (ascending indices), and for each whether it
// covers the whole tile (no edge test needed).
struct Candidates {
  const int16_t* ids = nullptr;
  const uint8_t* covers = nullptr;
  int count = 0;
};

// The nearest of the candidate surfaces hit by the ray (x, y, 1) (-1: none) and the inverse
// depth of the hit; equal depths keep the first, as a scan over all surfaces would.
inline int nearestSurface(const std::vector<PreparedSurface>& surfaces, const Candidates& c,
                          double x, double y, double* inv_depth) {
  int best = -1;
  double best_d = 0;  // larger is nearer
  for (int k = 0; k < c.count; ++k) {
    const PreparedSurface& s = surfaces[static_cast<size_t>(c.ids[k])];
    const double d = s.inv_depth(x, y);
    if (!(d > best_d)) continue;
    if (!c.covers[k]) {
      bool inside = true;
      for (const Linear& e : s.edges)
        if (e(x, y) < 0) {
          inside = false;
          break;
        }
      if (!inside) continue;
    }
    best_d = d;
    best = c.ids[k];
  }
  *inv_depth = best_d;
  return best;
}

// The same with the hit's depth and local coordinates.
inline RayHit nearestHit(const std::vector<PreparedSurface>& surfaces, const Candidates& c,
                         double x, double y) {
  RayHit best;
  double best_d = 0;  // inverse depth of the best hit so far: larger is nearer
  for (int k = 0; k < c.count; ++k) {
    const PreparedSurface& s = surfaces[static_cast<size_t>(c.ids[k])];
    const double d = s.inv_depth(x, y);
    if (!(d > best_d)) continue;
    if (!c.covers[k]) {
      bool inside = true;
      for (const Linear& e : s.edges)
        if (e(x, y) < 0) {
          inside = false;
          break;
        }
      if (!inside) continue;
    }
    best_d = d;
    best.surface = c.ids[k];
  }
  if (best.surface >= 0) {
    const PreparedSurface& s = surfaces[static_cast<size_t>(best.surface)];
    best.t = 1.0 / best_d;
    best.x = s.gx(x, y) * best.t;
    best.y = s.gy(x, y) * best.t;
  }
  return best;
}

// patternRegion() of a chessboard, inline (the renderer's most frequent call; the test
// tests/sim/render_scene_test.cpp holds it to patternRegion()).
inline Region chessboardCell(const Surface& s, double fx, double fy) {
  if (fx < -1 || fy < -1 || fx > s.cols - 1 || fy > s.rows - 1) return {0, s.albedo};  // margin
  const int64_t cx = static_cast<int64_t>(fx), cy = static_cast<int64_t>(fy);
  const bool dark = ((cx + cy) % 2 + 2) % 2 == 0;  // the corner squares are dark
  return {1 + (cy + 1) * (s.cols + 2) + (cx + 1), dark ? s.dark_albedo : s.albedo};
}
inline Region chessboardRegion(const Surface& s, double x, double y) {
  return chessboardCell(s, std::floor(x / s.spacing), std::floor(y / s.spacing));
}

// Region of a hit on a prepared surface.
inline Region regionOf(const PreparedSurface& s, double x, double y) {
  if (s.kind == PatternKind::Uniform) return {0, s.surface->albedo};
  if (s.kind == PatternKind::Chessboard) return chessboardRegion(*s.surface, x, y);
  return patternRegion(*s.surface, x, y);
}

// Whether every point of the region with this id lies in one convex set, so that a region
// holding the corners of a pixel holds the whole pixel.
inline bool regionConvex(const PreparedSurface& s, int64_t id) {
  if (s.kind == PatternKind::Uniform) return true;
  if (s.kind == PatternKind::Chessboard) return id != 0;  // squares; not the margin around them
  if (s.surface->pattern == Pattern::Charuco) return id != 0;  // squares, cells, strips
  return s.circles && id != 0;                                 // circles; not the white around them
}

// The image cut into square tiles, with the normalized-coordinate bounds of every ray through
// each tile's pixels (their corner rays' box: rays inside a pixel interpolate its corners).
struct TileGrid {
  static constexpr int kTile = 32;
  int width = 0, height = 0, cols = 0, rows = 0;
  std::vector<Bounds> bounds;  // rows x cols
  // Per pixel, 1 / |(x, y, 1)| of its centre ray (the mean of its corner rays).
  std::vector<float> centre_inv_norm;
  int tileOfPixel(int i, int j) const { return (j / kTile) * cols + i / kTile; }
  // The tile whose bounds hold pixel corner (i, j), 0 <= i <= width, 0 <= j <= height.
  int tileOfCorner(int i, int j) const {
    return std::min(j / kTile, rows - 1) * cols + std::min(i / kTile, cols - 1);
  }
};
TileGrid makeTileGrid(int width, int height, const std::vector<Eigen::Vector2d>& corner_rays);

// Per tile, the surfaces (ascending) a ray through it can hit: those whose bounds meet the
// tile's, less those outside one of their edges over the whole tile and those behind a surface
// that covers the whole tile.
struct TileSurfaces {
  std::vector<int> offset;  // tiles + 1
  std::vector<int16_t> ids;
  std::vector<uint8_t> covers;
  Candidates of(int tile) const {
    const int o = offset[static_cast<size_t>(tile)];
    return {ids.data() + o, covers.data() + o, offset[static_cast<size_t>(tile) + 1] - o};
  }
  int count(int tile) const {
    return offset[static_cast<size_t>(tile) + 1] - offset[static_cast<size_t>(tile)];
  }
};
TileSurfaces tileSurfaces(const TileGrid& grid, const std::vector<PreparedSurface>& surfaces);

// True when the two surfaces are the same (pose, outline, print): bit-identical, so that what a
// tile shows of them is bit-identical too.
bool sameSurface(const Surface& a, const Surface& b);

}  // namespace stria::sim::render
