#pragma once
// Planar regions of a cloud: voxel downsampling, isolated-point removal, local normals, then
// sequential RANSAC (largest plane first) where each plane's inliers are split into connected
// regions. A plane may hold several disjoint regions (the table around an object, coplanar faces
// of different objects); each region gets its own least-squares plane.
//
// With support_diameter_mm set, the support planes (the table, a wall: planes with a region wider
// than that) are extracted first; what is left is split into objects (connected groups of
// samples), and each object gets its own sequential RANSAC of up to max_planes planes, so clutter
// elsewhere on the table does not use up the plane budget of the object of interest.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/fit.h"
#include "core/geometry/progress.h"

namespace stria {

struct PlaneRegionOptions {
  double voxel_mm = 2;         // downsampling grid; should be >= the point spacing
  double inlier_mm = 0.5;      // RANSAC distance threshold
  double normal_tol_deg = 20;  // local normal vs plane normal for a region's core points
  int max_planes = 10;         // sequential RANSAC rounds
  int min_points = 30;         // smallest region (downsampled points) kept; also RANSAC min_inliers
  uint64_t seed = 1;
  double support_diameter_mm = 0;  // wider regions are support planes; 0 = no object split
  void check() const;              // throws std::invalid_argument naming the field
};

struct PlaneRegion {
  Plane plane;  // least-squares fit on `points` (sign as fitPlane's)
  double rms_mm = 0;
  std::vector<Eigen::Vector3d> points;  // downsampled points of the region
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  int plane_index = 0;        // RANSAC plane it came from (0 = the first, the largest)
  bool support = false;       // a support plane's region (wider than support_diameter_mm)
  std::vector<int> adjacent;  // indices of the regions whose points touch this one's
};

struct PlaneRegions {
  std::vector<PlaneRegion> regions;
  int planes = 0;             // RANSAC planes extracted
  int objects = 0;            // groups of samples left after removing the support planes
  int capped_objects = 0;     // objects whose RANSAC stopped at max_planes
  size_t input_points = 0;    // finite input points
  size_t sampled_points = 0;  // after downsampling and isolated-point removal
  double spacing_mm = 0;      // sample spacing used for neighbourhoods (>= voxel_mm)
};

// Throws std::invalid_argument for bad options; skips non-finite points. progress may cancel.
PlaneRegions extractPlaneRegions(const std::vector<Eigen::Vector3d>& points,
                                 const PlaneRegionOptions& options, const Progress& progress = {});

}  // namespace stria
