#include "core/geometry/fit.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace stria {
namespace {

using Points = Eigen::Matrix<double, Eigen::Dynamic, 3>;

// Flip v so its largest-magnitude component is positive: fits are reproducible, not sign-random.
template <typename V>
V orientLargestPositive(const V& v) {
  Eigen::Index i = 0;
  v.cwiseAbs().maxCoeff(&i);
  return v[i] < 0 ? V(-v) : v;
}

template <typename V>
void checkFinite(const std::vector<V>& points, const char* where) {
  for (size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument(std::string(where) + ": point " + std::to_string(i) +
                                  " is not finite");
}

template <typename V>
V centroidOf(const std::vector<V>& points) {
  V c = V::Zero();
  for (const V& p : points) c += p;
  return c / static_cast<double>(points.size());
}

double rmsOf(const std::vector<double>& r) {
  double s = 0;
  for (double x : r) s += x * x;
  return r.empty() ? 0.0 : std::sqrt(s / static_cast<double>(r.size()));
}

Plane normalizedPlane(const Plane& p, const char* which) {
  const double n = p.normal.norm();
  if (!(n > 0) || !std::isfinite(n) || !std::isfinite(p.d))
    throw std::invalid_argument(std::string(which) + ": plane normal must be finite and non-zero");
  return Plane{p.normal / n, p.d / n};
}

}  // namespace

PlaneFit fitPlane(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3)
    throw std::invalid_argument("fitPlane: need at least 3 points, got " +
                                std::to_string(points.size()));
  checkFinite(points, "fitPlane");
  PlaneFit fit;
  fit.centroid = centroidOf(points);
  Points A(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) A.row(i) = (points[i] - fit.centroid).transpose();
  // SVD of the centred points (not the covariance) keeps full precision for tiny residuals.
  Eigen::JacobiSVD<Points> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  if (!(s(1) > 1e-9 * s(0)))
    throw std::invalid_argument("fitPlane: the " + std::to_string(points.size()) +
                                " points are collinear (or coincident); a plane is undefined");
  fit.plane.normal = orientLargestPositive(Eigen::Vector3d(svd.matrixV().col(2)));
  fit.plane.d = -fit.plane.normal.dot(fit.centroid);
  fit.residuals.reserve(points.size());
  for (const auto& p : points) {
    const double r = fit.plane.signedDistance(p);
    fit.residuals.push_back(r);
    fit.max_abs = std::max(fit.max_abs, std::abs(r));
  }
  fit.rms = rmsOf(fit.residuals);
  return fit;
}

LineFit fitLine(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 2)
    throw std::invalid_argument("fitLine: need at least 2 points, got " +
                                std::to_string(points.size()));
  checkFinite(points, "fitLine");
  LineFit fit;
  fit.line.point = centroidOf(points);
  Points A(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) A.row(i) = (points[i] - fit.line.point).transpose();
  Eigen::JacobiSVD<Points> svd(A, Eigen::ComputeFullV);
  if (!(svd.singularValues()(0) > 0))
    throw std::invalid_argument("fitLine: all points coincide; a line is undefined");
  fit.line.direction = orientLargestPositive(Eigen::Vector3d(svd.matrixV().col(0)));
  for (const auto& p : points) {
    const Eigen::Vector3d v = p - fit.line.point;
    fit.residuals.push_back((v - v.dot(fit.line.direction) * fit.line.direction).norm());
  }
  fit.rms = rmsOf(fit.residuals);
  return fit;
}

LineFit2d fitLine2d(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 2)
    throw std::invalid_argument("fitLine2d: need at least 2 points, got " +
                                std::to_string(points.size()));
  checkFinite(points, "fitLine2d");
  LineFit2d fit;
  fit.line.point = centroidOf(points);
  Eigen::Matrix<double, Eigen::Dynamic, 2> A(points.size(), 2);
  for (size_t i = 0; i < points.size(); ++i) A.row(i) = (points[i] - fit.line.point).transpose();
  Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 2>> svd(A, Eigen::ComputeFullV);
  if (!(svd.singularValues()(0) > 0))
    throw std::invalid_argument("fitLine2d: all points coincide; a line is undefined");
  fit.line.direction = orientLargestPositive(Eigen::Vector2d(svd.matrixV().col(0)));
  const Eigen::Vector2d n(-fit.line.direction.y(), fit.line.direction.x());
  for (const auto& p : points) fit.residuals.push_back(n.dot(p - fit.line.point));
  fit.rms = rmsOf(fit.residuals);
  return fit;
}

void RansacOptions::check() const {
  if (!(inlier_threshold > 0) || !std::isfinite(inlier_threshold))
    throw std::invalid_argument("RansacOptions.inlier_threshold must be finite and > 0");
  if (max_iterations < 1) throw std::invalid_argument("RansacOptions.max_iterations must be >= 1");
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("RansacOptions.confidence must be in (0, 1)");
  if (min_inliers < 3) throw std::invalid_argument("RansacOptions.min_inliers must be >= 3");
}

RansacPlaneResult ransacPlane(const std::vector<Eigen::Vector3d>& points,
                              const RansacOptions& options) {
  options.check();
  const int n = static_cast<int>(points.size());
  if (n < std::max(3, options.min_inliers))
    throw std::invalid_argument("ransacPlane: need at least " +
                                std::to_string(std::max(3, options.min_inliers)) +
                                " points (min_inliers), got " + std::to_string(n));
  checkFinite(points, "ransacPlane");

  const double thr = options.inlier_threshold;
  auto inliersOf = [&](const Plane& plane) {
    std::vector<int> in;
    for (int i = 0; i < n; ++i)
      if (std::abs(plane.signedDistance(points[i])) <= thr) in.push_back(i);
    return in;
  };

  // mt19937_64 is fully specified by the standard, so a seed gives the same samples everywhere.
  std::mt19937_64 rng(options.seed);
  const auto un = static_cast<uint64_t>(n);
  std::vector<int> best;
  double needed = options.max_iterations;
  int it = 0;
  for (; it < options.max_iterations && it < needed; ++it) {
    const int i0 = static_cast<int>(rng() % un);
    int i1 = i0, i2 = i0;
    while (i1 == i0) i1 = static_cast<int>(rng() % un);
    while (i2 == i0 || i2 == i1) i2 = static_cast<int>(rng() % un);
    const Eigen::Vector3d e1 = points[i1] - points[i0], e2 = points[i2] - points[i0];
    const Eigen::Vector3d cr = e1.cross(e2);
    if (!(cr.norm() > 1e-9 * e1.norm() * e2.norm())) continue;  // collinear sample
    Plane plane{cr.normalized(), 0};
    plane.d = -plane.normal.dot(points[i0]);
    std::vector<int> in = inliersOf(plane);
    if (in.size() <= best.size()) continue;
    best = std::move(in);
    // Iterations for `confidence` of drawing one all-inlier sample at this inlier ratio.
    const double w = static_cast<double>(best.size()) / n;
    const double p_good = w * w * w;
    if (p_good >= 1) {
      needed = 0;
    } else {
      const double denom = std::log1p(-p_good);
      if (denom < 0) needed = std::log(1 - options.confidence) / denom;
    }
  }
  if (static_cast<int>(best.size()) < options.min_inliers)
    throw std::runtime_error("ransacPlane: no plane with at least " +
                             std::to_string(options.min_inliers) + " inliers (best had " +
                             std::to_string(best.size()) + ")");

  auto fitOn = [&](const std::vector<int>& idx) {
    std::vector<Eigen::Vector3d> sel;
    sel.reserve(idx.size());
    for (int i : idx) sel.push_back(points[i]);
    return fitPlane(sel);
  };
  // Least-squares refit, then re-collect inliers against the refined plane while that grows the
  // set (the minimal-sample plane is noisier than the refit).
  RansacPlaneResult result;
  result.inliers = best;
  result.fit = fitOn(best);
  result.iterations = it;
  for (int round = 0; round < 5; ++round) {
    std::vector<int> in = inliersOf(result.fit.plane);
    if (in.size() <= result.inliers.size() || in == result.inliers) break;
    try {
      PlaneFit refit = fitOn(in);
      result.inliers = std::move(in);
      result.fit = std::move(refit);
    } catch (const std::invalid_argument&) {
      break;
    }
  }
  return result;
}

Eigen::Vector3d intersectPlanes(const Plane& a, const Plane& b, const Plane& c) {
  const Plane pa = normalizedPlane(a, "intersectPlanes (a)");
  const Plane pb = normalizedPlane(b, "intersectPlanes (b)");
  const Plane pc = normalizedPlane(c, "intersectPlanes (c)");
  Eigen::Matrix3d N;
  N << pa.normal.transpose(), pb.normal.transpose(), pc.normal.transpose();
  if (std::abs(N.determinant()) < 1e-9)
    throw std::invalid_argument(
        "intersectPlanes: plane normals are (near-)parallel or coplanar; no unique point");
  return N.colPivHouseholderQr().solve(-Eigen::Vector3d(pa.d, pb.d, pc.d));
}

std::optional<Eigen::Vector3d> intersectRayPlane(const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& dir, const Plane& plane) {
  if (!(dir.norm() > 0) || !dir.allFinite() || !origin.allFinite())
    throw std::invalid_argument("intersectRayPlane: dir must be finite and non-zero");
  const Plane p = normalizedPlane(plane, "intersectRayPlane (plane)");
  const double denom = p.normal.dot(dir);
  if (std::abs(denom) <= 1e-12 * dir.norm()) return std::nullopt;
  const double t = -p.signedDistance(origin) / denom;
  if (t < 0) return std::nullopt;
  return Eigen::Vector3d(origin + t * dir);
}

}  // namespace stria
