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

// Estimated laser planes against the rig's nominal (jitter-free) planes at `voltages`, the true
// planes first turned by `R_frame` (true camera frame -> the frame the estimate lives in).
PlaneErrors galvoPlaneErrors(const sim::Rig& rig, const GalvoModel& model,
                             const std::vector<double>& voltages,
                             const Eigen::Matrix3d& R_frame = Eigen::Matrix3d::Identity());

// The frame a calibrated camera model defines, against the true one: a principal-point error
// (dcx, dcy) turns every ray by about (dcx / fx, dcy / fy) rad, so everything measured with that
// model (board poses, laser planes, clouds) lives in a frame turned by that much. At 900 mm,
// 0.05 px of cx moves a plane 0.02 mm. A hand-eye calibration made with the same model absorbs
// it; galvoPlaneErrors(..., calibratedCameraFrame(...)) is the laser-plane method's own error.
Eigen::Matrix3d calibratedCameraFrame(const CameraModel& truth, const CameraModel& calibrated);

struct SurfaceErrors {
  size_t points = 0;
  double rms_to_plane_mm = 0;  // distance of the points to the true plane
  double point_rms_mm = 0;     // distance to where each point's camera ray meets the true plane
  double flatness_mm = 0;      // RMS about the points' own best-fit plane
};

// Cloud points (camera frame) within `band_mm` of the true plane `truth_cam`.
SurfaceErrors planeScanErrors(const OrganizedCloud& cloud, const Plane& truth_cam, double band_mm);

// The table on its own: cloud points (camera frame) within `band_mm` of the rig's table plane and
// more than `margin_mm` outside the footprint of every prism on it, so that the prism's edges and
// the stripe's step onto it are not scored as the plate.
SurfaceErrors tableScanErrors(const OrganizedCloud& cloud, const sim::Rig& rig, double band_mm,
                              double margin_mm);

// The rig's first plane object (the table) in the camera frame.
Plane tablePlaneInCamera(const sim::Rig& rig);

}  // namespace stria::ops
