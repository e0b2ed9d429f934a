#include "core/handeye/refine_images.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/handeye/image_cost.h"
#include "core/handeye/pose_covariance.h"

namespace stria::handeye {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

void checkObservations(const Problem& p, const std::vector<BoardObservation>& obs) {
  if (obs.size() != p.A.size())
    throw std::invalid_argument("hand-eye image refinement: " + std::to_string(obs.size()) +
                                " board observations for " + std::to_string(p.A.size()) +
                                " pose pairs (need one per pair, in the same order)");
  for (size_t i = 0; i < obs.size(); ++i) {
    const std::string view =
        "hand-eye image refinement: view " + std::to_string(i) + " ('" + p.names[i] + "')";
    if (obs[i].object_mm.size() != obs[i].pixels.size())
      throw std::invalid_argument(view + " has " + std::to_string(obs[i].object_mm.size()) +
                                  " board points but " + std::to_string(obs[i].pixels.size()) +
                                  " pixels");
    for (size_t k = 0; k < obs[i].pixels.size(); ++k)
      if (!obs[i].object_mm[k].allFinite() || !obs[i].pixels[k].allFinite())
        throw std::invalid_argument(view + ": corner " + std::to_string(k) + " is not finite");
  }
}

ceres::Solver::Options solverOptions(int max_iterations) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.num_threads = 1;
  return so;
}

using Keep = std::vector<std::vector<bool>>;  // per view, per corner: used in the fit

// Adds the kept corners' residuals around (X0, Y0) to `problem`; returns the residual count.
int addResiduals(ceres::Problem* problem, const Problem& p,
                 const std::vector<BoardObservation>& obs, const Keep& keep, const CameraModel& cam,
                 const Pose& X0, const Pose& Y0, const ImageRefineOptions& o, double* x,
                 double* y) {
  int m = 0;
  for (size_t i = 0; i < obs.size(); ++i)
    for (size_t k = 0; k < obs[i].pixels.size(); ++k) {
      if (!keep[i][k]) continue;
      auto* cost =
          new ReprojectionCost{&cam, X0, Y0, p.B[i], obs[i].object_mm[k], obs[i].pixels[k]};
      problem->AddResidualBlock(new ceres::AutoDiffCostFunction<ReprojectionCost, 2, 6, 6>(cost),
                                o.robust ? new ceres::HuberLoss(o.huber_px) : nullptr, x, y);
      m += 2;
    }
  return m;
}

// Marks the corners whose reprojection error exceeds max(3 huber_px, 5 robust sigmas) as unused;
// returns how many. The robust sigma is 1.4826 times the median absolute residual component.
int rejectOutliers(const Problem& p, const std::vector<BoardObservation>& obs,
                   const CameraModel& cam, const Pose& X, const Pose& Y,
                   const ImageRefineOptions& o, Keep* keep) {
  std::vector<std::vector<double>> err(obs.size());
  std::vector<double> comps;
  for (size_t i = 0; i < obs.size(); ++i) {
    const Pose T_cam_board = X.inverse() * p.B[i] * Y;
    for (size_t k = 0; k < obs[i].pixels.size(); ++k) {
      const Eigen::Vector2d e = cam.project(T_cam_board * obs[i].object_mm[k]) - obs[i].pixels[k];
      err[i].push_back(e.norm());
      comps.push_back(std::abs(e.x()));
      comps.push_back(std::abs(e.y()));
    }
  }
  std::nth_element(comps.begin(), comps.begin() + comps.size() / 2, comps.end());
  const double sigma = 1.4826 * comps[comps.size() / 2];
  const double limit = std::max(3 * o.huber_px, 5 * sigma);
  int rejected = 0;
  for (size_t i = 0; i < obs.size(); ++i)
    for (size_t k = 0; k < err[i].size(); ++k)
      if (err[i][k] > limit) {
        (*keep)[i][k] = false;
        ++rejected;
      }
  return rejected;
}

}  // namespace

void ImageRefineOptions::check() const {
  if (!(huber_px > 0))
    throw std::invalid_argument("hand-eye image refinement: huber_px must be positive");
  if (max_iterations < 1)
    throw std::invalid_argument("hand-eye image refinement: max_iterations must be >= 1");
}

Refined refineWithImages(const Problem& p, const std::vector<BoardObservation>& obs,
                         const CameraModel& cam, const Solution& initial,
                         const ImageRefineOptions& o) {
  checkProblem(p);
  o.check();
  cam.check();
  checkObservations(p, obs);
  checkRigid(initial.X, "hand-eye image refinement: initial X");
  checkRigid(initial.Y, "hand-eye image refinement: initial Y");

  Refined out;
  Pose X = initial.X, Y = initial.Y;
  Keep keep(obs.size());
  for (size_t i = 0; i < obs.size(); ++i) keep[i].assign(obs[i].pixels.size(), true);
  int m = 0;
  // Solve, re-centre the deltas on the solution, and solve once more so the covariance is taken
  // at a zero delta (its axes are then exactly the documented parent-frame axes). With the robust
  // loss, the corners the first solve leaves far off are dropped before the second.
  for (int pass = 0; pass < 2; ++pass) {
    std::array<double, 6> x{}, y{};
    ceres::Problem problem;
    m = addResiduals(&problem, p, obs, keep, cam, X, Y, o, x.data(), y.data());
    if (m <= 12)
      throw std::invalid_argument("hand-eye image refinement: " + std::to_string(m / 2) +
                                  " corners in all views are too few for 12 unknowns");
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions(o.max_iterations), &problem, &summary);
    // The second pass starts at the first one's optimum: with the tight tolerances, rounding can
    // make every trial step's model decrease non-positive, which Ceres counts as invalid steps and
    // ends in FAILURE although nothing is wrong (seen once in a CLI capture run). The first pass's
    // solution stands then (zero deltas); any other failure is one.
    if (!summary.IsSolutionUsable()) {
      if (pass == 1 && summary.termination_type == ceres::FAILURE &&
          std::isfinite(summary.initial_cost)) {
        x.fill(0);
        y.fill(0);
      } else {
        throw std::runtime_error("hand-eye image refinement: the solver failed: " +
                                 summary.message);
      }
    }
    out.iterations += static_cast<int>(summary.iterations.size());
    X = perturbed(X, Eigen::Map<const Vec6>(x.data()));
    Y = perturbed(Y, Eigen::Map<const Vec6>(y.data()));
    if (pass == 0 && o.robust) out.rejected_corners = rejectOutliers(p, obs, cam, X, Y, o, &keep);
  }

  // Residuals at the solution, per view (all corners, so a rejected view shows how far off it
  // is); the unit-weight variance from the corners used.
  double sum_sq = 0, used_sq = 0;
  int count = 0;
  for (size_t i = 0; i < obs.size(); ++i) {
    const Pose T_cam_board = X.inverse() * p.B[i] * Y;
    double view_sq = 0;
    for (size_t k = 0; k < obs[i].pixels.size(); ++k) {
      const double e2 =
          (cam.project(T_cam_board * obs[i].object_mm[k]) - obs[i].pixels[k]).squaredNorm();
      view_sq += e2;
      if (keep[i][k]) used_sq += e2;
    }
    const size_t nk = obs[i].pixels.size();
    out.view_rms_px.push_back(nk ? std::sqrt(view_sq / nk) : -1.0);
    sum_sq += view_sq;
    count += static_cast<int>(nk);
  }
  out.rms_px = std::sqrt(sum_sq / count);
  const double s2 = used_sq / (m - 12);
  out.sigma_px = std::sqrt(s2);

  // Covariance at the final solution (zero deltas).
  std::array<double, 6> x{}, y{};
  ceres::Problem problem;
  addResiduals(&problem, p, obs, keep, cam, X, Y, o, x.data(), y.data());
  double cost = 0;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  out.final_cost = cost;
  out.covariance = s2 * poseCovariance(problem, x.data(), y.data(), "hand-eye image refinement");
  out.std_X = poseStd(out.covariance.topLeftCorner<6, 6>());
  out.std_Y = poseStd(out.covariance.bottomRightCorner<6, 6>());
  out.solution = {Method::Refined, X, Y};
  return out;
}

}  // namespace stria::handeye
