#include "core/ops/fixed_laser_accuracy.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/ops/calibrate_laser.h"
#include "core/ops/scan.h"

namespace stria::ops {

namespace {

PlateAccuracy scorePlate(const sim::GroundTruthScan& gt, const OrganizedCloud& cloud, double half_x,
                         double half_y) {
  PlateAccuracy p;
  p.name = gt.name;
  const Eigen::Vector3d n = gt.T_cam_plate.linear().col(2);
  const double d = -n.dot(gt.T_cam_plate.translation());
  const Pose T_plate_cam = gt.T_cam_plate.inverse();
  double sq = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.valid(i)) continue;
    const Eigen::Vector3d x = cloud.xyz[i].cast<double>();
    // Where the point's camera ray meets the true plate: inside it, 10 mm from its edges.
    const Eigen::Vector3d ray = x.normalized();
    const Eigen::Vector3d on = T_plate_cam * (ray * (-d / n.dot(ray)));
    if (std::abs(on.x()) > half_x - 10 || std::abs(on.y()) > half_y - 10) continue;
    const double e = n.dot(x) + d;
    sq += e * e;
    ++p.points;
  }
  p.rms_to_plane_mm = p.points ? std::sqrt(sq / p.points) : 0.0;
  return p;
}

}  // namespace

FixedLaserAccuracy fixedLaserAccuracy(const std::filesystem::path& session,
                                      const std::filesystem::path& calibration_file,
                                      const std::filesystem::path& work_dir,
                                      const sim::GroundTruth& truth, double plate_half_x_mm,
                                      double plate_half_y_mm, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  FixedLaserAccuracy a;
  CalibrateLaserOptions lo;
  lo.calib = lo.out = calibration_file;
  lo.session = session;
  const CalibrateLaserResult lr = calibrateLaserFromSession(lo, scaledProgress(progress, 0, 0.5));
  a.poses_used = lr.poses_used;
  a.points = lr.points;
  a.rms_mm = lr.rms_mm;
  a.std_angle_deg = lr.std_angle_deg;
  a.std_offset_mm = lr.std_offset_mm;
  const Eigen::Vector3d n = truth.laser_plane_normal;
  a.angle_error_deg = std::acos(std::min(1.0, std::abs(n.dot(lr.plane.normal)))) * 180 / M_PI;
  // The offset where the working range is: the true plane's point nearest 900 mm out.
  Eigen::Vector3d p(0, 0, 900);
  p -= n * (n.dot(p) - truth.laser_plane_d_mm);
  a.offset_error_mm = std::abs(lr.plane.signedDistance(p));
  int k = 0, plates = 0;
  for (const auto& s : truth.scans) plates += s.has_plate;
  for (const auto& s : truth.scans) {
    if (!s.has_plate) continue;
    ScanOptions o;
    o.calib = calibration_file;
    o.session = session;
    o.scan_name = s.name;
    o.out = work_dir / (s.name + ".ply");
    const double f = 0.5 + 0.5 * k++ / std::max(1, plates);
    const ScanResult r = scanSession(o, scaledProgress(progress, f, f + 0.5 / std::max(1, plates)));
    a.plates.push_back(scorePlate(s, r.cloud, plate_half_x_mm, plate_half_y_mm));
  }
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

}  // namespace stria::ops
