#pragma once
// The `laser` section of the rig calibration file: one fixed laser plane (a line laser without a
// galvo), in the camera frame, n . x = d_mm with |n| = 1.
#include <opencv2/core.hpp>
#include <string>

#include "core/geometry/fit.h"
#include "core/io/provenance.h"
#include "core/io/yaml_util.h"

namespace stria {

struct LaserSection {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit, camera frame
  double d_mm = 0;                                    // n . x = d_mm
  double rms_mm = 0;                                  // point-to-plane RMS of the inliers
  double std_angle_deg = 0;  // 1 sigma of the normal's direction (the larger in-plane axis)
  double std_offset_mm = 0;  // 1 sigma of the plane's offset at the points' centroid
  int poses_used = 0, points = 0;
  std::string channel;  // the images were read in: mono, red, green, blue, gray
  std::string solved_at;
  Provenance provenance;  // what it was computed from (provenance.h)

  Plane plane() const { return {normal, -d_mm}; }  // as geometry's n . x + d = 0
};

// Throws std::invalid_argument for a normal that is not unit length or a non-finite value.
void writeLaserSection(cv::FileStorage& fs, const LaserSection& section);
LaserSection readLaserSection(const YamlMap& map);

}  // namespace stria
