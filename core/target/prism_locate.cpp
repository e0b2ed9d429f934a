// locatePrism: planar regions -> best corner matching the spec -> final fits.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/target/plane_regions.h"
#include "core/target/prism.h"
#include "core/target/prism_corner.h"
#include "core/target/prism_refine.h"
#include "core/target/text.h"

namespace stria {
namespace {

constexpr size_t kMinPoints = 100;
// Smallest region kept, as a fraction of the end face's expected number of voxels.
constexpr double kMinRegionFraction = 0.1;
constexpr int kMinRegionPoints = 12;
// Another valid corner farther than this from the chosen one is reported.
constexpr double kDistinctCornerMm = 10;

std::string summary(const PlaneRegions& r, double voxel) {
  int support = 0;
  for (const auto& region : r.regions) support += region.support;
  return std::to_string(r.planes) + " planes (" + std::to_string(r.regions.size()) +
         " planar regions, " + std::to_string(support) + " of them table-sized, on " +
         std::to_string(r.objects) + " objects) extracted from " +
         std::to_string(r.sampled_points) + " samples (" + fixed(voxel, 2) + " mm voxels) of " +
         std::to_string(r.input_points) + " points";
}

std::string join(const std::vector<std::string>& parts) {
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : "; ") + p;
  return s;
}

// The closer miss: a convex corner before anything else, right angles before right sizes, then
// fewer failed checks, then the least excess beyond the tolerances.
bool closer(const CornerCandidate& a, const CornerCandidate& b) {
  if (a.severity != b.severity) return a.severity < b.severity;
  if (a.failures.size() != b.failures.size()) return a.failures.size() < b.failures.size();
  return a.excess < b.excess;
}

bool sameTriple(const CornerCandidate& a, const CornerCandidate& b) {
  std::array<int, 3> x = a.regions, y = b.regions;
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  return x == y;
}

std::string describeMiss(const std::vector<PlaneRegion>& regions, const CornerCandidate& c) {
  return "face_left " + describeRegion(regions, c.regions[0]) + ", face_right " +
         describeRegion(regions, c.regions[1]) + ", end " + describeRegion(regions, c.regions[2]) +
         ": " + join(c.failures);
}

// The error message when no candidate is valid: the two closest misses (of different triples),
// every check of them evaluated.
std::string noCornerMessage(const PlaneRegions& regions, const PrismLocateOptions& options,
                            const std::string& found) {
  std::vector<CornerCandidate> all = evaluateCorners(regions.regions, options, false);
  std::sort(all.begin(), all.end(), closer);
  std::string msg = "locatePrism: no corner matching the " + toString(options.prism) +
                    " prism among " + found + ".";
  if (regions.capped_objects > 0)
    msg += " (" + std::to_string(regions.capped_objects) +
           " object(s) stopped at max_planes = " + std::to_string(options.max_planes) +
           " planes: raise it for objects with many faces.)";
  int shown = 0;
  for (size_t i = 0; i < all.size() && shown < 2; ++i) {
    bool repeat = false;
    for (size_t j = 0; j < i; ++j) repeat |= sameTriple(all[i], all[j]);
    if (repeat) continue;
    msg += (shown++ == 0 ? " Closest: " : " Next: ") + describeMiss(regions.regions, all[i]) + ".";
  }
  return msg;
}

}  // namespace

PrismLocation locatePrism(const std::vector<Eigen::Vector3d>& points,
                          const PrismLocateOptions& options, const Progress& progress) {
  options.check();
  std::vector<Eigen::Vector3d> finite;
  finite.reserve(points.size());
  for (const auto& p : points)
    if (p.allFinite()) finite.push_back(p);
  if (finite.size() < kMinPoints)
    throw std::invalid_argument("locatePrism: need at least " + std::to_string(kMinPoints) +
                                " valid points, got " + std::to_string(finite.size()) + " (of " +
                                std::to_string(points.size()) + ")");
  reportProgress(progress, 0, "locating the prism");

  const PrismSpec& spec = options.prism;
  const double voxel = detectionVoxel(options);
  PlaneRegionOptions ro;
  ro.voxel_mm = voxel;
  ro.inlier_mm = options.inlier_mm;
  ro.max_planes = options.max_planes;
  ro.seed = options.seed;
  // Wider than any face of the prism (with the tolerance and a rim): a support plane.
  const double face_diameter =
      std::max(std::hypot(spec.length_mm, prismSlantWidth(spec)), spec.width_mm);
  ro.support_diameter_mm = face_diameter + 2 * options.size_tol_mm + 4 * voxel;
  const double end_face_samples = spec.width_mm * spec.height_mm / 2 / (voxel * voxel);
  ro.min_points = std::max(kMinRegionPoints,
                           static_cast<int>(std::lround(kMinRegionFraction * end_face_samples)));
  const PlaneRegions regions = extractPlaneRegions(finite, ro, scaledProgress(progress, 0, 0.7));
  const std::string found = summary(regions, voxel);
  int face_regions = 0;
  for (const auto& r : regions.regions) face_regions += !r.support;
  if (face_regions < 3)
    throw std::runtime_error(
        "locatePrism: no corner of the " + toString(spec) + " prism: only " + found +
        "; a corner needs 3 planar regions besides the table (is the prism in the cloud?)");
  reportProgress(progress, 0.7, "matching the prism corner");

  const std::vector<CornerCandidate> candidates = evaluateCorners(regions.regions, options);
  const CornerCandidate* best = nullptr;
  for (const auto& c : candidates)
    if (c.valid() && (!best || c.penalty < best->penalty)) best = &c;
  if (!best) throw std::runtime_error(noCornerMessage(regions, options, found));

  reportProgress(progress, 0.8, "fitting the prism faces");
  PrismLocation loc;
  try {
    loc = refinePrismCorner(finite, regions.regions, *best, options);
  } catch (const std::invalid_argument& e) {  // degenerate re-fit: a data problem, not an argument
    throw std::runtime_error(std::string("locatePrism: the final fit of the corner at ") +
                             fixed(best->vertex, 1) + " failed: " + e.what());
  }
  for (const auto& c : candidates)
    if (&c != best && c.valid() && (c.vertex - best->vertex).norm() > kDistinctCornerMm) {
      loc.warnings.push_back("another corner also matches the prism at " + fixed(c.vertex, 1) +
                             " (chose the better match at " + fixed(best->vertex, 1) + ")");
      break;
    }
  reportProgress(progress, 1, "prism located");
  return loc;
}

}  // namespace stria
