#include "core/handeye/refine_images.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/handeye/image_cost.h"
#include "core/handeye/pose_covariance.h"
#include "core/handeye/refine_pairs.h"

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

// ---- Robot pose noise (errors in the robot poses too) ----

constexpr double kRotFloorRad = 1e-9;
constexpr double kTransFloorMm = 1e-6;
constexpr double kPxFloor = 1e-6;
constexpr double kSigmaTolerance = 1e-3;  // relative change that ends the variance rounds
enum Group { kPx, kBRot, kBTrans };

struct NoisyState {
  Pose X, Y;
  std::vector<Vec6> b;  // per view: the nuisance of the true B_i (zero for a view without corners)
};

struct NoisyBuilt {
  ceres::Problem problem;
  std::array<double, 6> x{}, y{};
  std::vector<std::array<double, 6>> b;
  std::vector<int> row_group;  // per residual row, in the order Evaluate returns them
};

std::unique_ptr<NoisyBuilt> buildNoisy(const Problem& p, const std::vector<BoardObservation>& obs,
                                       const Keep& keep, const CameraModel& cam,
                                       const NoisyState& s, const std::array<double, 3>& sig) {
  auto out = std::make_unique<NoisyBuilt>();
  const NoiseOn b_model = canonicalRobotNoise(p.setup, NoiseOn::Pose);
  out->b.resize(obs.size());
  for (size_t i = 0; i < obs.size(); ++i) {
    bool any = false;
    for (size_t k = 0; k < obs[i].pixels.size(); ++k) any = any || keep[i][k];
    if (!any) continue;
    for (int k = 0; k < 6; ++k) out->b[i][k] = s.b[i][k];
    const Pose B_model = modelFrame(p.B[i], b_model);
    for (size_t k = 0; k < obs[i].pixels.size(); ++k) {
      if (!keep[i][k]) continue;
      auto* cost = new ReprojectionNoisyRobotCost{
          &cam, s.X, s.Y, B_model, b_model, obs[i].object_mm[k], obs[i].pixels[k], 1 / sig[kPx]};
      out->problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ReprojectionNoisyRobotCost, 2, 6, 6, 6>(cost), nullptr,
          out->x.data(), out->y.data(), out->b[i].data());
      out->row_group.insert(out->row_group.end(), 2, kPx);
    }
    out->problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BPriorCost, 6, 6>(
                                      new BPriorCost{1 / sig[kBRot], 1 / sig[kBTrans]}),
                                  nullptr, out->b[i].data());
    out->row_group.insert(out->row_group.end(), 3, kBRot);
    out->row_group.insert(out->row_group.end(), 3, kBTrans);
  }
  return out;
}

void absorbNoisy(const NoisyBuilt& built, NoisyState* s) {
  s->X = perturbed(s->X, Eigen::Map<const Vec6>(built.x.data()));
  s->Y = perturbed(s->Y, Eigen::Map<const Vec6>(built.y.data()));
  for (size_t i = 0; i < s->b.size(); ++i) s->b[i] = Eigen::Map<const Vec6>(built.b[i].data());
}

// One Foerstner variance-component update of the three groups (image, robot rotation, robot
// translation); returns the largest relative change.
double updateNoisySigmas(NoisyBuilt& built, std::array<double, 3>* sig) {
  double cost = 0;
  std::vector<double> r;
  ceres::CRSMatrix crs;
  built.problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, &r, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row)
    for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) J(row, crs.cols[k]) = crs.values[k];
  // Columns scaled to unit norm (the hat matrix does not change) so that the rank test is not
  // fooled by the weights' range.
  for (Eigen::Index k = 0; k < J.cols(); ++k) {
    const double n = J.col(k).norm();
    if (n > 0) J.col(k) /= n;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
  const int rank = static_cast<int>(qr.rank());
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(crs.num_rows, rank);
  std::array<double, 3> ss{}, red{};
  for (int row = 0; row < crs.num_rows; ++row) {
    const int g = built.row_group[static_cast<size_t>(row)];
    ss[g] += r[row] * r[row];
    red[g] += 1 - Q.row(row).squaredNorm();
  }
  const double floors[3] = {kPxFloor, kRotFloorRad, kTransFloorMm};
  double change = 0;
  for (int g = 0; g < 3; ++g) {
    if (red[g] < 0.5) continue;  // no redundancy in the group: keep its sigma
    const double next = std::max(floors[g], (*sig)[g] * std::sqrt(ss[g] / red[g]));
    change = std::max(change, std::abs(next - (*sig)[g]) / (*sig)[g]);
    (*sig)[g] = next;
  }
  return change;
}

// Starting robot sigmas: the closure residuals of X * A_i = B_i * Y at the image-only solution
// (per axis), where A_i are the views' own board poses.
std::array<double, 2> initialRobotSigmas(const Problem& p, const Pose& X, const Pose& Y) {
  double rot = 0, trans = 0;
  for (size_t i = 0; i < p.A.size(); ++i) {
    const Pose lhs = X * p.A[i], rhs = p.B[i] * Y;
    rot += std::pow(rotationDistance(lhs, rhs), 2);
    trans += (lhs.translation() - rhs.translation()).squaredNorm();
  }
  const double n = 3.0 * p.A.size();
  return {std::max(std::sqrt(rot / n), 1e-6), std::max(std::sqrt(trans / n), 1e-3)};
}

// The 12 x 12 covariance of X and Y of the robot-noise problem: (J^T J)^-1 of the whitened
// Jacobian (already in units), its columns scaled to unit norm first: the robot nuisances'
// weights (1 / sigma, up to 1e9) and the image columns differ by orders of magnitude, beyond
// what ceres::Covariance's rank test accepts although the scaled problem is well conditioned.
Eigen::Matrix<double, 12, 12> noisyCovariance(NoisyBuilt& built) {
  double cost = 0;
  ceres::CRSMatrix crs;
  built.problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row)
    for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) J(row, crs.cols[k]) = crs.values[k];
  Eigen::VectorXd scale = J.colwise().norm().transpose();
  for (Eigen::Index k = 0; k < scale.size(); ++k)
    if (!(scale(k) > 0)) scale(k) = 1;
  const Eigen::MatrixXd Js = J * scale.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd N = Js.transpose() * Js;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(N);
  const Eigen::VectorXd ev = eig.eigenvalues();
  if (!(ev.minCoeff() > 1e-12 * ev.maxCoeff()))
    throw std::runtime_error(
        "hand-eye image refinement: the covariance of X and Y cannot be computed (the Jacobian "
        "is rank-deficient: the motion does not determine X and Y)");
  const Eigen::MatrixXd Ninv =
      eig.eigenvectors() * ev.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  // The parameter blocks in the order added: X delta (columns 0-5), Y delta (6-11), nuisances.
  const Eigen::MatrixXd C =
      scale.cwiseInverse().asDiagonal() * Ninv * scale.cwiseInverse().asDiagonal();
  Eigen::Matrix<double, 12, 12> out = C.topLeftCorner<12, 12>();
  if (!out.allFinite())
    throw std::runtime_error("hand-eye image refinement: the covariance is not finite");
  return out;
}

ceres::Solver::Summary solveChecked(ceres::Problem* problem, int max_iterations) {
  ceres::Solver::Summary summary;
  // The nuisance poses are independent of each other: Schur-eliminate them (a 12 x 12 reduced
  // system instead of a dense QR over every nuisance).
  ceres::Solver::Options so = solverOptions(max_iterations);
  so.linear_solver_type = ceres::DENSE_SCHUR;
  ceres::Solve(so, problem, &summary);
  if (!summary.IsSolutionUsable() &&
      !(summary.termination_type == ceres::FAILURE && std::isfinite(summary.initial_cost)))
    throw std::runtime_error("hand-eye image refinement: the solver failed: " + summary.message);
  return summary;
}

}  // namespace

void ImageRefineOptions::check() const {
  if (!(huber_px > 0))
    throw std::invalid_argument("hand-eye image refinement: huber_px must be positive");
  if (max_iterations < 1)
    throw std::invalid_argument("hand-eye image refinement: max_iterations must be >= 1");
  if (max_sigma_rounds < 1)
    throw std::invalid_argument("hand-eye image refinement: max_sigma_rounds must be >= 1");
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

  // With robot pose noise: errors in the robot poses too, the three variance components
  // (image, robot rotation, robot translation) estimated from the data (Foerstner), re-solving
  // after every update; X and Y and their covariance come from that model.
  std::array<double, 3> sig{};
  std::unique_ptr<NoisyBuilt> noisy;
  if (o.robot_noise) {
    NoisyState state{X, Y, std::vector<Vec6>(obs.size(), Vec6::Zero())};
    double used_sq0 = 0;
    for (size_t i = 0; i < obs.size(); ++i) {
      const Pose T_cam_board = X.inverse() * p.B[i] * Y;
      for (size_t k = 0; k < obs[i].pixels.size(); ++k)
        if (keep[i][k])
          used_sq0 +=
              (cam.project(T_cam_board * obs[i].object_mm[k]) - obs[i].pixels[k]).squaredNorm();
    }
    const auto robot0 = initialRobotSigmas(p, X, Y);
    sig = {std::max(kPxFloor, std::sqrt(used_sq0 / (m - 12))), robot0[0], robot0[1]};
    // A first solve at the starting sigmas, so the first update sees the nuisances' residuals.
    noisy = buildNoisy(p, obs, keep, cam, state, sig);
    {
      const ceres::Solver::Summary summary = solveChecked(&noisy->problem, o.max_iterations);
      out.iterations += static_cast<int>(summary.iterations.size());
      if (summary.IsSolutionUsable()) absorbNoisy(*noisy, &state);
    }
    for (int round = 0; round < o.max_sigma_rounds; ++round) {
      noisy = buildNoisy(p, obs, keep, cam, state, sig);
      const double change = updateNoisySigmas(*noisy, &sig);
      ++out.sigma_rounds;
      noisy = buildNoisy(p, obs, keep, cam, state, sig);
      const ceres::Solver::Summary summary = solveChecked(&noisy->problem, o.max_iterations);
      out.iterations += static_cast<int>(summary.iterations.size());
      if (summary.IsSolutionUsable()) absorbNoisy(*noisy, &state);
      if (change < kSigmaTolerance) break;
    }
    X = state.X;
    Y = state.Y;
    noisy = buildNoisy(p, obs, keep, cam, state, sig);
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

  if (noisy) {
    // Already in units: the weights are the inverse estimated sigmas.
    double cost = 0;
    noisy->problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
    out.final_cost = cost;
    out.sigma_px = sig[kPx];
    out.sigmas_used.rot_B_rad = sig[kBRot];
    out.sigmas_used.trans_B_mm = sig[kBTrans];
    out.covariance = noisyCovariance(*noisy);
  } else {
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
  }
  out.std_X = poseStd(out.covariance.topLeftCorner<6, 6>());
  out.std_Y = poseStd(out.covariance.bottomRightCorner<6, 6>());
  out.solution = {Method::Refined, X, Y};
  return out;
}

}  // namespace stria::handeye
