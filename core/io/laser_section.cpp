#include "core/io/laser_section.h"

#include <cmath>
#include <stdexcept>

namespace stria {

void writeLaserSection(cv::FileStorage& fs, const LaserSection& s) {
  if (!s.normal.allFinite() || std::abs(s.normal.norm() - 1) > 1e-9 || !std::isfinite(s.d_mm))
    throw std::invalid_argument(
        "calibration laser section: the plane must have a unit normal "
        "and a finite d_mm");
  fs.startWriteStruct("laser", cv::FileNode::MAP);
  fs << "normal" << std::vector<double>{s.normal.x(), s.normal.y(), s.normal.z()};
  fs << "d_mm" << s.d_mm;
  fs << "rms_mm" << s.rms_mm;
  fs << "std_angle_deg" << s.std_angle_deg;
  fs << "std_offset_mm" << s.std_offset_mm;
  fs << "poses_used" << s.poses_used;
  fs << "points" << s.points;
  writeYamlString(fs, "channel", s.channel);
  writeYamlString(fs, "solved_at", s.solved_at);
  writeProvenance(fs, s.provenance);
  fs.endWriteStruct();
}

LaserSection readLaserSection(const YamlMap& m) {
  LaserSection s;
  const auto n = m.getReals("normal", 3);
  s.normal = Eigen::Vector3d(n[0], n[1], n[2]);
  if (std::abs(s.normal.norm() - 1) > 1e-6) m.fail("normal", "must be a unit vector");
  s.normal.normalize();
  s.d_mm = m.getReal("d_mm");
  s.rms_mm = m.getReal("rms_mm");
  s.std_angle_deg = m.has("std_angle_deg") ? m.getReal("std_angle_deg") : 0.0;
  s.std_offset_mm = m.has("std_offset_mm") ? m.getReal("std_offset_mm") : 0.0;
  s.poses_used = m.has("poses_used") ? m.getInt("poses_used") : 0;
  s.points = m.has("points") ? m.getInt("points") : 0;
  s.channel = m.getString("channel", "");
  s.solved_at = m.getString("solved_at", "");
  s.provenance = readProvenance(m);
  return s;
}

}  // namespace stria
