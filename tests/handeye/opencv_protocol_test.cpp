// The synthetic protocol of OpenCV's hand-eye tests (modules/calib3d/test/
// test_calibration_hand_eye.cpp: simulateDataEyeToHand / simulateDataEyeInHand), in millimetres:
// - rig: the far transform (eye-to-hand: T_base_cam; eye-in-hand: T_base_board) with angle
//   10..50 deg resp. 5..85 deg and translation components 500..3500 mm, the near one
//   (T_flange_board resp. T_flange_cam) with 5..85 resp. 10..50 deg and 50..500 mm; 10 robot
//   poses T_base_flange with 5..45 deg and 500..1500 mm. As in OpenCV, the rotation axis'
//   components are drawn in [-1, 1] without normalising (the angle scales with the axis' length)
//   and every angle and translation component gets a random sign;
// - noise, as OpenCV adds it: N(0, 0.002) on each rotation-vector component and N(0, 5 mm) on each
//   translation component of the camera's T_cam_board; 0.001 and 1 mm on the matrix the robot pose
//   is handed to OpenCV as: T_flange_base in the eye-to-hand test, T_base_flange in eye-in-hand.
// 100 trials each. Errors: geodesic rotation angle and translation distance of X and Y.
//
// Compared: OpenCV's SHAH and LI (solveOpenCv), the paper's linear solution, refineWithPairs with
// default options (sigmas estimated from the data), and as a yardstick the exact maximum-
// likelihood estimate of this protocol (its true noise model on the rotation vectors and its
// true sigmas, started from the truth), which no estimator can beat on average by much.
#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "core/handeye/linear_solver.h"
#include "core/handeye/opencv_solvers.h"
#include "core/handeye/refine_pairs.h"
#include "tests/handeye/handeye_synth.h"

namespace stria::handeye {
namespace {

using test::kDeg;
using Vec6 = Eigen::Matrix<double, 6, 1>;

constexpr int kTrials = 100, kPoses = 10;
constexpr double kRotA = 0.002, kTransA = 5.0, kRotB = 0.001, kTransB = 1.0;

// OpenCV's generatePose (random_sign = true).
Pose openCvPose(std::mt19937& rng, double min_deg, double max_deg, double min_mm, double max_mm) {
  std::uniform_real_distribution<double> u(-1, 1), ang(min_deg * kDeg, max_deg * kDeg),
      tr(min_mm, max_mm);
  auto sign = [&] { return std::copysign(1.0, u(rng)); };
  const Eigen::Vector3d axis(u(rng), u(rng), u(rng));
  const double theta = ang(rng) * sign();
  Eigen::Vector3d t;
  for (int k = 0; k < 3; ++k) t[k] = tr(rng);
  for (int k = 0; k < 3; ++k) t[k] *= sign();
  return test::makePose(theta * axis, t);
}

// OpenCV's noise: added to the rotation vector's components and the translation's.
Pose perturbRotvec(std::mt19937& rng, const Pose& T, double rot_rad, double trans_mm) {
  const Eigen::Vector3d w = logRotation(T.linear()) + test::gaussian3(rng, rot_rad);
  return test::makePose(w, T.translation() + test::gaussian3(rng, trans_mm));
}

struct Trial {
  Pose X, Y;  // truth
  Problem problem;
  std::vector<Pose> C;  // the perturbed robot matrices (= B_i^-1 in both setups)
};

Trial openCvTrial(std::mt19937& rng, Setup setup) {
  Trial t;
  const bool to_hand = setup == Setup::EyeToHand;
  t.X = to_hand ? openCvPose(rng, 10, 50, 500, 3500) : openCvPose(rng, 10, 50, 50, 500);
  t.Y = to_hand ? openCvPose(rng, 5, 85, 50, 500) : openCvPose(rng, 5, 85, 500, 3500);
  std::vector<PosePair> pairs;
  for (int i = 0; i < kPoses; ++i) {
    const Pose T_base_flange = openCvPose(rng, 5, 45, 500, 1500);
    const Pose B = to_hand ? T_base_flange : Pose(T_base_flange.inverse());
    PosePair pp;
    pp.T_cam_board = perturbRotvec(rng, t.X.inverse() * B * t.Y, kRotA, kTransA);
    t.C.push_back(perturbRotvec(rng, B.inverse(), kRotB, kTransB));
    pp.T_base_flange = to_hand ? Pose(t.C.back().inverse()) : t.C.back();
    pairs.push_back(pp);
  }
  t.problem = makeProblem(setup, pairs);
  return t;
}

// ---- The exact likelihood of the protocol (test-only yardstick) ----

inline double value(double v) { return v; }
template <typename J>
double value(const J& v) {
  return v.a;
}

// Residuals of one pair under the protocol's own noise model: rotation-vector and translation
// differences of A (sigmas 0.002, 5) and of the robot matrix C (0.001, 1), C's truth being
// (rvec_C - c_rot, t_C - c_trans).
struct ExactCost {
  Pose X0, Y0;
  Eigen::Vector3d wA, tA, wC, tC;  // measured rotation vectors and translations
  template <typename T>
  bool operator()(const T* x, const T* y, const T* c, T* res) const {
    Mat3<T> Rx, Ry;
    Vec3<T> tx, ty;
    perturbedT(X0, x, &Rx, &tx);
    perturbedT(Y0, y, &Ry, &ty);
    const T wc[3] = {wC[0] - c[0], wC[1] - c[1], wC[2] - c[2]};
    const Mat3<T> Rc = expRotationT(wc);
    const Vec3<T> tc = tC.cast<T>() - Vec3<T>(c[3], c[4], c[5]);
    const Mat3<T> Rb = Rc.transpose();
    const Vec3<T> tb = -(Rb * tc);
    const Mat3<T> Ra = Rx.transpose() * Rb * Ry;
    const Vec3<T> ta = Rx.transpose() * (Rb * ty + tb - tx);
    Vec3<T> wp = logRotationT<T>(Ra);
    // The rotation vector nearest the measured one (theta a == (theta - 2 pi) a).
    const Eigen::Vector3d wpd(value(wp[0]), value(wp[1]), value(wp[2]));
    if ((wpd - wA).norm() > M_PI / 2 && wpd.norm() > 1) wp = wp * T(1 - 2 * M_PI / wpd.norm());
    for (int k = 0; k < 3; ++k) {
      res[k] = (wA[k] - wp[k]) / kRotA;
      res[3 + k] = (tA[k] - ta[k]) / kTransA;
      res[6 + k] = c[k] / kRotB;
      res[9 + k] = c[3 + k] / kTransB;
    }
    return true;
  }
};

Solution exactMle(const Trial& t) {
  std::array<double, 6> x{}, y{};
  std::vector<Vec6> c(kPoses);
  ceres::Problem problem;
  for (int i = 0; i < kPoses; ++i) {
    // X and Y start at the truth, the robot matrices at their measurements (c = 0).
    const Pose& C = t.C[i];
    c[i].setZero();
    auto* cost = new ExactCost{t.X,
                               t.Y,
                               logRotation(t.problem.A[i].linear()),
                               t.problem.A[i].translation(),
                               logRotation(C.linear()),
                               C.translation()};
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ExactCost, 12, 6, 6, 6>(cost), nullptr,
                             x.data(), y.data(), c[i].data());
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.function_tolerance = so.gradient_tolerance = so.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  // A reference estimator of this test only (the exact maximum likelihood), a refinement.
  return {Method::Refined, perturbed(t.X, Eigen::Map<const Vec6>(x.data())),
          perturbed(t.Y, Eigen::Map<const Vec6>(y.data()))};
}

// ---- Statistics ----

struct Means {
  double xr = 0, xt = 0, yr = 0, yt = 0;  // deg, mm, deg, mm
  void add(const Solution& s, const Trial& t) {
    xr += rotationDistance(s.X, t.X) / kDeg / kTrials;
    xt += translationDistance(s.X, t.X) / kTrials;
    yr += rotationDistance(s.Y, t.Y) / kDeg / kTrials;
    yt += translationDistance(s.Y, t.Y) / kTrials;
  }
  void print(const char* protocol, const char* what, const Means* ref = nullptr) const {
    std::printf("[ %-11s ] %-22s mean error X: %.4f deg %6.3f mm   Y: %.4f deg %6.3f mm", protocol,
                what, xr, xt, yr, yt);
    if (ref)
      std::printf("   (x best: %.2f %.2f %.2f %.2f)", xr / ref->xr, xt / ref->xt, yr / ref->yr,
                  yt / ref->yt);
    std::printf("\n");
  }
};

struct Results {
  Means shah, li, linear, refined, exact, best;
  double refine_seconds = 0;
};

Results runProtocol(Setup setup, unsigned seed) {
  std::mt19937 rng(seed);
  Results r;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Trial t = openCvTrial(rng, setup);
    r.shah.add(solveOpenCv(t.problem, OpenCvMethod::Shah), t);
    r.li.add(solveOpenCv(t.problem, OpenCvMethod::Li), t);
    const Solution lin = solveLinear(t.problem);
    r.linear.add(lin, t);
    const auto start = std::chrono::steady_clock::now();
    r.refined.add(refineWithPairs(t.problem, lin).solution, t);
    r.refine_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.exact.add(exactMle(t), t);
  }
  r.best = {std::min(r.shah.xr, r.li.xr), std::min(r.shah.xt, r.li.xt),
            std::min(r.shah.yr, r.li.yr), std::min(r.shah.yt, r.li.yt)};
  const char* name = setup == Setup::EyeToHand ? "eye-to-hand" : "eye-in-hand";
  r.shah.print(name, "OpenCV SHAH", &r.best);
  r.li.print(name, "OpenCV LI", &r.best);
  r.linear.print(name, "linear (paper)", &r.best);
  r.refined.print(name, "refineWithPairs", &r.best);
  r.exact.print(name, "exact MLE (yardstick)", &r.best);
  std::printf("[ %-11s ] %d trials of %d poses; refineWithPairs %.2f s in all\n", name, kTrials,
              kPoses, r.refine_seconds);
  return r;
}

void recordMeans(const char* prefix, const Means& m) {
  ::testing::Test::RecordProperty(std::string(prefix) + "_X_rot_deg", std::to_string(m.xr));
  ::testing::Test::RecordProperty(std::string(prefix) + "_X_trans_mm", std::to_string(m.xt));
  ::testing::Test::RecordProperty(std::string(prefix) + "_Y_rot_deg", std::to_string(m.yr));
  ::testing::Test::RecordProperty(std::string(prefix) + "_Y_trans_mm", std::to_string(m.yt));
}

// OpenCV's eye-in-hand protocol: the ML refinement beats the better of SHAH and LI by more than
// 20 % on all four errors.
TEST(OpenCvProtocol, EyeInHandRefinedBeatsShahAndLiByTwentyPercent) {
  const Results r = runProtocol(Setup::EyeInHand, 20240611);
  recordMeans("refined", r.refined);
  recordMeans("shah", r.shah);
  recordMeans("li", r.li);
  EXPECT_LT(r.refined.xr, 0.8 * r.best.xr);
  EXPECT_LT(r.refined.xt, 0.8 * r.best.xt);
  EXPECT_LT(r.refined.yr, 0.8 * r.best.yr);
  EXPECT_LT(r.refined.yt, 0.8 * r.best.yt);
}

// OpenCV's eye-to-hand protocol. Here LI (given metres) is already close to the bound: even the
// exact MLE gains only about 15 % over the better of SHAH and LI (1000 trials: 0.84, 0.85, 0.82,
// 0.85), so a 0.8 target is out of reach of any estimator. The test asserts that the refinement
// (estimated sigmas, generic noise model) is within 5 % of the exact MLE on every error, and
// clearly better than the better of SHAH and LI on every error.
TEST(OpenCvProtocol, EyeToHandRefinedAtTheMaximumLikelihoodBound) {
  const Results r = runProtocol(Setup::EyeToHand, 20240612);
  recordMeans("refined", r.refined);
  recordMeans("shah", r.shah);
  recordMeans("li", r.li);
  recordMeans("exact_mle", r.exact);
  EXPECT_LT(r.refined.xr, 1.05 * r.exact.xr);
  EXPECT_LT(r.refined.xt, 1.05 * r.exact.xt);
  EXPECT_LT(r.refined.yr, 1.05 * r.exact.yr);
  EXPECT_LT(r.refined.yt, 1.05 * r.exact.yt);
  // Over seeds the ratio to the better of SHAH and LI is 0.79-0.91 (0.85 on 1000 trials).
  EXPECT_LT(r.refined.xr, 0.95 * r.best.xr);
  EXPECT_LT(r.refined.xt, 0.95 * r.best.xt);
  EXPECT_LT(r.refined.yr, 0.95 * r.best.yr);
  EXPECT_LT(r.refined.yt, 0.95 * r.best.yt);
}

}  // namespace
}  // namespace stria::handeye
