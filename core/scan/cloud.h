#pragma once
// An organized point cloud: one row per scan frame (galvo voltage), one column per image line.
// Invalid points are NaN, never dropped, so (row, col) always maps back to the frame and pixel.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

namespace stria {

struct OrganizedCloud {
  int width = 0;                     // columns: image lines
  int height = 0;                    // rows: frames
  std::vector<Eigen::Vector3f> xyz;  // mm; NaN where invalid
  std::vector<float> intensity;      // stripe peak (DN), 0 where invalid
  std::vector<float> quality;        // extractor quality, 0 where invalid
  std::string frame = "cam";         // coordinate frame of xyz: cam or base

  OrganizedCloud() = default;
  OrganizedCloud(int w, int h, std::string frame_name = "cam");
  size_t size() const { return xyz.size(); }
  size_t index(int row, int col) const { return static_cast<size_t>(row) * width + col; }
  bool valid(size_t i) const { return !std::isnan(xyz[i].x()); }
  size_t validCount() const;
  std::vector<Eigen::Vector3d> validPoints() const;
};

// The same cloud with every valid point mapped by T_new_old into frame `new_frame`.
OrganizedCloud transformCloud(const OrganizedCloud& cloud, const Eigen::Isometry3d& T_new_old,
                              const std::string& new_frame);

inline const Eigen::Vector3f kInvalidPoint =
    Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());

}  // namespace stria
