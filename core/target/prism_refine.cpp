#include "core/target/prism_refine.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/target/text.h"

namespace stria {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180;
constexpr int kPasses = 3;             // re-select points and re-fit the three faces
constexpr int kClipRounds = 4;         // residual clipping rounds per fit
constexpr double kClipSigmas = 3;      // clip |residual| > this * 1.4826 * MAD
constexpr double kClipFloorMm = 1e-4;  // for noise-free clouds
constexpr int kMinFacePoints = 10;
constexpr int kFewFacePoints = 100;  // warn below
const char* const kRoles[3] = {"face_left", "face_right", "end"};

struct FaceFit {
  Plane plane;
  double rms = 0;
  int count = 0;
};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Least squares with residual clipping; the normal keeps the sign of `prior`.
FaceFit robustFit(std::vector<Eigen::Vector3d> sel, const Plane& prior) {
  PlaneFit fit = fitPlane(sel);
  for (int round = 0; round < kClipRounds; ++round) {
    std::vector<double> abs_r(fit.residuals.size());
    for (size_t i = 0; i < abs_r.size(); ++i) abs_r[i] = std::abs(fit.residuals[i]);
    const double thr = std::max(kClipSigmas * 1.4826 * median(abs_r), kClipFloorMm);
    std::vector<Eigen::Vector3d> keep;
    for (size_t i = 0; i < sel.size(); ++i)
      if (abs_r[i] <= thr) keep.push_back(sel[i]);
    if (keep.size() == sel.size() || keep.size() < static_cast<size_t>(kMinFacePoints)) break;
    sel.swap(keep);
    fit = fitPlane(sel);
  }
  FaceFit out;
  out.plane = fit.plane;
  if (out.plane.normal.dot(prior.normal) < 0) out.plane = Plane{-fit.plane.normal, -fit.plane.d};
  out.rms = fit.rms;
  out.count = static_cast<int>(sel.size());
  return out;
}

// The planes where face f has an edge other than with the corner's faces: those of the regions
// touching its region and every support plane (the table the prism stands on), leaving out planes
// nearly parallel to the face (a fragment of the face itself has no edge with it).
std::array<std::vector<Plane>, 3> edgePlanes(const std::vector<PlaneRegion>& regions,
                                             const CornerCandidate& corner) {
  std::array<std::vector<Plane>, 3> out;
  for (int f = 0; f < 3; ++f) {
    const PlaneRegion& r = regions[corner.regions[f]];
    for (int o = 0; o < static_cast<int>(regions.size()); ++o) {
      const bool touches = std::find(r.adjacent.begin(), r.adjacent.end(), o) != r.adjacent.end();
      if (!touches && !regions[o].support) continue;
      if (std::find(corner.regions.begin(), corner.regions.end(), o) != corner.regions.end())
        continue;
      const double c = std::abs(regions[o].plane.normal.dot(r.plane.normal));
      if (c < std::cos(10 * kDegToRad)) out[f].push_back(regions[o].plane);
    }
  }
  return out;
}

// Points of face f: within inlier_mm of its plane, deeper than `trim` inside the other two faces'
// planes (trim < 0 admits points just outside), inside the spec's outline plus size_tol_mm, and
// (when given) farther than edge_trim_mm from the face's edge planes.
class FaceSelector {
 public:
  FaceSelector(const std::array<Plane, 3>& planes, const Pose& T_frame_target, double trim,
               const std::array<std::vector<Plane>, 3>* edge_planes,
               const PrismLocateOptions& options)
      : planes_(planes),
        T_target_frame_(T_frame_target.inverse()),
        trim_(trim),
        edges_(edge_planes),
        o_(options),
        slant_(prismSlantWidth(options.prism)) {}

  // Face f (0 left, 1 right, 2 end) and the point in the target frame, or -1.
  int face(const Eigen::Vector3d& p, Eigen::Vector3d* q_out) const {
    std::array<double, 3> d;
    int f = 0;
    for (int g = 0; g < 3; ++g) {
      d[g] = planes_[g].signedDistance(p);
      if (std::abs(d[g]) < std::abs(d[f])) f = g;
    }
    if (std::abs(d[f]) > o_.inlier_mm) return -1;
    for (int g = 0; g < 3; ++g)
      if (g != f && d[g] > -trim_) return -1;
    const Eigen::Vector3d q = T_target_frame_ * p;
    const PrismSpec& s = o_.prism;
    const double tol = o_.size_tol_mm;
    if (f < 2) {
      if (q.x() > s.length_mm + tol || std::hypot(q.y(), q.z()) > slant_ + tol) return -1;
    } else if (-q.z() > s.height_mm + tol || std::abs(q.y()) > s.width_mm / 2 + tol) {
      return -1;
    }
    if (edges_)
      for (const Plane& e : (*edges_)[f])
        if (std::abs(e.signedDistance(p)) <= o_.edge_trim_mm) return -1;
    if (q_out) *q_out = q;
    return f;
  }

 private:
  std::array<Plane, 3> planes_;
  Pose T_target_frame_;
  double trim_;
  const std::array<std::vector<Plane>, 3>* edges_;
  const PrismLocateOptions& o_;
  double slant_;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t k = static_cast<size_t>(q * (v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Warnings for faces measuring less than the spec (on all points near each face, untrimmed).
void checkExtents(const std::vector<Eigen::Vector3d>& points, const std::array<Plane, 3>& planes,
                  const Pose& T_frame_target, const PrismLocateOptions& options,
                  std::vector<std::string>* warnings) {
  const FaceSelector selector(planes, T_frame_target, -options.inlier_mm, nullptr, options);
  std::array<std::vector<double>, 3> across_or_depth;
  std::vector<double> lateral;
  for (const auto& p : points) {
    Eigen::Vector3d q;
    const int f = selector.face(p, &q);
    if (f < 0) continue;
    across_or_depth[f].push_back(f < 2 ? std::hypot(q.y(), q.z()) : -q.z());
    if (f == 2) lateral.push_back(std::abs(q.y()));
  }
  const PrismSpec& s = options.prism;
  auto check = [&](const std::string& what, double measured, double spec) {
    if (measured < spec - options.size_tol_mm)
      warnings->push_back(what + " measures " + fixed(measured, 1) + " mm, spec " + fixed(spec, 1) +
                          " mm: partly occluded, or the prism spec is wrong");
  };
  const double q = 0.999;
  check("face_left from the ridge down", quantile(across_or_depth[0], q), prismSlantWidth(s));
  check("face_right from the ridge down", quantile(across_or_depth[1], q), prismSlantWidth(s));
  check("the end face below the vertex", quantile(across_or_depth[2], q), s.height_mm);
  check("the end face's width", 2 * quantile(lateral, q), s.width_mm);
}

// Length of the ridge: the run of occupied 2 mm bins (along the ridge, of the points within
// `band` of the ridge line on either slanted face) from the vertex, gaps up to
// max(size_tol_mm, L / 4) bridged (holes, missed scan lines). A bin is occupied when it holds a
// quarter of the typical count, so stray outliers near the ridge line do not extend it.
double ridgeLength(const std::vector<Eigen::Vector3d>& points, const std::array<Plane, 3>& planes,
                   const Pose& T_frame_target, const PrismLocateOptions& options, double band) {
  const Pose T_target_frame = T_frame_target.inverse();
  const double in = options.inlier_mm;
  constexpr double kBin = 2;
  const double reach = 2 * options.prism.length_mm + options.size_tol_mm;
  std::vector<int> bins(static_cast<size_t>(reach / kBin) + 1, 0);
  std::vector<double> last(bins.size(), 0);  // largest x in each bin
  for (const auto& p : points) {
    const double dl = planes[0].signedDistance(p), dr = planes[1].signedDistance(p);
    if (dl > in || dr > in || planes[2].signedDistance(p) > in) continue;
    if (std::abs(dl) > in && std::abs(dr) > in) continue;
    const Eigen::Vector3d q = T_target_frame * p;
    if (q.x() < 0 || q.x() >= reach || std::hypot(q.y(), q.z()) > band) continue;
    const size_t b = static_cast<size_t>(q.x() / kBin);
    ++bins[b];
    last[b] = std::max(last[b], q.x());
  }
  std::vector<int> occupied;
  for (int b : bins)
    if (b > 0) occupied.push_back(b);
  if (occupied.empty()) return 0;
  std::nth_element(occupied.begin(), occupied.begin() + occupied.size() / 2, occupied.end());
  const int min_count = std::max(2, occupied[occupied.size() / 2] / 4);
  const double max_gap = std::max(options.size_tol_mm, options.prism.length_mm / 4);
  double end = 0;
  for (size_t b = 0; b < bins.size(); ++b) {
    if (bins[b] < min_count) continue;
    if (b * kBin - end > max_gap) break;
    end = last[b];
  }
  return end;
}

}  // namespace

PrismLocation refinePrismCorner(const std::vector<Eigen::Vector3d>& points,
                                const std::vector<PlaneRegion>& regions,
                                const CornerCandidate& corner, const PrismLocateOptions& options) {
  const auto edges = edgePlanes(regions, corner);
  std::array<Plane, 3> planes = corner.planes;
  std::array<FaceFit, 3> fits;
  Eigen::Vector3d vertex = corner.vertex;
  Pose T = corner.T_frame_target;
  for (int pass = 0; pass < kPasses; ++pass) {
    const FaceSelector selector(planes, T, options.edge_trim_mm, &edges, options);
    std::array<std::vector<Eigen::Vector3d>, 3> sel;
    for (const auto& p : points) {
      const int f = selector.face(p, nullptr);
      if (f >= 0) sel[f].push_back(p);
    }
    for (int f = 0; f < 3; ++f) {
      if (static_cast<int>(sel[f].size()) < kMinFacePoints)
        throw std::runtime_error(
            std::string("locatePrism: the ") + kRoles[f] + " face of the corner at " +
            fixed(vertex, 1) + " keeps only " + std::to_string(sel[f].size()) +
            " points within inlier_mm of its plane after trimming edge_trim_mm near the edges");
      fits[f] = robustFit(std::move(sel[f]), planes[f]);
    }
    for (int f = 0; f < 3; ++f) planes[f] = fits[f].plane;
    vertex = intersectPlanes(planes[0], planes[1], planes[2]);
    bool left_first = true;
    T = prismTargetFrame(planes[0].normal, planes[1].normal, planes[2].normal, vertex, &left_first);
    if (!left_first) {  // cannot flip for a corner that passed the checks; keep roles consistent
      std::swap(planes[0], planes[1]);
      std::swap(fits[0], fits[1]);
    }
  }

  PrismLocation loc;
  loc.vertex = vertex;
  loc.T_frame_target = T;
  for (int f = 0; f < 3; ++f)
    loc.planes.push_back(LocatedPlane{kRoles[f], fits[f].plane, fits[f].rms, fits[f].count});
  const double band = std::max(3.0, 2 * detectionVoxel(options));
  loc.ridge_length_mm = ridgeLength(points, planes, T, options, band);
  checkExtents(points, planes, T, options, &loc.warnings);
  const double L = options.prism.length_mm;
  if (std::abs(loc.ridge_length_mm - L) > options.size_tol_mm)
    loc.warnings.push_back("the ridge measures " + fixed(loc.ridge_length_mm, 1) + " mm, spec " +
                           fixed(L, 1) + " mm: its far end may be occluded or outside the scan, " +
                           "or the prism spec is wrong");
  for (int f = 0; f < 3; ++f) {
    if (fits[f].count < kFewFacePoints)
      loc.warnings.push_back(std::string("the ") + kRoles[f] + " fit uses only " +
                             std::to_string(fits[f].count) + " points");
    if (fits[f].rms > 0.5 * options.inlier_mm)
      loc.warnings.push_back(std::string("the ") + kRoles[f] + " fit's rms " +
                             fixed(fits[f].rms, 3) + " mm is large for inlier_mm " +
                             fixed(options.inlier_mm, 3) + ": curved face or noisy cloud");
  }
  return loc;
}

}  // namespace stria
