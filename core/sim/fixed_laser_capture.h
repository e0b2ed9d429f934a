#pragma once
// Capture sets of a rig with a fixed line laser (`galvo: none`): the laser plane's calibration
// set (the robot holding the board where the line crosses it) and plain plates on stands under
// the line, each a one-frame scan whose true plane the truth keeps.
#include "core/sim/capture.h"

namespace stria::sim {

struct LaserCapturePlan {
  int poses = 4;
  double exposure = 0.5;  // relative, for the laser-on image (the laser-off one at 1.0)
};
// laser/pose_NNN/laser_off.png, laser_on.png, capture.yaml (one laser image, at 0 V), pose.yaml.
void captureLaserSet(CaptureContext& ctx, const LaserCapturePlan& plan, const Progress& progress);

struct PlateCapturePlan {
  int plates = 3;
  double size_x_mm = 300, size_y_mm = 240;
  double albedo = 0.6;
  double exposure = 0.5;
};
// scan/plate_NNN/laser_off.png, frame_0000.png, scan.yaml: a plain plate at a different depth
// and tilt each, the line across it; ground truth: scans[].T_cam_plate.
void capturePlates(CaptureContext& ctx, const PlateCapturePlan& plan, const Progress& progress);

}  // namespace stria::sim
