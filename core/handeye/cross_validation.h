#pragma once
// Leave-one-pose-out cross-validation of a hand-eye calibration (as mrcal does for intrinsics):
// for each station, X and Y are solved again without it (linear, then the same refinement), and
// its board pose is predicted from its robot pose, A_i = X^-1 * B_i * Y, and compared with what
// the camera measured there: the board-pose error (mm, deg) and, with images, the reprojection
// RMS of its corners under the predicted pose. This is the error a new station would see, which
// the residuals of a fit that saw every station understate. The spread of X and Y over the folds
// (jackknife) estimates their own uncertainty from the data, robot pose noise included.
#include <string>
#include <vector>

#include "core/camera/camera_model.h"
#include "core/geometry/progress.h"
#include "core/handeye/problem.h"
#include "core/handeye/refine_images.h"
#include "core/handeye/refine_pairs.h"

namespace stria::handeye {

struct HeldOutPose {
  std::string name;
  double trans_mm = 0;    // predicted vs measured board origin, in the camera frame
  double rot_deg = 0;     // angle between predicted and measured board orientation
  double reproj_px = -1;  // corner RMS under the predicted pose; -1 without an image
};

struct CrossValidation {
  std::vector<HeldOutPose> per_pose;  // in the problem's order
  double trans_mm = 0, rot_deg = 0;   // means over the folds
  double rms_px = -1;                 // RMS over the held-out corners; -1 without images
  // Jackknife 1-sigma of X and Y: sqrt((n-1)/n * sum |d_i - mean d|^2) over the folds' solutions,
  // d = translation (mm) or rotation vector (deg) relative to the mean.
  double X_std_mm = 0, X_std_deg = 0, Y_std_mm = 0, Y_std_deg = 0;
  // Stations whose held-out error stands out: over 3x the median of the others and over 1 mm or
  // 0.1 deg (a wrong or mislabelled pose); named in the problem's names.
  std::vector<std::string> outlier_poses;
};

// With images: `observations` one per pair (as refineWithImages) and the camera; without
// (empty `observations`): the pose-pair refinement with `pair_options`. Needs >= 4 pairs.
// Progress per fold; throws Cancelled when the callback asks to stop.
CrossValidation crossValidate(const Problem& problem,
                              const std::vector<BoardObservation>& observations,
                              const CameraModel& camera, const ImageRefineOptions& image_options,
                              const PairRefineOptions& pair_options, const Progress& progress = {});

}  // namespace stria::handeye
