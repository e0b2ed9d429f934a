#include "core/target/picked_point.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/geometry/fit.h"
#include "core/target/text.h"

namespace stria {
namespace {

constexpr int kMinNeighbours = 6;
constexpr int kClipRounds = 3;
constexpr double kClipSigmas = 3;
constexpr double kClipFloorMm = 1e-4;
const double kCos30 = std::sqrt(3.0) / 2;

double medianAbs(const std::vector<double>& r) {
  std::vector<double> a(r.size());
  for (size_t i = 0; i < r.size(); ++i) a[i] = std::abs(r[i]);
  std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
  return a[a.size() / 2];
}

}  // namespace

PickedTarget pickedPointTarget(const std::vector<Eigen::Vector3d>& points,
                               const Eigen::Vector3d& picked, const Eigen::Vector3d& viewpoint,
                               double radius_mm) {
  if (!(radius_mm > 0) || !std::isfinite(radius_mm))
    throw std::invalid_argument("pickedPointTarget: radius_mm must be finite and > 0 (got " +
                                fixed(radius_mm, 3) + ")");
  if (!picked.allFinite())
    throw std::invalid_argument("pickedPointTarget: the picked point is not finite");
  if (!viewpoint.allFinite())
    throw std::invalid_argument("pickedPointTarget: the viewpoint is not finite");

  std::vector<Eigen::Vector3d> sel;
  const double r2 = radius_mm * radius_mm;
  for (const auto& p : points)
    if (p.allFinite() && (p - picked).squaredNorm() <= r2) sel.push_back(p);
  const std::string where =
      "within " + fixed(radius_mm, 2) + " mm of the picked point " + fixed(picked, 2);
  if (static_cast<int>(sel.size()) < kMinNeighbours)
    throw std::runtime_error("pickedPointTarget: only " + std::to_string(sel.size()) + " points " +
                             where + "; need at least " + std::to_string(kMinNeighbours) +
                             " (pick on the surface or increase the radius)");
  PickedTarget t;
  t.neighbours = static_cast<int>(sel.size());

  PlaneFit fit;
  try {
    fit = fitPlane(sel);
    for (int round = 0; round < kClipRounds; ++round) {
      const double thr = std::max(kClipSigmas * 1.4826 * medianAbs(fit.residuals), kClipFloorMm);
      std::vector<Eigen::Vector3d> keep;
      for (size_t i = 0; i < sel.size(); ++i)
        if (std::abs(fit.residuals[i]) <= thr) keep.push_back(sel[i]);
      if (keep.size() == sel.size() || static_cast<int>(keep.size()) < kMinNeighbours) break;
      sel.swap(keep);
      fit = fitPlane(sel);
    }
  } catch (const std::invalid_argument&) {
    throw std::runtime_error("pickedPointTarget: the " + std::to_string(t.neighbours) + " points " +
                             where + " are collinear; no surface normal");
  }
  t.inliers = static_cast<int>(sel.size());
  t.rms_mm = fit.rms;

  Eigen::Vector3d n = fit.plane.normal;
  const double towards = fit.plane.signedDistance(viewpoint);
  if (std::abs(towards) < 1e-9 * std::max(1.0, (viewpoint - fit.centroid).norm()))
    throw std::runtime_error("pickedPointTarget: the viewpoint " + fixed(viewpoint, 2) +
                             " lies on the surface plane " + where +
                             "; cannot tell its outer side");
  if (towards < 0) n = -n;
  t.normal = n;
  t.point = picked - n.dot(picked - fit.centroid) * n;

  const Eigen::Vector3d ref =
      std::abs(n.x()) < kCos30 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = (ref - ref.dot(n) * n).normalized();
  t.T_frame_target.linear() << x, n.cross(x), n;
  t.T_frame_target.translation() = t.point;
  return t;
}

}  // namespace stria
