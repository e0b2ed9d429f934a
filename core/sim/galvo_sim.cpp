#include "core/sim/galvo_sim.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stria::sim {

double mirrorAngle(const SimGalvo& g, double voltage) {
  return (g.angle_at_zero_deg + g.deg_per_volt * voltage) * M_PI / 180.0;
}

LaserSheet fixedLaserSheet(const Rig& rig) {
  const Pose& T = rig.laser.T_cam_laser;
  LaserSheet s;
  s.normal = T.linear().col(1).normalized();  // the sheet spans the laser's x (fan) and z (beam)
  s.source = T.translation();
  s.d = -s.normal.dot(s.source);
  s.sigma_mm = rig.laser.sheet_sigma_mm;
  s.power = rig.laser.power;
  return s;
}

LaserSheet laserSheetAtAngle(const Rig& rig, double theta) {
  if (!rig.has_galvo) return fixedLaserSheet(rig);
  const SimLaser& laser = rig.laser;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d m(0, std::cos(theta), std::sin(theta));
  const double e = rig.galvo.mirror_offset_mm;
  // Fan plane: through the laser origin, containing the axis direction and the beam.
  const Eigen::Vector3d n_fan = x.cross(laser.direction_galvo).normalized();
  // Mirror image about the surface {p : m.p = e}.
  const Eigen::Vector3d n_out = n_fan - 2 * n_fan.dot(m) * m;
  const Eigen::Vector3d source = laser.origin_galvo_mm - 2 * (m.dot(laser.origin_galvo_mm) - e) * m;
  const Pose& T = rig.galvo.T_cam_galvo;
  LaserSheet s;
  s.normal = (T.linear() * n_out).normalized();
  s.source = T * source;
  s.d = -s.normal.dot(s.source);
  s.sigma_mm = laser.sheet_sigma_mm;
  s.power = laser.power;
  return s;
}

LaserSheet GalvoSim::command(double voltage) {
  if (!rig_.has_galvo) {
    if (voltage != 0)
      throw std::out_of_range("galvo: the rig '" + rig_.name +
                              "' has a fixed laser (galvo: none); only 0 V can be commanded");
    last_angle_ = 0;
    return fixedLaserSheet(rig_);
  }
  const SimGalvo& g = rig_.galvo;
  if (!(voltage >= g.voltage_min && voltage <= g.voltage_max))
    throw std::out_of_range("galvo: voltage " + std::to_string(voltage) + " V outside [" +
                            std::to_string(g.voltage_min) + ", " + std::to_string(g.voltage_max) +
                            "] V");
  double theta = mirrorAngle(g, voltage);
  // The jitter is specified on the beam (as galvo datasheets' repeatability in optical angle);
  // the mirror turns half as far.
  if (jitter_on_ && g.angle_jitter_deg > 0)
    theta += std::normal_distribution<double>(0.0, 0.5 * g.angle_jitter_deg * M_PI / 180.0)(rng_);
  last_angle_ = theta;
  return laserSheetAtAngle(rig_, theta);
}

}  // namespace stria::sim
