#include "core/target/prism_corner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/target/text.h"

namespace stria {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180 / kPi;
// Share of a face's points allowed on the outer side of another face's plane.
constexpr double kMaxOutsideFraction = 0.05;
// Triples whose angles are off by more than this many tolerances skip the costlier checks.
constexpr double kAngleScreen = 3;
// A face measuring less than this fraction of the spec (after adding back the rim a region
// loses at its edges) is not the prism's, even when partly occluded.
constexpr double kMinExtentFraction = 0.4;
// Robust extents: this quantile of the points at each end.
constexpr double kExtentQuantile = 0.005;

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t k = static_cast<size_t>(std::clamp(q, 0.0, 1.0) * (v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// What every assignment of roles within one triple shares: outward planes, vertex, convexity,
// how close each face's points come to the vertex.
struct TripleGeometry {
  bool has_vertex = false;
  Eigen::Vector3d vertex = Eigen::Vector3d::Zero();
  std::vector<std::string> failures;
  double excess = 0;
  double gap_penalty = 0;
};

// Outward normals: the other two regions lie on the inner (negative) side of each face of a
// convex corner.
std::array<Plane, 3> outwardPlanes(const std::vector<PlaneRegion>& regions,
                                   const std::array<int, 3>& t) {
  std::array<Plane, 3> planes;
  for (int f = 0; f < 3; ++f) {
    Plane p = regions[t[f]].plane;
    const double s = p.signedDistance(regions[t[(f + 1) % 3]].centroid) +
                     p.signedDistance(regions[t[(f + 2) % 3]].centroid);
    if (s > 0) p = Plane{-p.normal, -p.d};
    planes[f] = p;
  }
  return planes;
}

TripleGeometry tripleGeometry(const std::vector<PlaneRegion>& regions, const std::array<int, 3>& t,
                              const std::array<Plane, 3>& outward,
                              const PrismLocateOptions& options) {
  TripleGeometry g;
  const double cvx_tol = 2 * options.inlier_mm + 0.5 * detectionVoxel(options);
  for (int f = 0; f < 3; ++f) {
    const auto& pts = regions[t[f]].points;
    for (int o = 1; o < 3; ++o) {
      const int h = (f + o) % 3;
      size_t outside = 0;
      for (const auto& p : pts)
        if (outward[h].signedDistance(p) > cvx_tol) ++outside;
      const double frac = static_cast<double>(outside) / static_cast<double>(pts.size());
      if (frac > kMaxOutsideFraction) {
        g.failures.push_back("region #" + std::to_string(t[f]) + " lies " + fixed(100 * frac, 0) +
                             " % outside the plane of region #" + std::to_string(t[h]) +
                             ": not a convex corner");
        g.excess += frac / kMaxOutsideFraction;
      }
    }
  }
  try {
    g.vertex = intersectPlanes(outward[0], outward[1], outward[2]);
    g.has_vertex = true;
  } catch (const std::invalid_argument&) {
    g.failures.push_back("the three planes do not meet in a point");
    g.excess += 1;
    return g;
  }
  // The regions' samples stop short of the edges (sparse sampling, the rim lost to the other
  // faces): the gap tolerance allows for that on top of size_tol_mm. One face may stop farther
  // short (twice the tolerance: occluded near the corner, by a clamp say) when the other two
  // reach the vertex.
  const double gap_tol = options.size_tol_mm + 6 * detectionVoxel(options);
  std::array<double, 3> gaps;
  for (int f = 0; f < 3; ++f) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : regions[t[f]].points) best = std::min(best, (p - g.vertex).squaredNorm());
    gaps[f] = std::sqrt(best);
    g.gap_penalty += std::pow(gaps[f] / gap_tol, 2);
  }
  const int farthest = static_cast<int>(std::max_element(gaps.begin(), gaps.end()) - gaps.begin());
  for (int f = 0; f < 3; ++f) {
    const double tol = f == farthest ? 2 * gap_tol : gap_tol;
    if (gaps[f] <= tol) continue;
    g.failures.push_back("the planes meet at " + fixed(g.vertex, 1) + ", " + fixed(gaps[f], 1) +
                         " mm from the nearest point of region #" + std::to_string(t[f]) +
                         " (tolerance " + fixed(tol, 1) + " mm)");
    g.excess += gaps[f] / tol - 1;
  }
  return g;
}

class Assessment {
 public:
  // Regions lose a rim of about a link radius (3 voxels) at their edges: shortfalls below that
  // are not counted.
  Assessment(CornerCandidate* c, const PrismLocateOptions& o)
      : c_(c), tol_(o.size_tol_mm), rim_(3 * detectionVoxel(o)) {}

  // `face` < 0: the angle between the slanted faces' normals; else between face #`face` and the
  // end face.
  void angle(int face, double measured, double expected, double tol) {
    const double r = std::abs(measured - expected) / tol;
    c_->penalty += r * r;
    if (r > 1) {
      const std::string what = face < 0 ? "the slanted faces' normals"
                                        : "face #" + std::to_string(face) + " and the end face";
      c_->failures.push_back("angle between " + what + " " + fixed(measured * kRadToDeg, 1) +
                             " deg, expected " + fixed(expected * kRadToDeg, 1) + " +- " +
                             fixed(tol * kRadToDeg, 1));
      c_->excess += r - 1;
    }
  }

  // `hard_floor`: a measure far below the spec rules the face out (not for the length along the
  // ridge, the extent most often cut by the scan's field or a shadow).
  void extent(const std::string& face, const std::string& what, double measured, double spec,
              bool hard_floor = true) {
    const std::string msg = face + " measures " + fixed(measured, 1) + " mm " + what + ", spec " +
                            fixed(spec, 1) + " mm";
    if (measured > spec + tol_) {
      c_->failures.push_back(msg + " (tolerance " + fixed(tol_, 1) + ")");
      c_->excess += (measured - spec) / tol_ - 1;
    } else if (hard_floor && measured + rim_ < kMinExtentFraction * spec) {
      c_->failures.push_back(msg + " (too short even if partly occluded)");
      c_->excess += (kMinExtentFraction * spec - measured - rim_) / tol_;
    } else if (measured < spec - tol_ - rim_) {
      c_->notes.push_back(msg);
      c_->penalty += std::pow((spec - tol_ - rim_ - measured) / tol_, 2);
    }
  }

 private:
  CornerCandidate* c_;
  double tol_, rim_;
};

void checkSlantedExtents(const PlaneRegion& r, const std::string& face, const Pose& T_target_frame,
                         const PrismSpec& spec, Assessment* a) {
  std::vector<double> along, across;
  for (const auto& p : r.points) {
    const Eigen::Vector3d q = T_target_frame * p;
    along.push_back(q.x());
    across.push_back(std::hypot(q.y(), q.z()));
  }
  a->extent(face, "along the ridge", quantile(along, 1 - kExtentQuantile), spec.length_mm, false);
  a->extent(face, "from the ridge down", quantile(across, 1 - kExtentQuantile),
            prismSlantWidth(spec));
}

void checkEndExtents(const PlaneRegion& r, const std::string& face, const Pose& T_target_frame,
                     const PrismSpec& spec, Assessment* a) {
  std::vector<double> lateral, depth;
  for (const auto& p : r.points) {
    const Eigen::Vector3d q = T_target_frame * p;
    lateral.push_back(q.y());
    depth.push_back(-q.z());
  }
  const double lo = quantile(lateral, kExtentQuantile), hi = quantile(lateral, 1 - kExtentQuantile);
  a->extent(face, "wide", 2 * std::max(-lo, hi), spec.width_mm);
  a->extent(face, "below the vertex", quantile(depth, 1 - kExtentQuantile), spec.height_mm);
}

}  // namespace

Pose prismTargetFrame(const Eigen::Vector3d& n_a, const Eigen::Vector3d& n_b,
                      const Eigen::Vector3d& n_end, const Eigen::Vector3d& vertex,
                      bool* a_is_left) {
  Eigen::Vector3d x = n_a.cross(n_b);
  if (!(x.norm() > 1e-6 * n_a.norm() * n_b.norm()))
    throw std::invalid_argument("prismTargetFrame: the slanted faces' normals are parallel");
  x.normalize();
  if (x.dot(n_end) > 0) x = -x;  // into the prism, away from the end face
  Eigen::Vector3d z = n_a.normalized() + n_b.normalized();
  z -= z.dot(x) * x;
  if (!(z.norm() > 1e-9))
    throw std::invalid_argument("prismTargetFrame: the slanted faces' normals are opposite");
  z.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Pose T = Pose::Identity();
  T.linear() << x, y, z;
  T.translation() = vertex;
  if (a_is_left) *a_is_left = n_a.dot(y) < 0;
  return T;
}

double detectionVoxel(const PrismLocateOptions& options) {
  if (options.voxel_mm > 0) return options.voxel_mm;
  const PrismSpec& s = options.prism;
  return std::max(1.0, std::min({s.width_mm, s.height_mm, s.length_mm}) / 20);
}

std::string describeRegion(const std::vector<PlaneRegion>& regions, int index) {
  const PlaneRegion& r = regions.at(index);
  return "#" + std::to_string(index) + " (" + std::to_string(r.points.size()) + " points at " +
         fixed(r.centroid, 0) + ")";
}

std::vector<CornerCandidate> evaluateCorners(const std::vector<PlaneRegion>& regions,
                                             const PrismLocateOptions& options, bool screen) {
  const PrismSpec& spec = options.prism;
  const double deg = 1 / kRadToDeg;
  const double tol = options.angle_tol_deg * deg;
  const double slant_angle = prismSlantNormalAngle(spec);
  const double right_angle = 90 * deg;
  std::vector<CornerCandidate> out;
  const int n = static_cast<int>(regions.size());
  // Support-plane regions (the table) are wider than any face: never a candidate.
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        if (regions[i].support || regions[j].support || regions[k].support) continue;
        const std::array<int, 3> t{i, j, k};
        TripleGeometry geo;
        bool geo_done = false;
        const std::array<Plane, 3> outward = outwardPlanes(regions, t);
        for (int e = 0; e < 3; ++e) {
          const int a = (e + 1) % 3, b = (e + 2) % 3;
          const double ab = angleBetween(outward[a].normal, outward[b].normal);
          const double ae = angleBetween(outward[a].normal, outward[e].normal);
          const double be = angleBetween(outward[b].normal, outward[e].normal);
          CornerCandidate c;
          c.regions = {t[a], t[b], t[e]};
          c.planes = {outward[a], outward[b], outward[e]};
          Assessment check(&c, options);
          check.angle(-1, ab, slant_angle, tol);
          check.angle(t[a], ae, right_angle, tol);
          check.angle(t[b], be, right_angle, tol);
          if (!c.failures.empty()) c.severity = 1;
          // Far off in angle: skip the costlier checks.
          if (screen && std::max({std::abs(ab - slant_angle), std::abs(ae - right_angle),
                                  std::abs(be - right_angle)}) > kAngleScreen * tol) {
            out.push_back(std::move(c));
            continue;
          }
          if (!geo_done) {
            geo = tripleGeometry(regions, t, outward, options);
            geo_done = true;
          }
          c.failures.insert(c.failures.end(), geo.failures.begin(), geo.failures.end());
          c.excess += geo.excess;
          c.penalty += geo.gap_penalty;
          if (!geo.failures.empty()) c.severity = 2;
          if (!geo.has_vertex) {
            out.push_back(std::move(c));
            continue;
          }
          c.vertex = geo.vertex;
          bool a_left = true;
          try {
            c.T_frame_target = prismTargetFrame(c.planes[0].normal, c.planes[1].normal,
                                                c.planes[2].normal, c.vertex, &a_left);
          } catch (const std::invalid_argument& ex) {
            c.failures.push_back(ex.what());
            c.excess += 1;
            c.severity = 2;
            out.push_back(std::move(c));
            continue;
          }
          if (!a_left) {
            std::swap(c.regions[0], c.regions[1]);
            std::swap(c.planes[0], c.planes[1]);
          }
          const Pose T_target_frame = c.T_frame_target.inverse();
          checkSlantedExtents(regions[c.regions[0]], "face_left #" + std::to_string(c.regions[0]),
                              T_target_frame, spec, &check);
          checkSlantedExtents(regions[c.regions[1]], "face_right #" + std::to_string(c.regions[1]),
                              T_target_frame, spec, &check);
          checkEndExtents(regions[c.regions[2]], "end face #" + std::to_string(c.regions[2]),
                          T_target_frame, spec, &check);
          out.push_back(std::move(c));
        }
      }
  return out;
}

}  // namespace stria
