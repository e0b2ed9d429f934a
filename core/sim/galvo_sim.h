#pragma once
// The virtual galvo and laser: the fan plane of a line laser reflected by a mirror that turns
// about an axis offset from its surface. Gives the laser sheet in the camera frame for a command
// voltage, with the mechanical angle jitter of a real galvo.
#include <random>

#include "core/sim/renderer.h"
#include "core/sim/rig.h"

namespace stria::sim {

// Mechanical mirror angle (radians) at `voltage` without jitter.
double mirrorAngle(const SimGalvo& galvo, double voltage);
// The reflected sheet at mechanical angle `theta` (radians), in the camera frame; on a rig
// without galvo the fixed laser's sheet whatever `theta`.
LaserSheet laserSheetAtAngle(const Rig& rig, double theta);
// The sheet of a rig without galvo (`galvo: none`), in the camera frame.
LaserSheet fixedLaserSheet(const Rig& rig);

class GalvoSim {
 public:
  GalvoSim(const Rig& rig, uint64_t seed) : rig_(rig), rng_(seed) {}
  // Commands `voltage` (throws std::out_of_range outside the rig's range); the mirror lands at
  // the nominal angle plus jitter. A fixed laser takes 0 V only and has no jitter.
  LaserSheet command(double voltage);
  double lastAngle() const { return last_angle_; }
  void setJitterEnabled(bool on) { jitter_on_ = on; }

 private:
  const Rig& rig_;
  std::mt19937_64 rng_;
  double last_angle_ = 0;
  bool jitter_on_ = true;
};

}  // namespace stria::sim
