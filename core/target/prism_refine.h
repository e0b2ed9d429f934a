#pragma once
// Final fits of a detected prism corner on the full-resolution cloud: each face is re-fitted by
// least squares on the points of its own face region, leaving out the points within
// edge_trim_mm of the other faces' planes (and of planes adjacent to the face, e.g. the table),
// where the scanner's edge effects bias points; residual outliers are clipped (3 sigma, MAD).
// Points are re-selected and the faces re-fitted in three passes, then the planes intersected.
#include <Eigen/Core>
#include <vector>

#include "core/target/plane_regions.h"
#include "core/target/prism.h"
#include "core/target/prism_corner.h"

namespace stria {

// `points` are the finite points of the cloud. Adds warnings (short ridge, few points on a face,
// large residuals) but throws only std::runtime_error when a face keeps fewer than 10 points.
PrismLocation refinePrismCorner(const std::vector<Eigen::Vector3d>& points,
                                const std::vector<PlaneRegion>& regions,
                                const CornerCandidate& corner, const PrismLocateOptions& options);

}  // namespace stria
