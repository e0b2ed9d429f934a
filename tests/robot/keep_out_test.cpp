// Keep-out volumes: parsing, how deep a point is, and the path checks (a move may leave a
// keep-out it starts in, never enter one).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>

#include "core/robot/dh_robot.h"
#include "core/robot/keep_out.h"
#include "core/robot/positioning.h"

namespace stria {
namespace {

KeepOut table() {
  KeepOut k;
  k.declared = true;
  k.clearance_mm = 10;
  k.boxes.push_back(KeepOutBox::parse("table:0,-500,-100,1500,500,0"));
  return k;
}

Pose at(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

TEST(KeepOut, ParsesAndRefusesBadBoxesNamingTheText) {
  const KeepOutBox b = KeepOutBox::parse("fixture:1,2,3,4,5,6");
  EXPECT_EQ(b.name, "fixture");
  EXPECT_EQ(b.min, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(b.max, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(KeepOutBox::parse(b.toString()).max, b.max);
  for (const std::string bad : {"1,2,3,4,5,6", "x:1,2,3,4,5", "x:1,2,3,0,5,6", "x:1,2,a,4,5,6"}) {
    try {
      KeepOutBox::parse(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + bad + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(KeepOut, PenetrationCountsTheClearance) {
  const KeepOutBox b = table().boxes[0];
  EXPECT_NEAR(b.penetration({700, 0, -20}, 0), 20, 1e-12);
  EXPECT_NEAR(b.penetration({700, 0, 5}, 10), 5, 1e-12);  // 5 mm above: inside the clearance
  EXPECT_LT(b.penetration({700, 0, 15}, 10), 0);
  EXPECT_LT(b.penetration({1700, 0, -20}, 10), 0);  // beside the table
}

TEST(KeepOut, CarriedPointsAreCheckedNotOnlyTheFlange) {
  const KeepOut k = table();
  // The flange 200 mm up; a board hanging 250 mm below it goes through the table.
  const std::vector<Eigen::Vector3d> board = rectanglePoints(at(0, 0, -250), -100, -100, 100, 100);
  EXPECT_FALSE(keepOutHit(k, at(700, 0, 200), {}));
  const auto hit = keepOutHit(k, at(700, 0, 200), board, "the board");
  ASSERT_TRUE(hit);
  EXPECT_NE(hit->find("the board"), std::string::npos) << *hit;
  EXPECT_NE(hit->find("'table'"), std::string::npos) << *hit;
  // A fixture poking through the middle of a board is caught by the interior grid.
  KeepOut post;
  post.declared = true;
  post.boxes.push_back(KeepOutBox::parse("post:-5,-5,0,5,5,400"));
  post.clearance_mm = 0;
  EXPECT_TRUE(
      keepOutHit(post, at(0, 0, 300), rectanglePoints(Pose::Identity(), -100, -100, 100, 100)));
  // The flange itself in the keep-out: checkReach refuses it.
  const DhRobot robot = makeGeneric6AxisRobot();
  WorkspaceBox box;
  box.keep_out = table();
  const ReachResult r = checkReach(robot, at(700, 0, 5), Eigen::VectorXd::Zero(6), box);
  EXPECT_FALSE(r.reachable);
  EXPECT_NE(r.message.find("table"), std::string::npos) << r.message;
}

TEST(KeepOut, LinearPathsMayLeaveButNotEnter) {
  const KeepOut k = table();
  // Over the table edge and down: the end is clear but the way crosses the slab.
  const auto through = linearPathKeepOutHit(k, at(700, 0, 100), at(1700, 0, -50), {});
  ASSERT_TRUE(through);
  EXPECT_NE(through->find("along the move"), std::string::npos) << *through;
  EXPECT_FALSE(linearPathKeepOutHit(k, at(700, 0, 100), at(700, 300, 100), {}));
  // Starting 3 mm above (inside the clearance) and going up is allowed; going down is not.
  EXPECT_FALSE(linearPathKeepOutHit(k, at(700, 0, 3), at(700, 0, 100), {}));
  EXPECT_TRUE(linearPathKeepOutHit(k, at(700, 0, 3), at(700, 0, 1), {}));
  // Nothing declared, nothing checked; the planners refuse an undeclared keep-out.
  EXPECT_FALSE(linearPathKeepOutHit(KeepOut{}, at(700, 0, 100), at(700, 0, -50), {}));
  EXPECT_THROW(requireKeepOutDeclared(KeepOut{}, "plan"), std::runtime_error);
  EXPECT_NO_THROW(requireKeepOutDeclared(table(), "plan"));
}

TEST(KeepOut, JointPathsAreSampledAlongTheMove) {
  const DhRobot robot = makeGeneric6AxisRobot();
  Eigen::VectorXd q0(6), q1(6);
  q0 << 0.0, 0.3, 0.2, 0.0, 1.1, 0.0;
  q1 = q0;
  q1[0] = 1.2;  // a base turn: the flange sweeps an arc
  const Eigen::Vector3d mid = robot.forward(0.5 * (q0 + q1)).translation();
  // A post at the middle of the arc, clear of both ends.
  KeepOut k;
  k.declared = true;
  k.clearance_mm = 0;
  KeepOutBox post;
  post.name = "post";
  post.min = mid - Eigen::Vector3d(20, 20, 20);
  post.max = mid + Eigen::Vector3d(20, 20, 20);
  k.boxes.push_back(post);
  ASSERT_FALSE(keepOutHit(k, robot.forward(q0), {}));
  ASSERT_FALSE(keepOutHit(k, robot.forward(q1), {}));
  const auto hit = jointPathKeepOutHit(k, robot, q0, q1, {});
  ASSERT_TRUE(hit) << "the arc through the post was not caught";
  EXPECT_NE(hit->find("'post'"), std::string::npos);
}

}  // namespace
}  // namespace stria
