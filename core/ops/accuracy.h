#pragma once
// Accuracy figures against the virtual rig's truth, for `stria demo` and the tests. The only
// code besides tests that compares with ground truth; estimation code never calls it.
#include <vector>

#include "core/galvo/galvo_model.h"
#include "core/geometry/fit.h"
#include "core/scan/cloud.h"
#include "core/sim/rig.h"

namespace stria::ops {

struct PlaneErrors {
  double worst_angle_deg = 0;  // between the estimated and the true plane normals
  double worst_offset_mm = 0;  // at the true plane's point nearest (0, 0, 900) mm in cam
};

// Estimated laser planes against the rig's nominal (jitter-free) planes at `voltages`.
PlaneErrors galvoPlaneErrors(const sim::Rig& rig, const GalvoModel& model,
                             const std::vector<double>& voltages);

struct SurfaceErrors {
  size_t points = 0;
  double rms_to_plane_mm = 0;  // distance of the points to the true plane
  double point_rms_mm = 0;     // distance to where each point's camera ray meets the true plane
  double flatness_mm = 0;      // RMS about the points' own best-fit plane
};

// Cloud points (camera frame) within `band_mm` of the true plane `truth_cam`.
SurfaceErrors planeScanErrors(const OrganizedCloud& cloud, const Plane& truth_cam, double band_mm);

// The rig's first plane object (the table) in the camera frame.
Plane tablePlaneInCamera(const sim::Rig& rig);

}  // namespace stria::ops
