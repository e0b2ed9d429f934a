#pragma once
// What the virtual camera looks at: flat convex polygons in the camera frame, each uniform or
// printed with a calibration pattern. Boards, planes and prisms are all built from these.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/transform.h"
#include "core/sim/rig.h"

namespace stria::sim {

enum class Pattern { Uniform, Chessboard, Circles, AsymmetricCircles };

struct Surface {
  // The surface is the local z = 0 plane of this frame; `polygon` is convex, in local x, y (mm).
  Pose T_cam_surface = Pose::Identity();
  std::vector<Eigen::Vector2d> polygon;
  Pattern pattern = Pattern::Uniform;
  double albedo = 0.5;  // uniform surfaces and the white of patterns
  double dark_albedo = 0.05;
  // Pattern geometry in local coordinates: chessboard inner corners at (i s, j s); circle centres
  // at BoardSpec::objectPoints(); radius for circles.
  int cols = 0, rows = 0;
  double spacing = 0, radius = 0;
};

struct Scene {
  std::vector<Surface> surfaces;
};

// Region of a surface a point falls in: two points with the same region have the same albedo,
// and chessboard regions are convex. Returns the albedo too.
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
