#pragma once
// The prism-corner test: which triple of planar regions forms the convex corner of the prism's
// two slanted faces and its end face, as the spec describes it (angles, convexity, the faces
// meeting at the corner, face extents). Used by locatePrism(); public for tests and diagnostics.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/geometry/fit.h"
#include "core/geometry/transform.h"
#include "core/target/plane_regions.h"
#include "core/target/prism.h"

namespace stria {

// The target frame (prism.h's convention) of a corner from the outward normals of the two
// slanted faces (a, b, any order) and of the end face. Sets *a_is_left when face a is on the
// frame's -y side. Throws std::invalid_argument when n_a and n_b are (near-)parallel.
Pose prismTargetFrame(const Eigen::Vector3d& n_a, const Eigen::Vector3d& n_b,
                      const Eigen::Vector3d& n_end, const Eigen::Vector3d& vertex, bool* a_is_left);

struct CornerCandidate {
  std::array<int, 3> regions{};  // face_left, face_right, end: indices into the regions
  std::array<Plane, 3> planes;   // same order, normals pointing out of the prism
  Eigen::Vector3d vertex = Eigen::Vector3d::Zero();
  Pose T_frame_target = Pose::Identity();
  std::vector<std::string> failures;  // checks that rule the corner out, measured vs expected
  std::vector<std::string> notes;     // tolerated deviations: regions shorter than the spec
  double penalty = 0;                 // lower is a better match; compares valid candidates
  double excess = 0;                  // how far the failed checks are beyond tolerance
  // The worst kind of failure: 0 sizes only, 1 angles, 2 not a convex corner or the faces not
  // meeting at it (a real corner with wrong angles is the more telling miss).
  int severity = 0;
  bool valid() const { return failures.empty(); }
};

// The voxel of the detection step: options.voxel_mm, or when 0 min(W, H, L) / 20 but >= 1 mm.
double detectionVoxel(const PrismLocateOptions& options);

// Every assignment of (left, right, end) roles to every triple of regions, valid or not. With
// `screen`, assignments whose angles are far off (3 tolerances) skip the other checks (their
// failures then list only the angles).
std::vector<CornerCandidate> evaluateCorners(const std::vector<PlaneRegion>& regions,
                                             const PrismLocateOptions& options, bool screen = true);

// "#3 (412 points, plane 2)"
std::string describeRegion(const std::vector<PlaneRegion>& regions, int index);

}  // namespace stria
