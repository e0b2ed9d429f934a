#include "core/scan/cloud.h"

#include <cmath>

namespace stria {

OrganizedCloud::OrganizedCloud(int w, int h, std::string frame_name)
    : width(w),
      height(h),
      xyz(static_cast<size_t>(w) * h, kInvalidPoint),
      intensity(static_cast<size_t>(w) * h, 0.f),
      quality(static_cast<size_t>(w) * h, 0.f),
      frame(std::move(frame_name)) {}

size_t OrganizedCloud::validCount() const {
  size_t n = 0;
  for (size_t i = 0; i < xyz.size(); ++i) n += valid(i) ? 1 : 0;
  return n;
}

std::vector<Eigen::Vector3d> OrganizedCloud::validPoints() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(validCount());
  for (size_t i = 0; i < xyz.size(); ++i)
    if (valid(i)) out.push_back(xyz[i].cast<double>());
  return out;
}

OrganizedCloud transformCloud(const OrganizedCloud& cloud, const Eigen::Isometry3d& T_new_old,
                              const std::string& new_frame) {
  OrganizedCloud out = cloud;
  out.frame = new_frame;
  const Eigen::Isometry3f T = T_new_old.cast<float>();
  for (size_t i = 0; i < out.xyz.size(); ++i)
    if (out.valid(i)) out.xyz[i] = T * cloud.xyz[i];
  return out;
}

}  // namespace stria
