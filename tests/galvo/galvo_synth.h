#pragma once
// A synthetic physical galvo for the galvo tests: a fan laser reflected by a mirror that turns
// about the galvo x axis, its surface `mirror_offset_mm` off the axis. Only the tests read the
// truth; the calibration sees the stripe points alone.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/galvo/laser_plane.h"
#include "core/geometry/fit.h"
#include "core/geometry/transform.h"

#include "support/expect_throw.h"

namespace stria::test {

constexpr double kDeg = M_PI / 180;

struct SynthGalvo {
  Pose T_cam_galvo = Pose::Identity();
  Eigen::Vector3d laser_g{0, 60, 0};    // laser position, galvo frame
  Eigen::Vector3d beam_in_g{0, -1, 0};  // central beam direction toward the mirror
  double mirror_offset_mm = 0;          // e
  double theta0 = 45 * kDeg;            // mechanical angle at 0 V
  double k = 1.5 * kDeg;                // rad per volt
  double k2 = 0;                        // rad per volt^2 (a non-linear galvo)
  double jitter_rad = 0.001 * kDeg;     // 1 sigma per command, mechanical

  // Camera at the origin, galvo at (250, 0, 0), axis along the camera y axis, the beam at 0 V
  // toward (0, 0, 900) with 45 deg incidence on the mirror.
  static SynthGalvo paperRig(double e) {
    SynthGalvo g;
    g.mirror_offset_mm = e;
    const Eigen::Vector3d pos(250, 0, 0);
    const Eigen::Vector3d x = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d z = (Eigen::Vector3d(0, 0, 900) - pos).normalized();
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = z.cross(x);
    R.col(2) = z;
    g.T_cam_galvo.linear() = R;
    g.T_cam_galvo.translation() = pos;
    return g;
  }

  double theta(double u) const { return theta0 + k * u + k2 * u * u; }
  Eigen::Vector3d mirrorNormal(double th) const { return {0, std::cos(th), std::sin(th)}; }

  // The outgoing laser plane at mechanical angle th, camera frame.
  Plane planeAtAngle(double th) const {
    const Eigen::Vector3d m = mirrorNormal(th);
    const Eigen::Vector3d nf = Eigen::Vector3d::UnitX().cross(beam_in_g).normalized();
    const Eigen::Vector3d n = nf - 2 * nf.dot(m) * m;
    const Eigen::Vector3d Lp = laser_g - 2 * (m.dot(laser_g) - mirror_offset_mm) * m;
    Plane p;
    p.normal = T_cam_galvo.linear() * n.normalized();
    p.d = -p.normal.dot(T_cam_galvo * Lp);
    return p;
  }
  Plane truePlane(double u) const { return planeAtAngle(theta(u)); }

  // The central beam after the mirror at angle th (camera frame): hit point and direction.
  void centralBeam(double th, Eigen::Vector3d* hit, Eigen::Vector3d* dir) const {
    const Eigen::Vector3d m = mirrorNormal(th);
    const double t = (mirror_offset_mm - m.dot(laser_g)) / m.dot(beam_in_g);
    *hit = T_cam_galvo * Eigen::Vector3d(laser_g + t * beam_in_g);
    *dir = T_cam_galvo.linear() * (beam_in_g - 2 * beam_in_g.dot(m) * m);
  }
  // The point `dist` mm along the true central beam at voltage u (on the true plane).
  Eigen::Vector3d beamPoint(double u, double dist = 900) const {
    Eigen::Vector3d h, d;
    centralBeam(theta(u), &h, &d);
    return h + dist * d;
  }
};

struct SynthOptions {
  int poses = 4;
  double noise_mm = 0.02;  // along the laser plane normal
  double outlier_fraction = 0;
  double length_mm = 250;  // stripe length, sampled every 1 mm
  double z_min = 700, z_max = 1000;
  double max_tilt = 30 * kDeg;
  bool parallel_planes = false;  // every voltage at the 0 V angle (a galvo that did not move)
};

// Stripe points at `voltage`, each pose a random board plane at depth z_min..z_max (camera z)
// tilted up to max_tilt, through the central beam so the stripe lies on the board.
inline LaserPlaneObservation observe(const SynthGalvo& g, double voltage, std::mt19937_64& rng,
                                     const SynthOptions& o = {}) {
  std::normal_distribution<double> gauss(0, 1);
  std::uniform_real_distribution<double> uni(0, 1);
  const double th = (o.parallel_planes ? g.theta(0) : g.theta(voltage)) + g.jitter_rad * gauss(rng);
  const Plane laser = g.planeAtAngle(th);
  Eigen::Vector3d hit, dir;
  g.centralBeam(th, &hit, &dir);
  LaserPlaneObservation obs;
  obs.voltage = voltage;
  for (int j = 0; j < o.poses; ++j) {
    const double z = o.z_min + (o.z_max - o.z_min) * uni(rng);
    const double az = 2 * M_PI * uni(rng), tilt = o.max_tilt * uni(rng);
    const Eigen::Vector3d axis(std::cos(az), std::sin(az), 0);
    const Eigen::Vector3d nb = Eigen::AngleAxisd(tilt, axis) * Eigen::Vector3d(0, 0, -1);
    const Eigen::Vector3d c = hit + ((z - hit.z()) / dir.z()) * dir;  // beam point at depth z
    const Eigen::Vector3d l = laser.normal.cross(nb).normalized();
    for (double t = -0.5 * o.length_mm; t <= 0.5 * o.length_mm + 1e-9; t += 1.0) {
      Eigen::Vector3d p = c + t * l + o.noise_mm * gauss(rng) * laser.normal;
      if (o.outlier_fraction > 0 && uni(rng) < o.outlier_fraction)
        p += (2 + 18 * uni(rng)) * (uni(rng) < 0.5 ? -1 : 1) * laser.normal;
      obs.points_cam.push_back(p);
      obs.pose_index.push_back(j);
    }
  }
  return obs;
}

// 11 voltages over [-5, 5] V by default.
inline std::vector<double> voltages(int n = 11, double lo = -5, double hi = 5) {
  std::vector<double> u;
  for (int i = 0; i < n; ++i) u.push_back(lo + (hi - lo) * i / (n - 1));
  return u;
}

inline std::vector<LaserPlaneObservation> observeAll(const SynthGalvo& g,
                                                     const std::vector<double>& us, uint64_t seed,
                                                     const SynthOptions& o = {}) {
  std::mt19937_64 rng(seed);
  std::vector<LaserPlaneObservation> obs;
  for (double u : us) obs.push_back(observe(g, u, rng, o));
  return obs;
}

// Angle (rad) between a model plane and the true plane; offset (mm) of the model plane at the
// point 900 mm along the true central beam.
struct PlaneError {
  double angle_rad = 0;
  double offset_mm = 0;
};
inline PlaneError planeError(const Plane& model, const SynthGalvo& g, double u) {
  const Plane t = g.truePlane(u);
  PlaneError e;
  e.angle_rad = std::acos(std::min(1.0, std::abs(model.normal.dot(t.normal))));
  e.offset_mm = std::abs(model.signedDistance(g.beamPoint(u)));
  return e;
}

}  // namespace stria::test
