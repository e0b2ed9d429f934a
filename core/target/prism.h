#pragma once
// The triangular-prism positioning target (paper 4.1): a prism lies on the table on one of its
// rectangular faces; its target point is an end of the apex ridge, the convex corner where the two
// slanted faces and one triangular end face meet. locatePrism() finds that corner in a scanned
// point cloud and returns the vertex and a target frame.
//
// Prism geometry (spec W x H x L): cross-section an isosceles triangle of base width W and height
// H (apex at the top), extruded along L. Each slanted face is S = sqrt((W/2)^2 + H^2) wide and L
// long and makes atan(2H/W) with the table; their outward normals make pi - 2 atan(W / 2H).
//
// Target frame convention (shared by every target in core/target/): the frame's z axis is the
// OUTWARD surface normal, so a tool approaching along the target's -z touches it from outside.
// For the prism:
//   origin = the vertex (the three fitted planes intersected),
//   z      = the outward bisector of the two slanted faces' normals (up, away from the prism),
//   x      = along the ridge, from the vertex into the prism,
//   y      = z x x.
// "face_left" is the slanted face on the -y side of that frame, "face_right" the one on +y.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/fit.h"
#include "core/geometry/progress.h"
#include "core/geometry/transform.h"

namespace stria {

struct PrismSpec {
  double width_mm = 60;   // W: base of the triangular cross-section
  double height_mm = 40;  // H: apex height above the base
  double length_mm = 80;  // L: length of the ridge
  // Throws std::invalid_argument naming the field when a value is not finite and > 0.
  void check() const;
};

// "W,H,L" or "WxHxL" (x or X, blanks allowed around numbers), in mm -> spec. Throws
// std::invalid_argument quoting the text.
PrismSpec parsePrismSpec(const std::string& text);
// "60 x 40 x 80 mm"
std::string toString(const PrismSpec& spec);

// Derived geometry of a spec.
double prismSlantWidth(const PrismSpec& spec);        // S, mm
double prismSlantNormalAngle(const PrismSpec& spec);  // angle between slanted outward normals, rad

// How the corner is found (see plane_regions.h, prism_corner.h, prism_refine.h): the cloud is
// voxel-downsampled; the table (planes wider than any prism face) is extracted first by RANSAC;
// the rest splits into objects, each searched by sequential RANSAC for planes, each plane split
// into connected regions. Every triple of regions is tested as the corner: outward normals at the
// spec's angles, convex, the planes meeting near all three regions' points, face extents within
// the spec. The best match is re-fitted on the full cloud and intersected.
struct PrismLocateOptions {
  PrismSpec prism;
  double inlier_mm = 0.5;    // RANSAC distance threshold
  double angle_tol_deg = 4;  // tolerance on the dihedral angles vs the spec
  // Tolerance on face extents vs the spec. Faces shorter than the spec are tolerated (warnings)
  // down to 40 % (occlusion), longer ones are not. Also the base of the tolerance on how near the
  // planes' intersection must be to each face's points (plus 6 voxels for the sampling).
  double size_tol_mm = 6;
  int max_planes = 10;        // planes extracted by sequential RANSAC (per object) before giving up
  uint64_t seed = 1;          // RANSAC seed: same seed and cloud -> same result
  double voxel_mm = 0;        // detection grid, >= the point spacing; 0 = max(1, min(W, H, L) / 20)
  double edge_trim_mm = 1.5;  // final fits skip points this close to another face's plane
  void check() const;         // throws std::invalid_argument naming the field
};

struct LocatedPlane {
  std::string role;  // "face_left", "face_right", "end", or "other"
  Plane plane;       // normal pointing OUT of the prism
  double rms_mm = 0;
  int inliers = 0;  // points of the final least-squares fit
};

struct PrismLocation {
  Eigen::Vector3d vertex = Eigen::Vector3d::Zero();  // in the cloud's frame, mm
  // Target frame in the cloud's frame (see the convention at the top of this file).
  Pose T_frame_target = Pose::Identity();
  std::vector<LocatedPlane> planes;  // face_left, face_right, end
  double ridge_length_mm = 0;        // measured extent of the ridge from inlier points
  std::vector<std::string> warnings;
};

// Finds the prism corner in `points` (cloud frame, mm; non-finite points are skipped).
// Throws std::invalid_argument for < 100 valid points or bad options; std::runtime_error with a
// message saying how many planes were found and what did not match the spec (and by how much)
// when no corner matching the prism is found; stria::Cancelled when `progress` returns false.
PrismLocation locatePrism(const std::vector<Eigen::Vector3d>& points,
                          const PrismLocateOptions& options = {}, const Progress& progress = {});

}  // namespace stria
