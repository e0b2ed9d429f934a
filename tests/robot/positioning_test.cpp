#include "core/robot/positioning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace stria {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string errorOf(const std::string& text) {
  try {
    ApproachOrientation::parse(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Positioning, ParsesOrientationsAndRejectsBadOnes) {
  const auto o = ApproachOrientation::parse("kuka-abc:10,170,-5");
  EXPECT_FALSE(o.use_target_frame);
  EXPECT_EQ(o.convention, RotationConvention::KukaABC);
  ASSERT_EQ(o.values.size(), 3u);
  EXPECT_NEAR(o.values[1], 170 * kDeg, 1e-12);
  EXPECT_EQ(o.toString(), "kuka-abc:10,170,-5");
  EXPECT_TRUE(ApproachOrientation::parse("target").use_target_frame);
  EXPECT_EQ(ApproachOrientation::parse("quat-wxyz:0,1,0,0").values.size(), 4u);
  EXPECT_NE(errorOf("kuka-abc:1,2").find("needs 3 values"), std::string::npos);
  EXPECT_NE(errorOf("rpy:1,2,3").find("kuka-abc"), std::string::npos);  // lists valid names
  EXPECT_NE(errorOf("kuka-abc:1,x,3").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(errorOf("0,180,0").find("CONV:a,b,c"), std::string::npos);
  EXPECT_FALSE(errorOf("quat-wxyz:0,0,0,0").empty());
}

TEST(Positioning, FlangePoseFollowsEquation12) {
  Pose T_flange_tool = Pose::Identity();
  T_flange_tool.translation() << 5, -3, 150;
  T_flange_tool.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).matrix();
  Pose T_base_target = Pose::Identity();
  T_base_target.translation() << 700, 20, 40;
  T_base_target.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).matrix();
  // Flange orientation as given: the tool tip lands on the target, the flange has that rotation.
  const auto o = ApproachOrientation::parse("kuka-abc:20,175,3");
  const Pose F = flangePoseForTarget(T_base_target, o, T_flange_tool);
  EXPECT_LT(((F * T_flange_tool).translation() - T_base_target.translation()).norm(), 1e-9);
  EXPECT_TRUE(F.linear().isApprox(rotationFromValues(o.convention, o.values), 1e-12));
  // Target frame: the tool's z points into the surface (against the target's z).
  const Pose G =
      flangePoseForTarget(T_base_target, ApproachOrientation::parse("target"), T_flange_tool);
  const Pose tool = G * T_flange_tool;
  EXPECT_LT((tool.translation() - T_base_target.translation()).norm(), 1e-9);
  EXPECT_NEAR(tool.linear().col(2).dot(T_base_target.linear().col(2)), -1.0, 1e-12);
  EXPECT_NEAR(tool.linear().col(0).dot(T_base_target.linear().col(0)), 1.0, 1e-12);
}

TEST(Positioning, ReachUsesNominalIkNearestTheCurrentJoints) {
  const DhRobot robot = makeGeneric6AxisRobot();
  Eigen::VectorXd q0(6);
  q0 << 0.1, 0.2, -0.3, 0.2, 0.5, -0.4;
  const Pose target = robot.forward(q0);
  Eigen::VectorXd near = q0;
  near.array() += 0.05;
  const ReachResult r = checkReach(robot, target, near);
  ASSERT_TRUE(r.reachable) << r.message;
  EXPECT_LT((r.joints - q0).norm(), 1e-5);
  Pose far = target;
  far.translation() << 3000, 0, 500;
  const ReachResult bad = checkReach(robot, far, near);
  EXPECT_FALSE(bad.reachable);
  EXPECT_NE(bad.message.find("cannot reach"), std::string::npos) << bad.message;
  WorkspaceBox box;
  box.max.z() = target.translation().z() - 1;
  const ReachResult outside = checkReach(robot, target, near, box);
  EXPECT_FALSE(outside.reachable);
  EXPECT_NE(outside.message.find("workspace box"), std::string::npos) << outside.message;
}

TEST(Positioning, PoseTextInEachConvention) {
  Pose T = Pose::Identity();
  T.translation() << 1.5, -2, 3;
  T.linear() = rotationFromValues(RotationConvention::KukaABC, {0.1, 0.2, 0.3});
  EXPECT_EQ(formatPose(T, RotationConvention::KukaABC),
            "(1.500, -2.000, 3.000) mm, (5.7296, 11.4592, 17.1887) deg kuka-abc");
  for (auto c : {RotationConvention::FanucWPR, RotationConvention::ZYZ,
                 RotationConvention::QuaternionWXYZ, RotationConvention::RotationVector}) {
    const auto v = poseValues(T, c);
    ASSERT_EQ(static_cast<int>(v.size()), 3 + valueCount(c));
    std::vector<double> rot(v.begin() + 3, v.end());
    if (conventionUsesAngles(c))
      for (double& x : rot) x *= kDeg;
    EXPECT_TRUE(rotationFromValues(c, rot).isApprox(T.linear(), 1e-12)) << conventionName(c);
    EXPECT_NE(formatPose(T, c).find(conventionName(c)), std::string::npos);
  }
}

}  // namespace
}  // namespace stria
