#pragma once
// A target at a point the user picked on the cloud, with the local surface normal (paper 4.1's
// "picked point"). Target frame convention as for the prism (see prism.h): z is the OUTWARD
// surface normal -- here the side facing the viewpoint, the side the sensor saw -- so a tool
// approaching along the target's -z touches the surface from outside.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/transform.h"

namespace stria {

struct PickedTarget {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // `picked` projected onto the local plane
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, oriented towards the viewpoint
  double rms_mm = 0;                                  // of the local plane fit
  int neighbours = 0;                                 // points within radius_mm of `picked`
  int inliers = 0;  // of those, kept by the fit's residual clipping
  // Origin = point; z = normal; x = the cloud frame's x axis projected onto the tangent plane (its
  // y axis when x is within 30 deg of the normal); y = z x x.
  Pose T_frame_target = Pose::Identity();
};

// Least-squares plane through the points within radius_mm of `picked` (residuals beyond 3 sigma,
// robust, are clipped and the plane re-fitted). Throws std::invalid_argument for a non-finite
// picked point or viewpoint or a radius that is not finite and > 0; std::runtime_error when fewer
// than 6 points lie within the radius (the message gives the radius and the count), when they are
// collinear, or when the viewpoint lies on the fitted plane. Non-finite points are skipped.
PickedTarget pickedPointTarget(const std::vector<Eigen::Vector3d>& points,
                               const Eigen::Vector3d& picked, const Eigen::Vector3d& viewpoint,
                               double radius_mm = 5.0);

}  // namespace stria
