// The expected error at a target (core/ops/predicted_error.h): the sources add up, a known
// covariance propagates as it should, and a calibration without a covariance gives no figure but
// the reason.
#include "core/ops/predicted_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/rig.h"

namespace stria::ops {
namespace {

// A complete calibration on the paper rig's true geometry: camera (with stds), a fixed laser
// plane through the working area, X, the tool, and their covariances.
RigCalibration completeCalibration() {
  const sim::Rig rig = sim::builtinPaperRig();
  RigCalibration c;
  CameraSection cam;
  cam.model = rig.camera.model;
  cam.std_fx = cam.std_fy = 0.5;
  cam.std_cx = cam.std_cy = 0.1;
  c.camera = cam;
  LaserSection laser;
  laser.normal = Eigen::Vector3d(1, 0, -0.3).normalized();  // through (0, 0, 900) ...
  laser.d_mm = laser.normal.dot(Eigen::Vector3d(0, 0, 900));
  laser.std_offset_mm = 0.02;
  c.laser = laser;
  HandEyeSection h;
  h.X = rig.camera.T_base_cam;
  h.Y = rig.robot.T_flange_board;
  Eigen::Matrix<double, 12, 12> cov = Eigen::Matrix<double, 12, 12>::Zero();
  for (int k = 0; k < 3; ++k) {
    cov(k, k) = std::pow(2e-5, 2);         // X rot, rad
    cov(3 + k, 3 + k) = std::pow(0.1, 2);  // X trans, mm
  }
  h.covariance = cov;
  h.robot_sigma_trans_mm = 0.05;
  c.handeye = h;
  ToolSection t;
  t.T_flange_tool = rig.robot.T_flange_tool;
  Eigen::Matrix<double, 6, 6> tc = Eigen::Matrix<double, 6, 6>::Zero();
  for (int k = 0; k < 3; ++k) tc(3 + k, 3 + k) = std::pow(0.04, 2);
  t.covariance = tc;
  c.tool = t;
  return c;
}

double contribution(const PredictedError& e, const std::string& source) {
  for (const auto& c : e.contributions)
    if (c.source == source) return c.mm;
  ADD_FAILURE() << "no contribution " << source;
  return -1;
}

TEST(PredictedError, SourcesAddUpAndTheLargestIsNamed) {
  const RigCalibration c = completeCalibration();
  const Eigen::Vector3d p_cam(0, 0, 900);
  Pose T_base_tool = Pose::Identity();
  T_base_tool.translation() = c.handeye->X * p_cam;
  const PredictedError e = predictFlangeError(c, p_cam, T_base_tool);
  ASSERT_TRUE(e.mm) << e.reason;
  EXPECT_TRUE(e.reason.empty());
  ASSERT_EQ(e.contributions.size(), 5u);
  double sum_sq = 0, largest = 0;
  std::string name;
  for (const auto& part : e.contributions) {
    sum_sq += part.mm * part.mm;
    if (part.mm > largest) {
      largest = part.mm;
      name = part.source;
    }
  }
  // sqrt(trace) adds in squares over independent sources.
  EXPECT_NEAR(*e.mm, std::sqrt(sum_sq), 1e-9);
  EXPECT_EQ(e.largest, name);
  // Known shares: the tool's translation (flange moves opposite, same size: sqrt(3) 0.04), the
  // robot's sqrt(3) 0.05, X's translation sqrt(3) 0.1 plus its rotation at ~900 mm.
  EXPECT_NEAR(contribution(e, "tool"), std::sqrt(3.0) * 0.04, 1e-6);
  EXPECT_NEAR(contribution(e, "robot"), std::sqrt(3.0) * 0.05, 1e-12);
  const double he = contribution(e, "handeye");
  EXPECT_GT(he, std::sqrt(3.0) * 0.1);
  EXPECT_LT(he, std::sqrt(3 * 0.01 + 2 * std::pow(2e-5 * 1000, 2)));
  EXPECT_EQ(e.largest, "handeye");
  // The laser plane's offset std moves the point along the ray by 0.02 / |n . ray|.
  EXPECT_NEAR(contribution(e, "laser_planes"), 0.02 / std::abs(c.laser->normal.z()), 1e-6);
  EXPECT_GT(contribution(e, "camera"), 0);

  // The target alone: no tool, no robot.
  const PredictedError t = predictTargetError(c, p_cam);
  ASSERT_TRUE(t.mm);
  EXPECT_EQ(t.contributions.size(), 3u);
  EXPECT_LT(*t.mm, *e.mm);
}

TEST(PredictedError, MissingCovarianceGivesNoFigureButTheReason) {
  const Eigen::Vector3d p_cam(0, 0, 900);
  {
    RigCalibration c = completeCalibration();
    c.handeye->covariance.reset();  // e.g. a file written before covariances were stored
    const PredictedError e = predictTargetError(c, p_cam);
    EXPECT_FALSE(e.mm);
    EXPECT_NE(e.reason.find("handeye section has no covariance"), std::string::npos) << e.reason;
    EXPECT_TRUE(e.contributions.empty());
  }
  {
    RigCalibration c = completeCalibration();
    c.tool->covariance.reset();
    EXPECT_TRUE(predictTargetError(c, p_cam).mm);  // the target does not need the tool
    const PredictedError e = predictFlangeError(c, p_cam, Pose::Identity());
    EXPECT_FALSE(e.mm);
    EXPECT_NE(e.reason.find("tool section has no covariance"), std::string::npos) << e.reason;
  }
  {
    RigCalibration c = completeCalibration();
    c.camera->std_fx = c.camera->std_fy = 0;
    const PredictedError e = predictTargetError(c, p_cam);
    EXPECT_FALSE(e.mm);
    EXPECT_NE(e.reason.find("camera section has no standard deviations"), std::string::npos);
  }
  {
    RigCalibration c = completeCalibration();
    c.handeye->robot_sigma_trans_mm = 0;
    const PredictedError e = predictFlangeErrorForBaseTarget(c, Pose::Identity());
    EXPECT_FALSE(e.mm);
    EXPECT_NE(e.reason.find("robot pose noise"), std::string::npos) << e.reason;
  }
}

}  // namespace
}  // namespace stria::ops
