#pragma once
// What the virtual camera looks at: flat convex polygons in the camera frame, each uniform or
// printed with a calibration pattern. Boards, planes and prisms are all built from these.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/transform.h"
#include "core/sim/rig.h"

namespace stria::sim {

enum class Pattern { Uniform, Chessboard, Circles, AsymmetricCircles, Charuco };

struct Surface {
  // The surface is the local z = 0 plane of this frame; `polygon` is convex, in local x, y (mm).
  Pose T_cam_surface = Pose::Identity();
  std::vector<Eigen::Vector2d> polygon;
  Pattern pattern = Pattern::Uniform;
  double albedo = 0.5;  // uniform surfaces and the white of patterns
  double dark_albedo = 0.05;
  // Pattern geometry in local coordinates: chessboard inner corners at (i s, j s); circle centres
  // at BoardSpec::objectPoints(); radius for circles. ChArUco: cols x rows squares of `spacing`
  // from (-s, -s) (inner corner 0 at the origin, BoardSpec::objectPoints()), markers of side
  // `marker` centred in the white squares, each (marker_cells + 2)^2 cells with a black border
  // of one cell; marker_bits holds marker_cells^2 bits per marker (1 = white), row by row,
  // marker after marker in id order (row by row over the white squares from the top left).
  int cols = 0, rows = 0;
  double spacing = 0, radius = 0;
  double marker = 0;
  int marker_cells = 0;
  std::vector<uint8_t> marker_bits;
};

struct Scene {
  std::vector<Surface> surfaces;
};

// Region of a surface a point falls in: two points with the same region have the same albedo,
// and chessboard and ChArUco regions are convex (every square, marker cell and each of the four
// strips of white around a marker its own region). Returns the albedo too.
struct Region {
  int64_t id = -1;
  double albedo = 0;
};
Region patternRegion(const Surface& s, double x, double y);
// Distance from (x, y) to the nearest circle edge of a circle-grid surface (+inf otherwise).
double circleEdgeDistance(const Surface& s, double x, double y);

Surface boardSurface(const SimBoard& board, const Pose& T_cam_board);
void addObjectSurfaces(const SimObject& object, const Pose& T_cam_base, Scene& scene);

}  // namespace stria::sim
