#pragma once
// Board presentations for the galvo capture on the virtual rig: the robot holds the board in
// front of the camera at a different distance and tilt for each board pose (the laser planes
// need stripes at several depths). An operator action on the virtual rig only (it uses the rig's
// truth to find the square-on pose), what an engineer does by jogging a real robot; used by the
// galvo wizard and `stria capture galvo --devices virtual`.
#include <Eigen/Core>
#include <optional>

#include "core/devices/robot.h"
#include "core/sim/virtual_cell.h"

namespace stria::sim {

struct BoardPresentation {
  double distance_mm = 750;  // board centre from the camera, along the optical axis
  double tilt_deg = 0;       // then tilted about an axis in the flange's xy plane ...
  double tilt_axis_deg = 0;  // ... at this angle from the flange's x axis
};

// The k-th presentation (k >= 0; the table repeats).
BoardPresentation galvoBoardPresentation(int k);

// The virtual cell's square-on joints at the distance, tilted about the flange with the robot's
// own kinematics (seeded at the square-on joints), as an operator presents it: the board 15 mm
// clear of the table and the prism there and 5 mm on the joint move from where the robot is
// (else the tilt the other way or halved, or a little nearer the camera). nullopt when the robot
// cannot reach it.
std::optional<Eigen::VectorXd> presentationJoints(const sim::VirtualCell& cell,
                                                  devices::Robot& robot,
                                                  const BoardPresentation& presentation);

}  // namespace stria::sim
