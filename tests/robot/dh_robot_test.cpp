#include "core/robot/dh_robot.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <stdexcept>

namespace stria {
namespace {

Eigen::VectorXd randomWithin(const DhRobot& robot, std::mt19937_64& rng, double margin = 0) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const DhJoint& j = robot.joints()[i];
    std::uniform_real_distribution<double> u(j.min_rad + margin, j.max_rad - margin);
    q[i] = u(rng);
  }
  return q;
}

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd q(v.size());
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

TEST(DhRobot, ForwardHomePose) {
  const DhRobot robot = makeGeneric6AxisRobot();
  ASSERT_EQ(robot.dof(), 6);
  const Pose T = robot.forward(Eigen::VectorXd::Zero(6));
  // Upper arm up (450 + 610 + 120), forearm and flange along +x (150 + 560 + 100).
  EXPECT_LT((T.translation() - Eigen::Vector3d(810, 0, 1180)).norm(), 1e-12);
  Eigen::Matrix3d R;
  R << 0, 0, 1, 0, -1, 0, 1, 0, 0;  // flange x = base z, y = -base y, z = base x
  EXPECT_LT((T.linear() - R).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(DhRobot, ForwardHandComputed) {
  const DhRobot robot = makeGeneric6AxisRobot();
  // A1 = 90 deg turns the home pose about base z: (810, 0, 1180) -> (0, 810, 1180).
  Pose T = robot.forward(vec({M_PI / 2, 0, 0, 0, 0, 0}));
  EXPECT_LT((T.translation() - Eigen::Vector3d(0, 810, 1180)).norm(), 1e-12);
  // A2 = 90 deg (forward) lays the upper arm along +x: shoulder at (150, 0, 450), elbow at
  // (760, 0, 450); the 120 mm elbow offset points along +x then, the forearm down (-z).
  T = robot.forward(vec({0, M_PI / 2, 0, 0, 0, 0}));
  EXPECT_LT((T.translation() - Eigen::Vector3d(150 + 610 + 120, 0, 450 - 560 - 100)).norm(), 1e-12);
  // A5 = 90 deg bends the 100 mm flange from +x to -z about the wrist centre (710, 0, 1180).
  T = robot.forward(vec({0, 0, 0, 0, M_PI / 2, 0}));
  EXPECT_LT((T.translation() - Eigen::Vector3d(710, 0, 1080)).norm(), 1e-12);
  EXPECT_LT((T.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  // A6 turns the flange about its own z only.
  const Pose T0 = robot.forward(Eigen::VectorXd::Zero(6));
  const Pose T6 = robot.forward(vec({0, 0, 0, 0, 0, 0.4}));
  EXPECT_LT((T6.translation() - T0.translation()).norm(), 1e-12);
  EXPECT_TRUE((T0.linear().transpose() * T6.linear())
                  .isApprox(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).matrix(), 1e-14));
}

TEST(DhRobot, SingleJointAndBaseFlangeFrames) {
  // One joint: T = T_base_link0 * Rz(q + off) Tz(d) Tx(a) Rx(alpha) * T_lastlink_flange.
  DhJoint j;
  j.a_mm = 100, j.d_mm = 50, j.alpha_rad = M_PI / 2, j.theta_offset_rad = 0.1;
  Pose base = Pose::Identity(), flange = Pose::Identity();
  base.translate(Eigen::Vector3d(0, 0, 1000));
  flange.translate(Eigen::Vector3d(0, 0, 10));
  const DhRobot robot({j}, base, flange);
  const Pose T = robot.forward(vec({0.4}));
  // After Rz(0.5) the link y axis is (-sin .5, cos .5, 0); Rx(+90) maps z to -y, so the
  // 10 mm along flange z is -10 mm along that link y.
  const Eigen::Vector3d ylink(-std::sin(0.5), std::cos(0.5), 0);
  const Eigen::Vector3d expected =
      Eigen::Vector3d(100 * std::cos(0.5), 100 * std::sin(0.5), 1050) - 10 * ylink;
  EXPECT_LT((T.translation() - expected).norm(), 1e-12);
}

TEST(DhRobot, JacobianMatchesNumericDifferentiation) {
  const DhRobot robot = makeGeneric6AxisRobot();
  std::mt19937_64 rng(17);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = randomWithin(robot, rng);
    const Eigen::MatrixXd J = robot.jacobian(q);
    ASSERT_EQ(J.rows(), 6);
    ASSERT_EQ(J.cols(), 6);
    for (int i = 0; i < 6; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h, qm[i] -= h;
      const Pose Tp = robot.forward(qp), Tm = robot.forward(qm);
      const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
      const Eigen::AngleAxisd d(Tp.linear() * Tm.linear().transpose());
      const Eigen::Vector3d w = d.angle() * d.axis() / (2 * h);
      EXPECT_LT((J.block<3, 1>(0, i) - v).norm(), 1e-5) << "joint " << i;
      EXPECT_LT((J.block<3, 1>(3, i) - w).norm(), 1e-8) << "joint " << i;
    }
  }
}

TEST(DhRobot, InverseRoundTripFromPerturbedSeed) {
  const DhRobot robot = makeGeneric6AxisRobot();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::VectorXd q = randomWithin(robot, rng);
    const Pose T = robot.forward(q);
    Eigen::VectorXd seed = q;
    for (int i = 0; i < 6; ++i) seed[i] += jitter(rng);
    const auto sol = robot.inverse(T, seed);
    ASSERT_TRUE(sol) << "trial " << trial << " q = " << q.transpose();
    EXPECT_TRUE(robot.withinLimits(*sol));
    const Pose back = robot.forward(*sol);
    EXPECT_LT(translationDistance(back, T), 1e-6) << trial;
    EXPECT_LT(rotationDistance(back, T), 1e-9) << trial;
  }
}

TEST(DhRobot, InverseRoundTripFromHomeSeed) {
  // A far seed exercises the restarts; any valid configuration is acceptable.
  const DhRobot robot = makeGeneric6AxisRobot();
  std::mt19937_64 rng(29);
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(6);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = randomWithin(robot, rng);
    const Pose T = robot.forward(q);
    const auto sol = robot.inverse(T, home);
    ASSERT_TRUE(sol) << "trial " << trial << " q = " << q.transpose();
    EXPECT_TRUE(robot.withinLimits(*sol));
    const Pose back = robot.forward(*sol);
    EXPECT_LT(translationDistance(back, T), 1e-6) << trial;
    EXPECT_LT(rotationDistance(back, T), 1e-9) << trial;
  }
}

TEST(DhRobot, InverseFromExactSeedReturnsSeed) {
  const DhRobot robot = makeGeneric6AxisRobot();
  const Eigen::VectorXd q = vec({0.3, 0.2, -0.5, 1.0, 0.7, -2.0});
  const auto sol = robot.inverse(robot.forward(q), q);
  ASSERT_TRUE(sol);
  EXPECT_LT((*sol - q).norm(), 1e-9);
}

TEST(DhRobot, InverseRefusesOutOfReach) {
  const DhRobot robot = makeGeneric6AxisRobot();
  Pose T = robot.forward(Eigen::VectorXd::Zero(6));
  T.translation() = Eigen::Vector3d(3000, 0, 500);  // beyond the ~1.43 m reach
  EXPECT_FALSE(robot.inverse(T, Eigen::VectorXd::Zero(6)));
  T.translation() = Eigen::Vector3d(0, 0, 4000);
  EXPECT_FALSE(robot.inverse(T, Eigen::VectorXd::Zero(6)));
}

TEST(DhRobot, InverseRespectsJointLimits) {
  // Restrict A1 to +-10 deg: a target that needs A1 = 90 deg (or -90 reaching backwards) fails.
  DhRobot full = makeGeneric6AxisRobot();
  std::vector<DhJoint> joints = full.joints();
  joints[0].min_rad = -10 * M_PI / 180;
  joints[0].max_rad = 10 * M_PI / 180;
  const DhRobot narrow(joints);
  const Eigen::VectorXd q = vec({M_PI / 2, 0.3, -0.4, 0.2, 0.5, 0.1});
  const Pose T = full.forward(q);
  EXPECT_FALSE(narrow.inverse(T, Eigen::VectorXd::Zero(6)));
  ASSERT_TRUE(full.inverse(T, Eigen::VectorXd::Zero(6)));
  // Within the range, the solution is found and respects it.
  const Eigen::VectorXd q2 = vec({0.1, 0.3, -0.4, 0.2, 0.5, 0.1});
  const auto sol = narrow.inverse(narrow.forward(q2), Eigen::VectorXd::Zero(6));
  ASSERT_TRUE(sol);
  EXPECT_TRUE(narrow.withinLimits(*sol));

  EXPECT_TRUE(full.withinLimits(Eigen::VectorXd::Zero(6)));
  EXPECT_FALSE(full.withinLimits(vec({0, 0, 0, 0, 2.5, 0})));  // A5 limit is 120 deg
}

TEST(DhRobot, InverseUsesWholeTurnNearestSeed) {
  // A6 spans +-350 deg: q6 and q6 - 2 pi are the same pose; the seed picks which.
  const DhRobot robot = makeGeneric6AxisRobot();
  const Eigen::VectorXd q = vec({0.2, 0.1, -0.3, 0.4, 0.6, 2.5});
  Eigen::VectorXd seed = q;
  seed[5] = 2.5 - 2 * M_PI + 0.1;
  const auto sol = robot.inverse(robot.forward(q), seed);
  ASSERT_TRUE(sol);
  EXPECT_NEAR((*sol)[5], 2.5 - 2 * M_PI, 1e-6);
}

TEST(DhRobot, WrongSizeAndInvalidInput) {
  const DhRobot robot = makeGeneric6AxisRobot();
  const Eigen::VectorXd q5 = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(robot.forward(q5), std::invalid_argument);
  EXPECT_THROW(robot.jacobian(q5), std::invalid_argument);
  EXPECT_THROW(robot.withinLimits(q5), std::invalid_argument);
  EXPECT_THROW(robot.inverse(Pose::Identity(), q5), std::invalid_argument);
  try {
    robot.forward(q5);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("5 values"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("6 joints"), std::string::npos) << e.what();
  }
  EXPECT_THROW(robot.forward(vec({0, 0, NAN, 0, 0, 0})), std::invalid_argument);
  EXPECT_THROW(DhRobot(std::vector<DhJoint>{}), std::invalid_argument);
  DhJoint bad;
  bad.min_rad = 1, bad.max_rad = 0;
  EXPECT_THROW(DhRobot({bad}), std::invalid_argument);
  EXPECT_EQ(DhRobot().dof(), 0);
}

}  // namespace
}  // namespace stria
