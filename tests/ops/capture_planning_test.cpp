// The Qt-free planning and bookkeeping behind the capture wizards (core/ops: coverage, the
// camera view plan), tested without a GUI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/board.h"
#include "core/ops/camera_view_plan.h"
#include "core/ops/coverage.h"
#include "core/ops/handeye_plan.h"
#include "core/robot/dh_robot.h"
#include "core/robot/positioning.h"
#include "core/sim/rig.h"
#include "core/sim/rig_collision.h"
#include "core/sim/view_plan.h"
#include "core/sim/virtual_cell.h"

namespace stria {
namespace {

// A 4 x 3 corner grid, 50 x 40 px pitch, first corner at (u0, v0).
std::vector<cv::Point2f> grid(float u0, float v0, float du = 50, float dv = 40) {
  std::vector<cv::Point2f> c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) c.emplace_back(u0 + du * j, v0 + dv * i);
  return c;
}

TEST(CapturePlanning, CoverageOfHandMadeCorners) {
  const BoardSpec board = BoardSpec::parse("chessboard:4x3:10");
  const cv::Size image(1000, 800);
  // One view: the quad is 150 x 80 px, its corners' mean at (195, 160).
  const ops::ViewParameters p = ops::viewParameters(grid(120, 120), board, image);
  const double b = std::sqrt(150.0 * 80.0);
  EXPECT_NEAR(p.x, (195 - b / 2) / (1000 - b), 1e-9);
  EXPECT_NEAR(p.y, (160 - b / 2) / (800 - b), 1e-9);
  EXPECT_NEAR(p.size, std::sqrt(150.0 * 80.0 / (1000.0 * 800.0)), 1e-9);
  EXPECT_NEAR(p.skew, 0, 1e-9);
  // A sheared grid has skew.
  std::vector<cv::Point2f> sheared = grid(120, 120);
  for (size_t k = 0; k < sheared.size(); ++k) sheared[k].x += 20.0f * static_cast<float>(k / 4);
  EXPECT_GT(ops::viewParameters(sheared, board, image).skew, 0.3);

  // Cells of 100 x 100 px: the corners fall in columns 1-2, rows 1-2.
  const ops::CaptureCoverage one = ops::captureCoverage({grid(120, 120)}, board, image);
  EXPECT_EQ(one.views, 1);
  ASSERT_EQ(one.coverage.cell_counts.size(), 80u);
  EXPECT_EQ(one.coverage.cell_counts[1 * 10 + 1], 4);
  EXPECT_EQ(one.coverage.cell_counts[1 * 10 + 2], 4);
  EXPECT_EQ(one.coverage.cell_counts[2 * 10 + 1], 2);
  EXPECT_EQ(one.coverage.cell_counts[2 * 10 + 2], 2);
  EXPECT_NEAR(one.coverage.cell_fraction, 4 / 80.0, 1e-12);

  // A second view in the opposite corner widens the ranges; a view with the wrong point count
  // (not detected) is skipped.
  const ops::CaptureCoverage two =
      ops::captureCoverage({grid(120, 120), grid(800, 650), {cv::Point2f(5, 5)}}, board, image);
  EXPECT_EQ(two.views, 2);
  EXPECT_NEAR(two.coverage.x.min, p.x, 1e-9);
  EXPECT_GT(two.coverage.x.max, 0.9);
  EXPECT_GT(two.coverage.y.range(), 0.75);
  EXPECT_NEAR(two.coverage.cell_fraction, 8 / 80.0, 1e-12);
  const ops::CaptureCoverage none = ops::captureCoverage({}, board, image);
  EXPECT_EQ(none.views, 0);
  EXPECT_EQ(none.coverage.cell_fraction, 0);

  // Novelty: the same view (or a 2 px shift) is not new, a view across the image is.
  const ops::ViewParameters shifted = ops::viewParameters(grid(122, 120), board, image);
  const ops::ViewParameters far = ops::viewParameters(grid(800, 650), board, image);
  EXPECT_LT(ops::parameterDistance(p, shifted), 0.01);
  EXPECT_FALSE(ops::isNewView(shifted, {p}));
  EXPECT_TRUE(ops::isNewView(far, {p}));
  EXPECT_FALSE(ops::isNewView(far, {p, far}));
  EXPECT_TRUE(ops::isNewView(p, {}));
  // A much bigger board at the same place is new by its size.
  EXPECT_TRUE(ops::isNewView(ops::viewParameters(grid(120, 120, 150, 120), board, image), {p}));

  // Stillness: the mean corner motion.
  std::vector<cv::Point2f> moved = grid(120, 120);
  moved[5].x += 0.3f;
  moved[7].y -= 0.9f;
  EXPECT_NEAR(ops::cornerMotion(grid(120, 120), moved), 1.2 / 12, 1e-6);
  EXPECT_NEAR(ops::cornerMotion(grid(120, 120), grid(120.6f, 119.2f)), 1.0, 1e-5);  // a 1 px shift
  EXPECT_TRUE(std::isinf(ops::cornerMotion({}, moved)));
  EXPECT_TRUE(std::isinf(ops::cornerMotion(grid(120, 120), {cv::Point2f(1, 1)})));
}

// A ChArUco view of part of the board fills the meter with its own corners (by their ids), and
// its parameters can be compared for novelty; a whole-board list without ids of the wrong size
// is still skipped.
TEST(CapturePlanning, PartialCharucoViewsFillTheCoverage) {
  const BoardSpec board = BoardSpec::parse("charuco:6x5:30:22:DICT_4X4_50");
  ASSERT_EQ(board.pointCount(), 20);  // 5 x 4 inner corners
  const cv::Size image(1000, 800);
  // Corners 0-2 and 5-7 (two rows of three), 60 px apart, near the top left.
  std::vector<cv::Point2f> pts;
  std::vector<int> ids;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      ids.push_back(r * 5 + c);
      pts.emplace_back(100.0f + 60 * c, 100.0f + 60 * r);
    }
  const ops::CaptureCoverage cov = ops::coverageOfViews(
      {ViewObservation{"partial", pts, ids}, ViewObservation{"bad", pts, {}}}, board, image);
  EXPECT_EQ(cov.views, 1);
  EXPECT_GT(cov.coverage.cell_fraction, 0);
  EXPECT_EQ(cov.coverage.cell_counts[1 * 10 + 1] + cov.coverage.cell_counts[1 * 10 + 2] +
                cov.coverage.cell_counts[2 * 10 + 1] + cov.coverage.cell_counts[2 * 10 + 2] +
                cov.coverage.cell_counts[0 * 10 + 1] + cov.coverage.cell_counts[1 * 10 + 0] +
                cov.coverage.cell_counts[0 * 10 + 0] + cov.coverage.cell_counts[2 * 10 + 0] +
                cov.coverage.cell_counts[0 * 10 + 2],
            6);
  const ops::ViewParameters p = ops::viewParameters(pts, board, image, ids);
  EXPECT_LT(p.x, 0.2);
  EXPECT_LT(p.y, 0.2);
  EXPECT_THROW(ops::viewParameters(pts, board, image), std::invalid_argument);
}

// A pinhole camera (no distortion) looking at the board on a generic 6-axis robot: the probe
// model recovers where the board is on the flange and how far the camera is, and every planned
// view keeps the whole board in the image, tilted, reachable.
TEST(CapturePlanning, ViewPlanLearnsTheBoardFromProbeMoves) {
  const BoardSpec board = BoardSpec::parse("chessboard:11x8:25");
  const cv::Size image(1280, 1024);
  const double f = 2200, cx = 645, cy = 510;
  const DhRobot robot = makeGeneric6AxisRobot();
  Eigen::VectorXd q0(6);
  q0 << 0.1, 0.3, 0.2, 0.0, 1.1, 0.2;
  const Pose T0 = robot.forward(q0);
  Pose T_flange_board = Pose::Identity();
  T_flange_board.translation() = Eigen::Vector3d(75, -87.5, 30);
  Eigen::Vector3d centre_board(125, 87.5, 0);
  // The camera 750 mm in front of the board's printed face, looking along board z.
  const Pose T_base_board0 = T0 * T_flange_board;
  Pose T_base_cam = T_base_board0;
  T_base_cam.translation() = T_base_board0 * centre_board - 750 * T_base_board0.linear().col(2);
  auto corners = [&](const Pose& T_base_flange) {
    std::vector<cv::Point2f> out;
    for (const cv::Point3f& p : board.objectPoints()) {
      const Eigen::Vector3d pc =
          T_base_cam.inverse() * T_base_flange * T_flange_board * Eigen::Vector3d(p.x, p.y, 0);
      out.emplace_back(static_cast<float>(f * pc.x() / pc.z() + cx),
                       static_cast<float>(f * pc.y() / pc.z() + cy));
    }
    return out;
  };
  const ops::ProbeMoves moves;
  std::vector<std::vector<cv::Point2f>> probes;
  for (const Pose& T : ops::probePoses(T0, moves)) probes.push_back(corners(T));
  const ops::BoardImageModel model =
      ops::fitBoardImageModel(board, image, T0, corners(T0), moves, probes);
  EXPECT_LT((model.centre_flange - T_flange_board * centre_board).norm(), 5.0)
      << model.centre_flange.transpose();
  EXPECT_NEAR(model.distance_mm, 750, 25);
  EXPECT_GT(model.view_dir.dot(T_base_board0.linear().col(2)), 0.999);

  ops::ViewPlanOptions options;
  options.views = 15;
  WorkspaceBox free_space;
  free_space.keep_out.declared = true;  // nothing around this robot
  const auto plan = ops::planCameraViews(model, robot, free_space, q0, options);
  ASSERT_GE(plan.size(), 13u);
  for (const ops::PlannedView& v : plan) {
    EXPECT_GE(v.tilt_deg, 15 - 1e-9);
    EXPECT_LE(v.tilt_deg, 40 + 1e-9);
    EXPECT_LT((robot.forward(v.joints).translation() - v.T_base_flange.translation()).norm(), 1e-3);
    for (const cv::Point2f& p : corners(v.T_base_flange)) {
      EXPECT_GT(p.x, 0);
      EXPECT_GT(p.y, 0);
      EXPECT_LT(p.x, image.width - 1);
      EXPECT_LT(p.y, image.height - 1);
    }
    // Tilted away from square-on by the planned angle (the twist is about the view axis).
    const Eigen::Vector3d z = (v.T_base_flange * T_flange_board).linear().col(2);
    const double tilt =
        std::acos(std::clamp(z.dot(T_base_board0.linear().col(2)), -1.0, 1.0)) * 180 / M_PI;
    EXPECT_NEAR(tilt, v.tilt_deg, 2.0);
  }
  // Without any keep-out declaration it does not plan at all.
  EXPECT_THROW(ops::planCameraViews(model, robot, WorkspaceBox{}, q0, options), std::runtime_error);
  // A keep-out slab 30 mm below the board's lowest point at the start: every view keeps the
  // board's printed area above it (plus the clearance), and some candidates are turned down.
  double lowest = 1e300;
  for (const Eigen::Vector3d& p : ops::boardPointsOnFlange(model))
    lowest = std::min(lowest, (T0 * p).z());
  WorkspaceBox table = free_space;
  table.keep_out.boxes.push_back(
      KeepOutBox::parse("table:-3000,-3000,-3000,3000,3000," + std::to_string(lowest - 30)));
  ops::ViewPlanRefusals refusals;
  const auto low = ops::planCameraViews(model, robot, table, q0, options, &refusals);
  EXPECT_GT(refusals.keep_out, 0);
  EXPECT_NE(refusals.last_keep_out.find("'table'"), std::string::npos) << refusals.last_keep_out;
  EXPECT_GE(low.size(), 8u) << "too few views left above the slab";
  for (const ops::PlannedView& v : low)
    for (const cv::Point3f& p : board.objectPoints())
      EXPECT_GT((v.T_base_flange * T_flange_board * Eigen::Vector3d(p.x, p.y, 0)).z(),
                lowest - 30 + table.keep_out.clearance_mm - 1e-6);
  // A probe that lost the board is reported, not planned around.
  probes[2].clear();
  EXPECT_THROW(ops::fitBoardImageModel(board, image, T0, corners(T0), moves, probes),
               std::runtime_error);
}

// The hand-eye pose plan on the paper rig: without an estimate only the three probe stations,
// with one (here the rig's own X and Y, as a good linear estimate would give) the whole plan,
// every pose reachable at its joints, the board in view, turned within the asked range.
TEST(CapturePlanning, HandEyePlanProbesFirstThenKeepsTheBoardInView) {
  const sim::Rig rig = sim::builtinPaperRig();
  const sim::VirtualCell cell(rig);
  const auto centre = cell.boardPresentationJoints(750);
  ASSERT_TRUE(centre.has_value());
  ops::HandEyePlanInput in;
  in.kinematics = &rig.robot.nominal;
  in.workspace.keep_out = sim::rigKeepOut(rig);  // the table and the prism
  in.centre_joints = *centre;
  in.T_base_centre = rig.robot.nominal.forward(*centre);
  in.camera = rig.camera.model;
  in.board = rig.board.spec;
  ops::HandEyePlanOptions o;
  o.poses = 12;
  const ops::HandEyePlan probes = ops::planHandEyePoses(in, o);
  EXPECT_EQ(probes.poses.size(), 3u);
  EXPECT_EQ(probes.deferred, 9);
  for (const auto& p : probes.poses) EXPECT_TRUE(p.probe);

  // The canonical eye-to-hand form: X = T_base_cam, Y = T_flange_board.
  in.estimate = ops::HandEyeEstimate{handeye::Setup::EyeToHand, rig.camera.T_base_cam,
                                     rig.robot.T_flange_board};
  const ops::HandEyePlan plan = ops::planHandEyePoses(in, o);
  ASSERT_GE(plan.poses.size(), 10u);
  EXPECT_EQ(plan.deferred, 0);
  for (const auto& p : plan.poses) {
    EXPECT_LT(
        (rig.robot.nominal.forward(p.joints).translation() - p.T_base_flange.translation()).norm(),
        1e-3);
    EXPECT_LE(p.angle_deg, o.max_rotation_deg + 1e-6);
    EXPECT_TRUE(ops::boardInView(rig.camera.model, rig.board.spec,
                                 ops::predictedCamBoard(*in.estimate, p.T_base_flange),
                                 o.margin_px - 1e-6, o.max_tilt_deg + 1e-6));
    EXPECT_FALSE(sim::rigCollision(rig, p.T_base_flange));
  }
  // Lower the centre until the board's lowest corner is 20 mm over the table: poses that tilt
  // it down are refused, and none that is kept reaches the table.
  ops::HandEyePlanInput low = in;
  double lowest = 1e300;
  for (const Eigen::Vector3d& c : sim::boardOutline(rig.board))
    lowest = std::min(lowest, (in.T_base_centre * rig.robot.T_flange_board * c).z());
  low.T_base_centre.translation().z() -= lowest - 20;
  const auto q_low = rig.robot.nominal.inverse(low.T_base_centre, *centre);
  ASSERT_TRUE(q_low.has_value());
  low.centre_joints = *q_low;
  const ops::HandEyePlan low_plan = ops::planHandEyePoses(low, o);
  EXPECT_GT(low_plan.keep_out, 0);
  for (const auto& p : low_plan.poses) {
    EXPECT_FALSE(sim::rigCollision(rig, p.T_base_flange));
    double z = 1e300;
    for (const Eigen::Vector3d& c : sim::boardOutline(rig.board))
      z = std::min(z, (p.T_base_flange * rig.robot.T_flange_board * c).z());
    EXPECT_GT(z, 0) << "a planned pose puts the board into the table";
  }
  in.workspace.keep_out = KeepOut{};
  EXPECT_THROW(ops::planHandEyePoses(in, o), std::runtime_error);
  ops::HandEyePlanOptions bad = o;
  bad.min_rotation_deg = 40;  // above the maximum
  EXPECT_THROW(ops::planHandEyePoses(in, bad), std::invalid_argument);
}

}  // namespace
}  // namespace stria
