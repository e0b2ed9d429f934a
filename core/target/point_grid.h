#pragma once
// A uniform hash grid over a point set for fixed-radius neighbour queries, and voxel
// downsampling. Units are the points' (mm).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace stria {

class PointGrid {
 public:
  // Keeps a reference to `points`: they must outlive the grid and stay unchanged. Throws
  // std::invalid_argument for a non-positive cell or non-finite points.
  PointGrid(const std::vector<Eigen::Vector3d>& points, double cell_mm);

  // Calls fn(index) for every point within `radius` of p (p itself included if it is one of the
  // points).
  template <typename F>
  void forEachWithin(const Eigen::Vector3d& p, double radius, F&& fn) const {
    const int span = std::max(1, static_cast<int>(std::ceil(radius / cell_)));
    const Key c = keyOf(p);
    const double r2 = radius * radius;
    for (int dx = -span; dx <= span; ++dx)
      for (int dy = -span; dy <= span; ++dy)
        for (int dz = -span; dz <= span; ++dz) {
          const auto it = cells_.find(Key{c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells_.end()) continue;
          for (int k = it->second.first; k < it->second.second; ++k) {
            const int i = order_[k];
            if (((*points_)[i] - p).squaredNorm() <= r2) fn(i);
          }
        }
  }

  double cell() const { return cell_; }

 private:
  using Key = std::array<int64_t, 3>;
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return static_cast<size_t>(static_cast<uint64_t>(k[0]) * 73856093ULL ^
                                 static_cast<uint64_t>(k[1]) * 19349663ULL ^
                                 static_cast<uint64_t>(k[2]) * 83492791ULL);
    }
  };
  Key keyOf(const Eigen::Vector3d& p) const {
    return {static_cast<int64_t>(std::floor(p.x() / cell_)),
            static_cast<int64_t>(std::floor(p.y() / cell_)),
            static_cast<int64_t>(std::floor(p.z() / cell_))};
  }

  const std::vector<Eigen::Vector3d>* points_;
  double cell_;
  std::vector<int> order_;                                       // point indices grouped by cell
  std::unordered_map<Key, std::pair<int, int>, KeyHash> cells_;  // cell -> [begin, end) in order_
};

// The centroid of the points in each occupied voxel of edge `voxel_mm` (order: by voxel).
// Throws std::invalid_argument for a non-positive voxel or non-finite points.
std::vector<Eigen::Vector3d> voxelDownsample(const std::vector<Eigen::Vector3d>& points,
                                             double voxel_mm);

}  // namespace stria
