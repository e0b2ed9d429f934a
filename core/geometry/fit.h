#pragma once
// Least-squares plane and line fits (SVD of the centred points) with residuals, RANSAC plane
// detection, and plane/ray intersections. Units are whatever the points use (mm in Stria).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace stria {

// normal.dot(p) + d = 0 with |normal| = 1.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0;
  double signedDistance(const Eigen::Vector3d& p) const { return normal.dot(p) + d; }
};

struct PlaneFit {
  Plane plane;                    // normal oriented so its largest-magnitude component is positive
  double rms = 0;                 // of the residuals
  double max_abs = 0;             // largest |residual|
  std::vector<double> residuals;  // signed distance of each point, in input order
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

// Throws std::invalid_argument for fewer than 3 points, non-finite points, or (near-)collinear
// points (second singular value below 1e-9 of the first).
PlaneFit fitPlane(const std::vector<Eigen::Vector3d>& points);

struct Line3 {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       // the centroid for a fit
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit
};
struct LineFit {
  Line3 line;
  double rms = 0;
  std::vector<double> residuals;  // perpendicular distance (>= 0) of each point
};
// Throws std::invalid_argument for fewer than 2 points, non-finite or coincident points.
// Direction oriented so its largest-magnitude component is positive.
LineFit fitLine(const std::vector<Eigen::Vector3d>& points);

struct Line2d {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // unit
};
struct LineFit2d {
  Line2d line;
  double rms = 0;
  // Signed distance along the left normal (-direction.y, direction.x).
  std::vector<double> residuals;
};
// 2D variant (a separate name so braced point lists are not ambiguous).
LineFit2d fitLine2d(const std::vector<Eigen::Vector2d>& points);

struct RansacOptions {
  double inlier_threshold = 0;  // max |distance| of an inlier; must be > 0
  int max_iterations = 1000;
  double confidence = 0.999;  // in (0, 1); drives the adaptive iteration count
  uint64_t seed = 1;          // same seed and points -> same result
  int min_inliers = 3;
  void check() const;  // throws std::invalid_argument naming the bad field
};

struct RansacPlaneResult {
  PlaneFit fit;              // least-squares fit on the inliers (residuals follow `inliers`)
  std::vector<int> inliers;  // indices into the input, ascending
  int iterations = 0;        // sampling iterations actually run
};

// Throws std::invalid_argument when there are fewer than max(3, min_inliers) points or the
// options are invalid, std::runtime_error when no plane has min_inliers inliers.
RansacPlaneResult ransacPlane(const std::vector<Eigen::Vector3d>& points,
                              const RansacOptions& options);

// The common point of three planes. Throws std::invalid_argument when the normals are
// (near-)dependent: |n1 . (n2 x n3)| < 1e-9.
Eigen::Vector3d intersectPlanes(const Plane& a, const Plane& b, const Plane& c);

// origin + t * dir for t >= 0 on the plane; nullopt when the ray is parallel to the plane or the
// plane is behind the origin. Throws std::invalid_argument for a zero direction.
std::optional<Eigen::Vector3d> intersectRayPlane(const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& dir, const Plane& plane);

}  // namespace stria
