#include "core/handeye/cross_validation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/handeye/linear_solver.h"

namespace stria::handeye {
namespace {

constexpr double kDeg = 180.0 / M_PI;

Problem without(const Problem& p, size_t k) {
  Problem q;
  q.setup = p.setup;
  for (size_t i = 0; i < p.A.size(); ++i) {
    if (i == k) continue;
    q.names.push_back(p.names[i]);
    q.A.push_back(p.A[i]);
    q.B.push_back(p.B[i]);
  }
  return q;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Jackknife spread of a set of poses: translation (mm) and rotation (deg) about their mean.
std::pair<double, double> jackknifeStd(const std::vector<Pose>& poses) {
  const double n = static_cast<double>(poses.size());
  Eigen::Vector3d mean_t = Eigen::Vector3d::Zero();
  for (const auto& T : poses) mean_t += T.translation() / n;
  // Rotations as rotation vectors relative to the first: small, so their mean is meaningful.
  const Eigen::Matrix3d R0 = poses.front().linear();
  std::vector<Eigen::Vector3d> w;
  Eigen::Vector3d mean_w = Eigen::Vector3d::Zero();
  for (const auto& T : poses) {
    const Eigen::AngleAxisd aa(R0.transpose() * T.linear());
    w.push_back(aa.axis() * aa.angle());
    mean_w += w.back() / n;
  }
  double st = 0, sr = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    st += (poses[i].translation() - mean_t).squaredNorm();
    sr += (w[i] - mean_w).squaredNorm();
  }
  return {std::sqrt((n - 1) / n * st), std::sqrt((n - 1) / n * sr) * kDeg};
}

}  // namespace

CrossValidation crossValidate(const Problem& problem,
                              const std::vector<BoardObservation>& observations,
                              const CameraModel& camera, const ImageRefineOptions& image_options,
                              const PairRefineOptions& pair_options, const Progress& progress) {
  checkProblem(problem);
  const size_t n = problem.A.size();
  if (n < 4)
    throw std::invalid_argument("hand-eye cross-validation needs at least 4 poses (got " +
                                std::to_string(n) + ")");
  const bool images = !observations.empty();
  if (images && observations.size() != n)
    throw std::invalid_argument(
        "hand-eye cross-validation: " + std::to_string(observations.size()) + " views for " +
        std::to_string(n) + " poses");
  CrossValidation cv;
  std::vector<Pose> Xs, Ys;
  double corner_sq = 0;
  size_t corners = 0;
  for (size_t k = 0; k < n; ++k) {
    reportProgress(progress, static_cast<double>(k) / n,
                   "cross-validation: without " + problem.names[k]);
    const Problem sub = without(problem, k);
    const Solution linear = solveLinear(sub);
    Solution s;
    if (images) {
      std::vector<BoardObservation> obs;
      for (size_t i = 0; i < n; ++i)
        if (i != k) obs.push_back(observations[i]);
      s = refineWithImages(sub, obs, camera, linear, image_options).solution;
    } else {
      s = refineWithPairs(sub, linear, pair_options).solution;
    }
    Xs.push_back(s.X);
    Ys.push_back(s.Y);
    // X * A = B * Y: the held-out board pose as the robot pose predicts it.
    const Pose predicted = s.X.inverse() * problem.B[k] * s.Y;
    HeldOutPose h;
    h.name = problem.names[k];
    h.trans_mm = translationDistance(predicted, problem.A[k]);
    h.rot_deg = rotationDistance(predicted, problem.A[k]) * kDeg;
    if (images && !observations[k].pixels.empty()) {
      double sq = 0;
      const auto& o = observations[k];
      for (size_t j = 0; j < o.pixels.size(); ++j)
        sq += (camera.project(predicted * o.object_mm[j]) - o.pixels[j]).squaredNorm();
      h.reproj_px = std::sqrt(sq / static_cast<double>(o.pixels.size()));
      corner_sq += sq;
      corners += o.pixels.size();
    }
    cv.trans_mm += h.trans_mm / static_cast<double>(n);
    cv.rot_deg += h.rot_deg / static_cast<double>(n);
    cv.per_pose.push_back(h);
  }
  if (corners > 0) cv.rms_px = std::sqrt(corner_sq / static_cast<double>(corners));
  std::tie(cv.X_std_mm, cv.X_std_deg) = jackknifeStd(Xs);
  std::tie(cv.Y_std_mm, cv.Y_std_deg) = jackknifeStd(Ys);
  // A station far off the others' prediction: judged against the median of the rest.
  for (size_t k = 0; k < n; ++k) {
    std::vector<double> t, r;
    for (size_t i = 0; i < n; ++i)
      if (i != k) {
        t.push_back(cv.per_pose[i].trans_mm);
        r.push_back(cv.per_pose[i].rot_deg);
      }
    const HeldOutPose& h = cv.per_pose[k];
    if ((h.trans_mm > 3 * median(t) && h.trans_mm > 1.0) ||
        (h.rot_deg > 3 * median(r) && h.rot_deg > 0.1))
      cv.outlier_poses.push_back(h.name);
  }
  reportProgress(progress, 1.0, "cross-validation done");
  return cv;
}

}  // namespace stria::handeye
