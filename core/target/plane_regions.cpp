#include "core/target/plane_regions.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "core/target/point_grid.h"

namespace stria {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180;
constexpr int kRansacIterations = 4000;
// Neighbourhoods, in sample spacings: local normals, connectivity of a region.
constexpr double kNormalRadius = 2.5;
constexpr double kLinkRadius = 3.0;
constexpr int kMinNeighbours = 5;  // within the normal radius, self included; fewer = isolated

// Median nearest-neighbour distance over (a sample of) the points; 0 when none has a neighbour
// within `search`.
double medianSpacing(const std::vector<Eigen::Vector3d>& pts, double search) {
  if (pts.size() < 2) return 0;
  const PointGrid grid(pts, search);
  const size_t step = std::max<size_t>(1, pts.size() / 2000);
  std::vector<double> nn;
  for (size_t i = 0; i < pts.size(); i += step) {
    double best = search * search;
    bool found = false;
    grid.forEachWithin(pts[i], search, [&](int j) {
      const double d2 = (pts[j] - pts[i]).squaredNorm();
      if (static_cast<size_t>(j) != i && d2 <= best) {
        best = d2;
        found = true;
      }
    });
    if (found) nn.push_back(std::sqrt(best));
  }
  if (nn.empty()) return 0;
  std::nth_element(nn.begin(), nn.begin() + nn.size() / 2, nn.end());
  return nn[nn.size() / 2];
}

struct Samples {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;  // unit; zero when the neighbourhood is degenerate
};

// Drops isolated samples (outliers) and estimates a PCA normal at each remaining one.
Samples normalsAndOutliers(const std::vector<Eigen::Vector3d>& ds, double radius) {
  const PointGrid grid(ds, radius);
  Samples s;
  for (const Eigen::Vector3d& p : ds) {
    int n = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
    grid.forEachWithin(p, radius, [&](int j) {
      const Eigen::Vector3d q = ds[j] - p;
      ++n;
      sum += q;
      sq += q * q.transpose();
    });
    if (n < kMinNeighbours) continue;
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Matrix3d cov = sq / n - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
    s.points.push_back(p);
    s.normals.push_back(ev(1) > 4 * ev(0) ? Eigen::Vector3d(eig.eigenvectors().col(0))
                                          : Eigen::Vector3d::Zero());
  }
  return s;
}

// Connected components (link distance `link`) of the core points of `members`, then each
// non-core member joins the component of its nearest core point within `link` (one hop, so a
// region takes in its own rim but cannot creep along a neighbouring surface). Returns a label per
// member, -1 for none.
std::vector<int> components(const std::vector<Eigen::Vector3d>& members,
                            const std::vector<char>& core, double link, int* count) {
  const PointGrid grid(members, link);
  std::vector<int> label(members.size(), -1);
  *count = 0;
  std::vector<int> stack;
  for (size_t seed = 0; seed < members.size(); ++seed) {
    if (!core[seed] || label[seed] >= 0) continue;
    const int id = (*count)++;
    label[seed] = id;
    stack.assign(1, static_cast<int>(seed));
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      grid.forEachWithin(members[i], link, [&](int j) {
        if (core[j] && label[j] < 0) {
          label[j] = id;
          stack.push_back(j);
        }
      });
    }
  }
  std::vector<int> rim(members.size(), -1);
  for (size_t i = 0; i < members.size(); ++i) {
    if (core[i]) continue;
    double best = link * link * 1.0000001;
    grid.forEachWithin(members[i], link, [&](int j) {
      const double d2 = (members[j] - members[i]).squaredNorm();
      if (core[j] && d2 < best) {
        best = d2;
        rim[i] = label[j];
      }
    });
  }
  for (size_t i = 0; i < members.size(); ++i)
    if (!core[i]) label[i] = rim[i];
  return label;
}

void findAdjacency(std::vector<PlaneRegion>* regions, double link) {
  std::vector<Eigen::Vector3d> all;
  std::vector<int> owner;
  for (size_t r = 0; r < regions->size(); ++r)
    for (const auto& p : (*regions)[r].points) {
      all.push_back(p);
      owner.push_back(static_cast<int>(r));
    }
  if (all.empty()) return;
  const PointGrid grid(all, link);
  std::vector<std::set<int>> adj(regions->size());
  for (size_t i = 0; i < all.size(); ++i)
    grid.forEachWithin(all[i], link, [&](int j) {
      if (owner[j] != owner[i]) adj[owner[i]].insert(owner[j]);
    });
  for (size_t r = 0; r < regions->size(); ++r)
    (*regions)[r].adjacent.assign(adj[r].begin(), adj[r].end());
}

}  // namespace

void PlaneRegionOptions::check() const {
  if (!(voxel_mm > 0) || !std::isfinite(voxel_mm))
    throw std::invalid_argument("PlaneRegionOptions.voxel_mm must be finite and > 0");
  if (!(inlier_mm > 0) || !std::isfinite(inlier_mm))
    throw std::invalid_argument("PlaneRegionOptions.inlier_mm must be finite and > 0");
  if (!(normal_tol_deg > 0 && normal_tol_deg < 90))
    throw std::invalid_argument("PlaneRegionOptions.normal_tol_deg must be in (0, 90)");
  if (max_planes < 1) throw std::invalid_argument("PlaneRegionOptions.max_planes must be >= 1");
  if (min_points < 3) throw std::invalid_argument("PlaneRegionOptions.min_points must be >= 3");
  if (!(support_diameter_mm >= 0) || !std::isfinite(support_diameter_mm))
    throw std::invalid_argument("PlaneRegionOptions.support_diameter_mm must be finite and >= 0");
}

namespace {

// Sequential RANSAC over subsets of the samples.
class Extractor {
 public:
  Extractor(const Samples& s, const PlaneRegionOptions& o, double link)
      : s_(s), o_(o), link_(link), cos_tol_(std::cos(o.normal_tol_deg * kDegToRad)) {}

  struct Plane3 {
    Eigen::Vector3d normal;
    std::vector<int> inliers;             // sample indices
    std::vector<std::vector<int>> parts;  // connected regions (>= min_points), sample indices
  };

  // The largest plane among `pool` and its connected regions; false when none has min_points.
  bool findPlane(const std::vector<int>& pool, uint64_t seed, Plane3* out) const {
    if (static_cast<int>(pool.size()) < o_.min_points) return false;
    std::vector<Eigen::Vector3d> pts;
    pts.reserve(pool.size());
    for (int i : pool) pts.push_back(s_.points[i]);
    RansacOptions ro;
    ro.inlier_threshold = o_.inlier_mm;
    ro.max_iterations = kRansacIterations;
    ro.seed = seed;
    ro.min_inliers = o_.min_points;
    RansacPlaneResult found;
    try {
      found = ransacPlane(pts, ro);
    } catch (const std::runtime_error&) {
      return false;
    }
    const Eigen::Vector3d n = found.fit.plane.normal;
    out->normal = n;
    std::vector<Eigen::Vector3d> members;
    std::vector<char> core;
    out->inliers.clear();
    for (int k : found.inliers) {
      out->inliers.push_back(pool[k]);
      members.push_back(pts[k]);
      core.push_back(std::abs(s_.normals[pool[k]].dot(n)) >= cos_tol_);
    }
    int count = 0;
    const std::vector<int> label = components(members, core, link_, &count);
    std::vector<std::vector<int>> parts(count);
    for (size_t i = 0; i < members.size(); ++i)
      if (label[i] >= 0) parts[label[i]].push_back(out->inliers[i]);
    out->parts.clear();
    for (auto& part : parts)
      if (static_cast<int>(part.size()) >= o_.min_points) out->parts.push_back(std::move(part));
    return true;
  }

  // False for a collinear sliver.
  bool makeRegion(const std::vector<int>& part, int plane_index, PlaneRegion* r) const {
    std::vector<Eigen::Vector3d> pts;
    for (int i : part) pts.push_back(s_.points[i]);
    try {
      const PlaneFit fit = fitPlane(pts);
      r->plane = fit.plane;
      r->rms_mm = fit.rms;
      r->centroid = fit.centroid;
    } catch (const std::invalid_argument&) {
      return false;
    }
    r->points = std::move(pts);
    r->plane_index = plane_index;
    return true;
  }

  // Robust diameter of a region: its widest extent (0.5 % quantiles) over 8 in-plane directions.
  double diameter(const std::vector<int>& part, const Eigen::Vector3d& normal) const {
    const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
    const size_t step = std::max<size_t>(1, part.size() / 5000);
    double widest = 0;
    for (int k = 0; k < 8; ++k) {
      const double a = k * 3.14159265358979323846 / 8;
      const Eigen::Vector3d d = std::cos(a) * u + std::sin(a) * v;
      std::vector<double> t;
      for (size_t i = 0; i < part.size(); i += step) t.push_back(d.dot(s_.points[part[i]]));
      const size_t lo = t.size() / 200, hi = t.size() - 1 - t.size() / 200;
      std::nth_element(t.begin(), t.begin() + lo, t.end());
      const double t_lo = t[lo];
      std::nth_element(t.begin(), t.begin() + hi, t.end());
      widest = std::max(widest, t[hi] - t_lo);
    }
    return widest;
  }

  // Connected components (link distance) of `pool` with at least min_points samples.
  std::vector<std::vector<int>> objects(const std::vector<int>& pool) const {
    std::vector<Eigen::Vector3d> pts;
    for (int i : pool) pts.push_back(s_.points[i]);
    int count = 0;
    const std::vector<int> label = components(pts, std::vector<char>(pts.size(), 1), link_, &count);
    std::vector<std::vector<int>> out(count);
    for (size_t i = 0; i < pool.size(); ++i) out[label[i]].push_back(pool[i]);
    out.erase(
        std::remove_if(out.begin(), out.end(),
                       [&](const auto& c) { return static_cast<int>(c.size()) < o_.min_points; }),
        out.end());
    return out;
  }

 private:
  const Samples& s_;
  const PlaneRegionOptions& o_;
  double link_;
  double cos_tol_;
};

std::vector<int> without(const std::vector<int>& pool, const std::vector<int>& taken_ids,
                         size_t universe) {
  std::vector<char> taken(universe, 0);
  for (int i : taken_ids) taken[i] = 1;
  std::vector<int> next;
  for (int i : pool)
    if (!taken[i]) next.push_back(i);
  return next;
}

}  // namespace

PlaneRegions extractPlaneRegions(const std::vector<Eigen::Vector3d>& points,
                                 const PlaneRegionOptions& options, const Progress& progress) {
  options.check();
  PlaneRegions out;
  std::vector<Eigen::Vector3d> finite;
  finite.reserve(points.size());
  for (const auto& p : points)
    if (p.allFinite()) finite.push_back(p);
  out.input_points = finite.size();
  reportProgress(progress, 0.0, "downsampling");
  const std::vector<Eigen::Vector3d> ds = voxelDownsample(finite, options.voxel_mm);
  out.spacing_mm = std::max(options.voxel_mm, medianSpacing(ds, 4 * options.voxel_mm));
  reportProgress(progress, 0.1, "estimating normals");
  const Samples s = normalsAndOutliers(ds, kNormalRadius * out.spacing_mm);
  out.sampled_points = s.points.size();
  const double link = kLinkRadius * out.spacing_mm;
  const Extractor ex(s, options, link);
  std::vector<int> pool(s.points.size());
  for (size_t i = 0; i < pool.size(); ++i) pool[i] = static_cast<int>(i);
  auto seed = [&] { return options.seed + static_cast<uint64_t>(out.planes); };

  // Support planes (the table): regions wider than any target face. Only those regions leave the
  // pool, so a target face coplanar with, but apart from, the table stays.
  Extractor::Plane3 plane;
  for (int round = 0; options.support_diameter_mm > 0 && round < options.max_planes; ++round) {
    reportProgress(progress, 0.2 + 0.2 * round / options.max_planes, "finding the table");
    if (!ex.findPlane(pool, seed(), &plane)) break;
    std::vector<int> taken;
    for (const auto& part : plane.parts) {
      if (ex.diameter(part, plane.normal) <= options.support_diameter_mm) continue;
      PlaneRegion r;
      if (!ex.makeRegion(part, out.planes, &r)) continue;
      r.support = true;
      out.regions.push_back(std::move(r));
      taken.insert(taken.end(), part.begin(), part.end());
    }
    if (taken.empty()) break;  // the largest plane left is object-sized
    ++out.planes;
    pool = without(pool, taken, s.points.size());
  }

  // Then each object (connected group of what is left) on its own.
  const std::vector<std::vector<int>> objects =
      options.support_diameter_mm > 0 ? ex.objects(pool) : std::vector<std::vector<int>>{pool};
  out.objects = static_cast<int>(objects.size());
  size_t done = 0, total = 0;
  for (const auto& o : objects) total += o.size();
  for (const auto& object : objects) {
    std::vector<int> rest = object;
    int round = 0;
    for (; round < options.max_planes; ++round) {
      reportProgress(
          progress,
          0.4 + 0.55 * (done + (object.size() - rest.size())) / std::max<size_t>(1, total),
          "extracting planes");
      if (!ex.findPlane(rest, seed(), &plane)) break;
      for (const auto& part : plane.parts) {
        PlaneRegion r;
        if (ex.makeRegion(part, out.planes, &r)) out.regions.push_back(std::move(r));
      }
      ++out.planes;
      // All inliers leave, also those of no region: the next round must find another plane.
      rest = without(rest, plane.inliers, s.points.size());
    }
    out.capped_objects += round == options.max_planes;
    done += object.size();
  }
  findAdjacency(&out.regions, link);
  reportProgress(progress, 1.0, "planes extracted");
  return out;
}

}  // namespace stria
