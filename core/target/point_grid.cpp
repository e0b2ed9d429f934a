#include "core/target/point_grid.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace stria {
namespace {

using Key = std::array<int64_t, 3>;

// Coordinates beyond this many cells from the origin would overflow the cell index arithmetic.
constexpr double kMaxCells = 1e15;

void checkInputs(const std::vector<Eigen::Vector3d>& points, double cell, const char* where) {
  if (!(cell > 0) || !std::isfinite(cell))
    throw std::invalid_argument(std::string(where) + ": cell size must be finite and > 0");
  for (size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite() || points[i].cwiseAbs().maxCoeff() / cell > kMaxCells)
      throw std::invalid_argument(std::string(where) + ": point " + std::to_string(i) +
                                  " is not finite (or absurdly far from the origin)");
}

std::vector<Key> keysOf(const std::vector<Eigen::Vector3d>& points, double cell) {
  std::vector<Key> keys(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    for (int a = 0; a < 3; ++a) keys[i][a] = static_cast<int64_t>(std::floor(points[i][a] / cell));
  return keys;
}

// Point indices sorted by cell key (stable, so equal cells keep input order).
std::vector<int> sortedByKey(const std::vector<Key>& keys) {
  std::vector<int> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return keys[a] < keys[b]; });
  return order;
}

}  // namespace

PointGrid::PointGrid(const std::vector<Eigen::Vector3d>& points, double cell_mm)
    : points_(&points), cell_(cell_mm) {
  checkInputs(points, cell_mm, "PointGrid");
  const std::vector<Key> keys = keysOf(points, cell_mm);
  order_ = sortedByKey(keys);
  cells_.reserve(points.size() / 2 + 1);
  for (size_t k = 0; k < order_.size();) {
    size_t e = k + 1;
    while (e < order_.size() && keys[order_[e]] == keys[order_[k]]) ++e;
    cells_.emplace(keys[order_[k]], std::make_pair(static_cast<int>(k), static_cast<int>(e)));
    k = e;
  }
}

std::vector<Eigen::Vector3d> voxelDownsample(const std::vector<Eigen::Vector3d>& points,
                                             double voxel_mm) {
  checkInputs(points, voxel_mm, "voxelDownsample");
  const std::vector<Key> keys = keysOf(points, voxel_mm);
  const std::vector<int> order = sortedByKey(keys);
  std::vector<Eigen::Vector3d> out;
  for (size_t k = 0; k < order.size();) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    size_t e = k;
    for (; e < order.size() && keys[order[e]] == keys[order[k]]; ++e) sum += points[order[e]];
    out.push_back(sum / static_cast<double>(e - k));
    k = e;
  }
  return out;
}

}  // namespace stria
