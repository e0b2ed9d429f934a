#include "core/geometry/rotation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

namespace stria {
namespace {

const RotationConvention kAll[] = {RotationConvention::KukaABC, RotationConvention::FanucWPR,
                                   RotationConvention::ZYZ, RotationConvention::QuaternionWXYZ,
                                   RotationConvention::RotationVector};

Eigen::Matrix3d aa(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).matrix();
}
const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                      Z = Eigen::Vector3d::UnitZ();

void expectRoundTrip(const Eigen::Matrix3d& R, double tol = 1e-12) {
  for (RotationConvention c : kAll) {
    const std::vector<double> v = valuesFromRotation(c, R);
    ASSERT_EQ(static_cast<int>(v.size()), valueCount(c));
    const Eigen::Matrix3d back = rotationFromValues(c, v);
    EXPECT_LT((back - R).cwiseAbs().maxCoeff(), tol) << conventionName(c) << "\n" << R;
  }
}

TEST(Rotation, RandomRoundTripAndRanges) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Eigen::Matrix3d R = q.toRotationMatrix();
    expectRoundTrip(R);
    const auto abc = valuesFromRotation(RotationConvention::KukaABC, R);
    EXPECT_LE(std::abs(abc[1]), M_PI / 2);
    EXPECT_GT(abc[0], -M_PI);
    EXPECT_GT(abc[2], -M_PI);
    const auto zyz = valuesFromRotation(RotationConvention::ZYZ, R);
    EXPECT_GE(zyz[1], 0);
    EXPECT_LE(zyz[1], M_PI);
    const auto qv = valuesFromRotation(RotationConvention::QuaternionWXYZ, R);
    EXPECT_GE(qv[0], 0);
    EXPECT_NEAR(std::hypot(std::hypot(qv[0], qv[1]), std::hypot(qv[2], qv[3])), 1, 1e-15);
    const auto rv = valuesFromRotation(RotationConvention::RotationVector, R);
    EXPECT_LE(Eigen::Vector3d(rv[0], rv[1], rv[2]).norm(), M_PI + 1e-15);
  }
}

TEST(Rotation, RandomEulerAnglesRecovered) {
  // Away from gimbal lock the canonical solution is the one we started from.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> a(-M_PI + 1e-6, M_PI),
      b(-M_PI / 2 + 1e-3, M_PI / 2 - 1e-3);
  std::uniform_real_distribution<double> bz(1e-3, M_PI - 1e-3);
  for (int i = 0; i < 2000; ++i) {
    const std::vector<double> abc = {a(rng), b(rng), a(rng)};
    const auto got = valuesFromRotation(RotationConvention::KukaABC,
                                        rotationFromValues(RotationConvention::KukaABC, abc));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], abc[k], 1e-9);
    const std::vector<double> zyz = {a(rng), bz(rng), a(rng)};
    const auto gz = valuesFromRotation(RotationConvention::ZYZ,
                                       rotationFromValues(RotationConvention::ZYZ, zyz));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(gz[k], zyz[k], 1e-9);
  }
}

TEST(Rotation, AgreesWithAngleAxisCompositions) {
  const double A = 0.3, B = -0.7, C = 2.1;
  const Eigen::Matrix3d zyx = aa(A, Z) * aa(B, Y) * aa(C, X);
  EXPECT_TRUE(rotationFromValues(RotationConvention::KukaABC, {A, B, C}).isApprox(zyx, 1e-15));
  // Fanuc W, P, R about fixed X, Y, Z: apply X first, so R = Rz(R) Ry(P) Rx(W).
  EXPECT_TRUE(rotationFromValues(RotationConvention::FanucWPR, {C, B, A}).isApprox(zyx, 1e-15));
  const Eigen::Matrix3d zyz = aa(A, Z) * aa(B, Y) * aa(C, Z);
  EXPECT_TRUE(rotationFromValues(RotationConvention::ZYZ, {A, B, C}).isApprox(zyz, 1e-15));
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  const Eigen::Vector3d rv = 1.2 * axis;
  EXPECT_TRUE(rotationFromValues(RotationConvention::RotationVector, {rv.x(), rv.y(), rv.z()})
                  .isApprox(aa(1.2, axis), 1e-15));
  const Eigen::Quaterniond q(Eigen::AngleAxisd(1.2, axis));
  EXPECT_TRUE(rotationFromValues(RotationConvention::QuaternionWXYZ, {q.w(), q.x(), q.y(), q.z()})
                  .isApprox(aa(1.2, axis), 1e-15));
}

TEST(Rotation, HandComputedExamples) {
  // KUKA A = 90 deg: x -> y.
  const Eigen::Matrix3d Rz90 = rotationFromValues(RotationConvention::KukaABC, {M_PI / 2, 0, 0});
  EXPECT_TRUE((Rz90 * X).isApprox(Y, 1e-15));
  // A = 90, B = 0, C = 90: Rz(90) Rx(90) maps z -> -y -> x... z -> Rz(Rx z) = Rz(-y) = x.
  const Eigen::Matrix3d R =
      rotationFromValues(RotationConvention::KukaABC, {M_PI / 2, 0, M_PI / 2});
  Eigen::Matrix3d expected;
  expected << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  EXPECT_LT((R - expected).cwiseAbs().maxCoeff(), 1e-15);
  const auto wpr = valuesFromRotation(RotationConvention::FanucWPR, expected);
  EXPECT_NEAR(wpr[0], M_PI / 2, 1e-15);
  EXPECT_NEAR(wpr[1], 0, 1e-15);
  EXPECT_NEAR(wpr[2], M_PI / 2, 1e-15);
  // Quaternion of 90 deg about z: (cos 45, 0, 0, sin 45).
  const auto q = valuesFromRotation(RotationConvention::QuaternionWXYZ, Rz90);
  EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q[3], std::sqrt(0.5), 1e-15);
  const auto rv = valuesFromRotation(RotationConvention::RotationVector, Rz90);
  EXPECT_NEAR(rv[2], M_PI / 2, 1e-15);
  EXPECT_NEAR(std::hypot(rv[0], rv[1]), 0, 1e-15);
  // Unnormalised quaternion input is normalised.
  EXPECT_TRUE(rotationFromValues(RotationConvention::QuaternionWXYZ, {2, 0, 0, 2}).isApprox(Rz90));
}

TEST(Rotation, IdentityGivesZeros) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (RotationConvention c : {RotationConvention::KukaABC, RotationConvention::FanucWPR,
                               RotationConvention::ZYZ, RotationConvention::RotationVector})
    for (double v : valuesFromRotation(c, I)) EXPECT_EQ(v, 0) << conventionName(c);
  EXPECT_EQ(valuesFromRotation(RotationConvention::QuaternionWXYZ, I),
            (std::vector<double>{1, 0, 0, 0}));
  expectRoundTrip(I);
}

TEST(Rotation, ZyxGimbalLock) {
  for (double B : {M_PI / 2, -M_PI / 2}) {
    for (double A : {-2.5, 0.0, 0.4, 3.0}) {
      for (double C : {-1.0, 0.0, 0.7}) {
        const Eigen::Matrix3d R = rotationFromValues(RotationConvention::KukaABC, {A, B, C});
        const auto abc = valuesFromRotation(RotationConvention::KukaABC, R);
        EXPECT_EQ(abc[2], 0) << "documented convention: C = 0 at lock";
        EXPECT_NEAR(abc[1], B, 1e-7);
        expectRoundTrip(R);
        // Near lock (within 1e-9) the general branch must still round-trip.
        for (double eps : {1e-9, -1e-9, 1e-12}) {
          const Eigen::Matrix3d Rn = rotationFromValues(
              RotationConvention::KukaABC, {A, B - (B > 0 ? 1 : -1) * std::abs(eps), C});
          expectRoundTrip(Rn);
        }
      }
    }
  }
}

TEST(Rotation, ZyzGimbalLock) {
  for (double b : {0.0, M_PI, 1e-9, M_PI - 1e-9, 1e-13}) {
    for (double a : {-2.0, 0.0, 1.1}) {
      for (double c : {-0.3, 0.0, 2.9}) {
        const Eigen::Matrix3d R = rotationFromValues(RotationConvention::ZYZ, {a, b, c});
        const auto v = valuesFromRotation(RotationConvention::ZYZ, R);
        if (b == 0 || b == M_PI) {
          EXPECT_EQ(v[2], 0);
        }
        expectRoundTrip(R);
      }
    }
  }
}

TEST(Rotation, HalfTurns) {
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(X), Eigen::Vector3d(Y), Eigen::Vector3d(Z), Eigen::Vector3d(1, 1, 0),
        Eigen::Vector3d(-1, 2, 3), Eigen::Vector3d(0, -1, 1)}) {
    const Eigen::Matrix3d R = aa(M_PI, axis);
    expectRoundTrip(R);
    const auto rv = valuesFromRotation(RotationConvention::RotationVector, R);
    const Eigen::Vector3d r(rv[0], rv[1], rv[2]);
    EXPECT_NEAR(r.norm(), M_PI, 1e-12);
    EXPECT_NEAR(std::abs(r.normalized().dot(axis.normalized())), 1, 1e-12);
    // Nearly half turns too.
    expectRoundTrip(aa(M_PI - 1e-9, axis));
  }
}

TEST(Rotation, NamesAndCounts) {
  for (RotationConvention c : kAll) EXPECT_EQ(parseRotationConvention(conventionName(c)), c);
  EXPECT_EQ(parseRotationConvention("KUKA-ABC"), RotationConvention::KukaABC);
  EXPECT_EQ(parseRotationConvention(" Fanuc-WPR "), RotationConvention::FanucWPR);
  EXPECT_EQ(parseRotationConvention("Quat-WXYZ"), RotationConvention::QuaternionWXYZ);
  EXPECT_EQ(valueCount(RotationConvention::QuaternionWXYZ), 4);
  EXPECT_EQ(valueCount(RotationConvention::RotationVector), 3);
  EXPECT_FALSE(conventionUsesAngles(RotationConvention::QuaternionWXYZ));
  EXPECT_TRUE(conventionUsesAngles(RotationConvention::KukaABC));
  EXPECT_TRUE(conventionUsesAngles(RotationConvention::RotationVector));
  try {
    parseRotationConvention("rpy");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("rpy"), std::string::npos);
    for (RotationConvention c : kAll) EXPECT_NE(msg.find(conventionName(c)), std::string::npos);
  }
}

TEST(Rotation, Errors) {
  EXPECT_THROW(rotationFromValues(RotationConvention::KukaABC, {1, 2}), std::invalid_argument);
  EXPECT_THROW(rotationFromValues(RotationConvention::QuaternionWXYZ, {1, 0, 0}),
               std::invalid_argument);
  EXPECT_THROW(rotationFromValues(RotationConvention::QuaternionWXYZ, {0, 0, 0, 0}),
               std::invalid_argument);
  EXPECT_THROW(rotationFromValues(RotationConvention::ZYZ, {0, NAN, 0}), std::invalid_argument);
  Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
  bad(0, 0) = 2;
  EXPECT_THROW(valuesFromRotation(RotationConvention::KukaABC, bad), std::invalid_argument);
  EXPECT_THROW(valuesFromRotation(RotationConvention::KukaABC, -Eigen::Matrix3d::Identity()),
               std::invalid_argument);
  try {
    rotationFromValues(RotationConvention::FanucWPR, {1, 2, 3, 4});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected 3"), std::string::npos) << e.what();
  }
}

TEST(Rotation, PoseFromXYZValues) {
  const Pose T = poseFromXYZValues(RotationConvention::KukaABC, 100, -20, 300.5, {M_PI / 2, 0, 0});
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(100, -20, 300.5)));
  EXPECT_TRUE((T.linear() * X).isApprox(Y, 1e-15));
  EXPECT_THROW(poseFromXYZValues(RotationConvention::KukaABC, NAN, 0, 0, {0, 0, 0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace stria
