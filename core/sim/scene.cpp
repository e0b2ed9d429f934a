#include "core/sim/scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/camera/charuco.h"

namespace stria::sim {
namespace {

// A ChArUco board: squares (sx, sy) over [0, cols) x [0, rows) from the local (-s, -s); the
// top-left square dark; markers in the white squares. Each square gets `per_square` ids: the
// square itself (dark squares), or 4 white strips around the marker plus its cells.
Region charucoRegion(const Surface& s, double x, double y) {
  const double fx = std::floor(x / s.spacing) + 1, fy = std::floor(y / s.spacing) + 1;
  if (fx < 0 || fy < 0 || fx > s.cols - 1 || fy > s.rows - 1) return {0, s.albedo};  // margin
  const int sx = static_cast<int>(fx), sy = static_cast<int>(fy);
  const int n = s.marker_cells + 2;
  const int64_t per_square = 5 + static_cast<int64_t>(n) * n;
  const int64_t base = 1 + (static_cast<int64_t>(sy) * s.cols + sx) * per_square;
  if ((sx + sy) % 2 == 0) return {base, s.dark_albedo};
  // Position in the white square and in its marker.
  const double u = x - (sx - 1) * s.spacing, v = y - (sy - 1) * s.spacing;
  const double d = 0.5 * (s.spacing - s.marker);
  if (v < d) return {base + 1, s.albedo};
  if (v >= d + s.marker) return {base + 2, s.albedo};
  if (u < d) return {base + 3, s.albedo};
  if (u >= d + s.marker) return {base + 4, s.albedo};
  const double cell = s.marker / n;
  const int c = std::clamp(static_cast<int>(std::floor((u - d) / cell)), 0, n - 1);
  const int r = std::clamp(static_cast<int>(std::floor((v - d) / cell)), 0, n - 1);
  const int64_t id = base + 5 + static_cast<int64_t>(r) * n + c;
  if (r == 0 || c == 0 || r == n - 1 || c == n - 1) return {id, s.dark_albedo};  // border
  const size_t marker = static_cast<size_t>((sy * s.cols + sx) / 2);
  const size_t bits = static_cast<size_t>(s.marker_cells) * static_cast<size_t>(s.marker_cells);
  const size_t bit = marker * bits + static_cast<size_t>(r - 1) * s.marker_cells + (c - 1);
  return {id, bit < s.marker_bits.size() && s.marker_bits[bit] ? s.albedo : s.dark_albedo};
}

int64_t circleIndexNear(const Surface& s, double x, double y, double* dist) {
  // Check the grid positions around (x, y); grids are small, so a 3x3 neighbourhood is enough.
  const bool asym = s.pattern == Pattern::AsymmetricCircles;
  const int i0 = static_cast<int>(std::lround(y / s.spacing));
  double best = std::numeric_limits<double>::infinity();
  int64_t best_id = -1;
  for (int i = i0 - 1; i <= i0 + 1; ++i) {
    if (i < 0 || i >= s.rows) continue;
    const double shift = asym ? (i % 2) : 0.0;
    const double step = asym ? 2.0 : 1.0;
    const int j0 = static_cast<int>(std::lround((x / s.spacing - shift) / step));
    for (int j = j0 - 1; j <= j0 + 1; ++j) {
      if (j < 0 || j >= s.cols) continue;
      const double cx = (step * j + shift) * s.spacing, cy = i * s.spacing;
      const double d = std::hypot(x - cx, y - cy);
      if (d < best) {
        best = d;
        best_id = static_cast<int64_t>(i) * s.cols + j;
      }
    }
  }
  *dist = best;
  return best_id;
}

Surface polygonSurface(const std::vector<Eigen::Vector3d>& vertices, const Pose& T_cam_obj,
                       double albedo) {
  // Local frame: origin at the first vertex, x along the first edge, z the polygon's normal.
  const Eigen::Vector3d ex = (vertices[1] - vertices[0]).normalized();
  const Eigen::Vector3d ez = ex.cross(vertices[2] - vertices[0]).normalized();
  const Eigen::Vector3d ey = ez.cross(ex);
  Pose T_obj_local = Pose::Identity();
  T_obj_local.linear() << ex, ey, ez;
  T_obj_local.translation() = vertices[0];
  Surface s;
  s.T_cam_surface = T_cam_obj * T_obj_local;
  s.albedo = albedo;
  for (const auto& v : vertices) {
    const Eigen::Vector3d l = T_obj_local.inverse() * v;
    s.polygon.emplace_back(l.x(), l.y());
  }
  return s;
}

}  // namespace

Region patternRegion(const Surface& s, double x, double y) {
  switch (s.pattern) {
    case Pattern::Uniform:
      return {0, s.albedo};
    case Pattern::Chessboard: {
      const double fx = std::floor(x / s.spacing), fy = std::floor(y / s.spacing);
      if (fx < -1 || fy < -1 || fx > s.cols - 1 || fy > s.rows - 1) return {0, s.albedo};  // margin
      const int64_t cx = static_cast<int64_t>(fx), cy = static_cast<int64_t>(fy);
      const bool dark = ((cx + cy) % 2 + 2) % 2 == 0;  // the corner squares are dark
      return {1 + (cy + 1) * (s.cols + 2) + (cx + 1), dark ? s.dark_albedo : s.albedo};
    }
    case Pattern::Charuco:
      return charucoRegion(s, x, y);
    case Pattern::Circles:
    case Pattern::AsymmetricCircles: {
      double d = 0;
      const int64_t id = circleIndexNear(s, x, y, &d);
      if (id >= 0 && d < s.radius) return {1 + id, s.dark_albedo};
      return {0, s.albedo};
    }
  }
  return {0, s.albedo};
}

double circleEdgeDistance(const Surface& s, double x, double y) {
  if (s.pattern != Pattern::Circles && s.pattern != Pattern::AsymmetricCircles)
    return std::numeric_limits<double>::infinity();
  double d = 0;
  if (circleIndexNear(s, x, y, &d) < 0) return std::numeric_limits<double>::infinity();
  return std::abs(d - s.radius);
}

Surface boardSurface(const SimBoard& board, const Pose& T_cam_board) {
  Surface s;
  s.T_cam_surface = T_cam_board;
  s.albedo = board.white_albedo;
  s.dark_albedo = board.black_albedo;
  s.cols = board.spec.cols;
  s.rows = board.spec.rows;
  s.spacing = board.spec.spacing_mm;
  double x0, y0, x1, y1;
  if (board.spec.type == BoardType::Chessboard) {
    s.pattern = Pattern::Chessboard;
    x0 = -s.spacing;
    y0 = -s.spacing;
    x1 = s.cols * s.spacing;
    y1 = s.rows * s.spacing;
  } else if (board.spec.type == BoardType::Charuco) {
    s.pattern = Pattern::Charuco;
    s.marker = board.spec.marker_mm;
    const int markers = s.cols * s.rows / 2;
    for (int id = 0; id < markers; ++id) {
      const cv::Mat bits = charucoMarkerBits(board.spec, id);
      s.marker_cells = bits.rows;
      for (int r = 0; r < bits.rows; ++r)
        for (int c = 0; c < bits.cols; ++c) s.marker_bits.push_back(bits.at<uint8_t>(r, c) ? 1 : 0);
    }
    x0 = -s.spacing;
    y0 = -s.spacing;
    x1 = (s.cols - 1) * s.spacing;
    y1 = (s.rows - 1) * s.spacing;
  } else {
    s.pattern =
        board.spec.type == BoardType::Circles ? Pattern::Circles : Pattern::AsymmetricCircles;
    s.radius = 0.3 * s.spacing;
    const auto pts = board.spec.objectPoints();
    x0 = y0 = std::numeric_limits<double>::infinity();
    x1 = y1 = -x0;
    for (const auto& p : pts) {
      x0 = std::min<double>(x0, p.x);
      y0 = std::min<double>(y0, p.y);
      x1 = std::max<double>(x1, p.x);
      y1 = std::max<double>(y1, p.y);
    }
    x0 -= s.spacing;
    y0 -= s.spacing;
    x1 += s.spacing;
    y1 += s.spacing;
  }
  const double m = board.margin_mm;
  s.polygon = {{x0 - m, y0 - m}, {x1 + m, y0 - m}, {x1 + m, y1 + m}, {x0 - m, y1 + m}};
  return s;
}

void addObjectSurfaces(const SimObject& o, const Pose& T_cam_base, Scene& scene) {
  const Pose T_cam_obj = T_cam_base * o.T_base_object;
  if (o.type == ObjectType::Plane) {
    const double hx = o.size_x_mm / 2, hy = o.size_y_mm / 2;
    scene.surfaces.push_back(polygonSurface(
        {{-hx, -hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0}}, T_cam_obj, o.albedo));
    return;
  }
  // Prism: triangle (-w/2, 0), (w/2, 0), (0, h) in x-z, extruded along y over [-L/2, L/2].
  const double hw = o.width_mm / 2, h = o.height_mm, hl = o.length_mm / 2;
  const Eigen::Vector3d a0(-hw, -hl, 0), b0(hw, -hl, 0), c0(0, -hl, h);
  const Eigen::Vector3d a1(-hw, hl, 0), b1(hw, hl, 0), c1(0, hl, h);
  scene.surfaces.push_back(polygonSurface({a0, c0, c1, a1}, T_cam_obj, o.albedo));  // left slope
  scene.surfaces.push_back(polygonSurface({b0, b1, c1, c0}, T_cam_obj, o.albedo));  // right slope
  scene.surfaces.push_back(polygonSurface({a0, b0, c0}, T_cam_obj, o.albedo));      // -y end
  scene.surfaces.push_back(polygonSurface({a1, c1, b1}, T_cam_obj, o.albedo));      // +y end
}

}  // namespace stria::sim
