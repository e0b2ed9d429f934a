#include "core/handeye/refine_pairs.h"

#include <ceres/ceres.h>

#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/handeye/pose_covariance.h"

namespace stria::handeye {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

constexpr double kRotFloorRad = 1e-10;
constexpr double kTransFloorMm = 1e-8;
// No sigma is allowed below this fraction of the other source's sigma of the same kind, which
// keeps the weights (and the Jacobian's conditioning) within a factor 1e4 of each other.
constexpr double kMinSigmaRatio = 1e-4;
constexpr double kSigmaTolerance = 1e-3;  // relative change that ends the variance rounds

// Residual groups, in the order each pair adds them: A rot, A trans, B rot, B trans (3 each).
enum Group { kARot, kATrans, kBRot, kBTrans };

std::array<double, 4> toArray(const NoiseSigmas& s) {
  return {s.rot_A_rad, s.trans_A_mm, s.rot_B_rad, s.trans_B_mm};
}
NoiseSigmas fromArray(const std::array<double, 4>& a) { return {a[0], a[1], a[2], a[3]}; }

struct State {
  Pose X, Y;
  std::vector<Vec6> b;  // nuisances of the true B_i
};

// One least-squares problem at fixed sigmas, its X and Y deltas centred on state.X, state.Y.
struct Built {
  ceres::Problem problem;
  std::array<double, 6> x{}, y{};
  std::vector<std::array<double, 6>> b;
};

std::unique_ptr<Built> build(const Problem& p, const State& s, const std::array<double, 4>& sig,
                             const PairRefineOptions& o) {
  auto out = std::make_unique<Built>();
  const size_t n = p.A.size();
  out->b.resize(n);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 6; ++k) out->b[i][k] = s.b[i][k];
    // Huber on each 3-vector: one residual block per (pose, rot|trans); the loss acts on the
    // squared norm, so its threshold in sigmas is robust_scale.
    const NoiseOn a_model = o.camera_noise;
    const NoiseOn b_model = canonicalRobotNoise(p.setup, o.robot_noise);
    ACost a{s.X,
            s.Y,
            modelFrame(p.A[i], a_model),
            modelFrame(p.B[i], b_model),
            a_model,
            b_model,
            1 / sig[kARot],
            1 / sig[kATrans]};
    BPriorCost bp{1 / sig[kBRot], 1 / sig[kBTrans]};
    ceres::LossFunction* la = o.robust ? new ceres::HuberLoss(o.robust_scale) : nullptr;
    ceres::LossFunction* lb = o.robust ? new ceres::HuberLoss(o.robust_scale) : nullptr;
    out->problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ACost, 6, 6, 6, 6>(new ACost(a)),
                                  la, out->x.data(), out->y.data(), out->b[i].data());
    out->problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<BPriorCost, 6, 6>(new BPriorCost(bp)), lb,
        out->b[i].data());
  }
  return out;
}

struct SolveStats {
  int iterations = 0;
  double cost = 0;
};

SolveStats solve(Built& built, const PairRefineOptions& o) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-14;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &built.problem, &summary);
  if (!summary.IsSolutionUsable())
    throw std::runtime_error("hand-eye pair refinement: the solver failed: " + summary.message);
  return {static_cast<int>(summary.iterations.size()), summary.final_cost};
}

// Moves the solved deltas into the state (re-centres X and Y).
void absorb(const Built& built, State* s) {
  s->X = perturbed(s->X, Eigen::Map<const Vec6>(built.x.data()));
  s->Y = perturbed(s->Y, Eigen::Map<const Vec6>(built.y.data()));
  for (size_t i = 0; i < s->b.size(); ++i) s->b[i] = Eigen::Map<const Vec6>(built.b[i].data());
}

// One Foerstner variance-component update; returns the largest relative change of the combined
// (A and B, root-sum-square) rotation and translation sigmas: the well-determined quantities
// (the split between A and B of one kind moves only slowly along a flat likelihood ridge).
double updateSigmas(Built& built, std::array<double, 4>* sig) {
  double cost = 0;
  std::vector<double> r;
  ceres::CRSMatrix crs;
  built.problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, &r, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int row = 0; row < crs.num_rows; ++row)
    for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) J(row, crs.cols[k]) = crs.values[k];
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
  const int rank = static_cast<int>(qr.rank());
  const Eigen::MatrixXd Q =
      qr.householderQ() * Eigen::MatrixXd::Identity(crs.num_rows, rank);  // thin Q
  std::array<double, 4> ss{}, red{};
  for (int row = 0; row < crs.num_rows; ++row) {
    const int g =
        (row / 6) % 2 == 0 ? (row % 6 < 3 ? kARot : kATrans) : (row % 6 < 3 ? kBRot : kBTrans);
    ss[g] += r[row] * r[row];
    red[g] += 1 - Q.row(row).squaredNorm();
  }
  std::array<double, 4> next = *sig;
  for (int g = 0; g < 4; ++g) {
    if (red[g] < 0.5) continue;  // the group carries no redundancy: keep its sigma
    next[g] = (*sig)[g] * std::sqrt(ss[g] / red[g]);
  }
  for (int g = 0; g < 4; ++g) {
    const double floor = g % 2 == 0 ? kRotFloorRad : kTransFloorMm;
    next[g] = std::max({next[g], floor, kMinSigmaRatio * next[(g + 2) % 4]});
  }
  double change = 0;
  for (int kind = 0; kind < 2; ++kind) {
    const double before = std::hypot((*sig)[kind], (*sig)[kind + 2]);
    const double after = std::hypot(next[kind], next[kind + 2]);
    change = std::max(change, std::abs(after - before) / before);
  }
  *sig = next;
  return change;
}

// Starting sigmas from the closure residuals of the initial solution, split evenly.
std::array<double, 4> initialSigmas(const Problem& p, const Solution& s) {
  double rot = 0, trans = 0;
  for (size_t i = 0; i < p.A.size(); ++i) {
    const Pose lhs = s.X * p.A[i], rhs = p.B[i] * s.Y;
    rot += std::pow(rotationDistance(lhs, rhs), 2);
    trans += (lhs.translation() - rhs.translation()).squaredNorm();
  }
  const double n = 3.0 * p.A.size();
  rot = std::max(std::sqrt(rot / n / 2), kRotFloorRad);
  trans = std::max(std::sqrt(trans / n / 2), kTransFloorMm);
  return {rot, trans, rot, trans};
}

}  // namespace

NoiseOn canonicalRobotNoise(Setup setup, NoiseOn robot_noise) {
  if (setup == Setup::EyeToHand) return robot_noise;  // B = T_base_flange
  return robot_noise == NoiseOn::Pose ? NoiseOn::Inverse : NoiseOn::Pose;
}

void PairRefineOptions::check() const {
  if (sigmas) {
    const auto a = toArray(*sigmas);
    const char* names[] = {"rot_A_rad", "trans_A_mm", "rot_B_rad", "trans_B_mm"};
    for (int g = 0; g < 4; ++g)
      if (!(a[g] > 0) || !std::isfinite(a[g]))
        throw std::invalid_argument(std::string("hand-eye pair refinement: sigmas.") + names[g] +
                                    " must be positive and finite (got " + std::to_string(a[g]) +
                                    ")");
  }
  if (!(robust_scale > 0))
    throw std::invalid_argument("hand-eye pair refinement: robust_scale must be positive");
  if (max_iterations < 1)
    throw std::invalid_argument("hand-eye pair refinement: max_iterations must be >= 1");
  if (max_sigma_rounds < 1)
    throw std::invalid_argument("hand-eye pair refinement: max_sigma_rounds must be >= 1");
}

Refined refineWithPairs(const Problem& p, const Solution& initial, const PairRefineOptions& o) {
  checkProblem(p);
  o.check();
  checkRigid(initial.X, "hand-eye pair refinement: initial X");
  checkRigid(initial.Y, "hand-eye pair refinement: initial Y");

  State state{initial.X, initial.Y, std::vector<Vec6>(p.A.size(), Vec6::Zero())};
  std::array<double, 4> sig = o.sigmas ? toArray(*o.sigmas) : initialSigmas(p, initial);
  Refined out;
  auto built = build(p, state, sig, o);
  SolveStats st = solve(*built, o);
  out.iterations += st.iterations;
  absorb(*built, &state);
  if (!o.sigmas) {
    for (int round = 0; round < o.max_sigma_rounds; ++round) {
      built = build(p, state, sig, o);
      const double change = updateSigmas(*built, &sig);
      ++out.sigma_rounds;
      built = build(p, state, sig, o);
      st = solve(*built, o);
      out.iterations += st.iterations;
      absorb(*built, &state);
      if (change < kSigmaTolerance) break;
    }
  }
  // Covariance at the re-centred solution (deltas zero).
  built = build(p, state, sig, o);
  double cost = 0;
  built->problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  out.final_cost = cost;
  out.covariance =
      poseCovariance(built->problem, built->x.data(), built->y.data(), "hand-eye pair refinement");
  out.std_X = poseStd(out.covariance.topLeftCorner<6, 6>());
  out.std_Y = poseStd(out.covariance.bottomRightCorner<6, 6>());
  out.solution.method = Method::Refined;
  out.solution.X = state.X;
  out.solution.Y = state.Y;
  out.sigmas_used = fromArray(sig);
  return out;
}

}  // namespace stria::handeye
