#pragma once
// Scan frames -> organized cloud (Eq. 4): per frame the stripe centres, each undistorted into a
// camera ray and intersected with the laser plane at that frame's voltage. One cloud row per
// frame, one column per image line; frames are processed in parallel.
#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/galvo/galvo_model.h"
#include "core/geometry/fit.h"
#include "core/geometry/progress.h"
#include "core/scan/cloud.h"
#include "core/stripe/stripe.h"

namespace stria {

struct ScanFrame {
  cv::Mat image;   // mono 8 or 16 bit
  double voltage;  // V
};

// `stripe.direction` should be Rows or Cols (Auto is resolved on the first frame so that every
// row of the cloud uses the same line layout).
OrganizedCloud processScanFrames(const std::vector<ScanFrame>& frames, const CameraModel& camera,
                                 const GalvoModel& galvo, StripeOptions stripe,
                                 const Progress& progress = {});

// A fixed laser (no galvo, calibration file's laser section): every frame's stripe intersected
// with the same plane (camera frame, n . x + d = 0); the frames' voltages are ignored.
OrganizedCloud processScanFrames(const std::vector<ScanFrame>& frames, const CameraModel& camera,
                                 const Plane& laser, StripeOptions stripe,
                                 const Progress& progress = {});

// Any plane per voltage (camera frame, unit normal): e.g. a perfect calibration's true planes,
// to measure the floor the rest of the chain leaves.
OrganizedCloud processScanFrames(const std::vector<ScanFrame>& frames, const CameraModel& camera,
                                 const std::function<Plane(double voltage)>& plane_at,
                                 StripeOptions stripe, const Progress& progress = {});

// One frame into row `row` of `cloud` (which must have the matching width).
void processScanFrame(const ScanFrame& frame, const CameraModel& camera, const GalvoModel& galvo,
                      const StripeOptions& stripe, int row, OrganizedCloud* cloud);

}  // namespace stria
