// Calibration on synthetic observations of a known camera.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "core/camera/calibrate.h"

namespace stria {
namespace {

CameraModel trueCamera() {
  CameraModel m;
  m.width = 1280;
  m.height = 1024;
  m.fx = 1210;
  m.fy = 1195;
  m.cx = 652.5;
  m.cy = 498.0;
  m.dist = {-0.21, 0.09, 0.0007, -0.0004, 0};
  return m;
}

const BoardSpec kBoard = BoardSpec::parse("chessboard:11x8:30");

// Board poses spread over the image with tilts of up to ~35 degrees.
std::vector<Pose> boardPoses() {
  const double a = 0.6;  // rad
  struct P {
    double cx, cy, z, rx, ry, rz;
  };
  const std::vector<P> spec = {
      {0, 0, 800, 0.05, -0.05, 0.0},      {-220, -160, 900, 0.3, -0.4, 0.1},
      {220, -160, 900, 0.35, 0.4, -0.2},  {-220, 160, 900, -0.3, -0.35, 0.15},
      {220, 160, 900, -0.4, 0.3, -0.1},   {0, -170, 780, a, 0, 0.05},
      {0, 170, 780, -a, 0, -0.05},        {-200, 0, 800, 0, -a, 0.2},
      {200, 0, 800, 0, a, -0.2},          {0, 0, 1200, 0.2, 0.2, 1.5},
      {-150, 120, 650, 0.25, -0.25, 0.7}, {120, -90, 720, -0.25, 0.25, -0.7},
      {0, 0, 600, 0.4, 0.3, 0.3},         {-100, -100, 1000, -0.2, 0.5, 3.0},
      {120, 90, 1050, 0.5, -0.2, -2.5}};
  const Eigen::Vector3d centre(5 * 30, 3.5 * 30, 0);  // board centre in the board frame
  std::vector<Pose> poses;
  for (const P& p : spec) {
    Pose T = Pose::Identity();
    T.linear() = (Eigen::AngleAxisd(p.rz, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(p.ry, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(p.rx, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(p.cx, p.cy, p.z) - T.linear() * centre;
    poses.push_back(T);
  }
  return poses;
}

std::vector<ViewObservation> observe(const CameraModel& cam, const std::vector<Pose>& poses,
                                     double noise_px, unsigned seed = 42) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, noise_px);
  std::vector<ViewObservation> views;
  const auto object = kBoard.objectPoints();
  for (size_t i = 0; i < poses.size(); ++i) {
    ViewObservation v;
    v.name = "synthetic" + std::to_string(i);
    double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
    for (const auto& p : object) {
      const Eigen::Vector2d uv = cam.project(poses[i] * Eigen::Vector3d(p.x, p.y, p.z));
      umin = std::min(umin, uv.x());
      umax = std::max(umax, uv.x());
      vmin = std::min(vmin, uv.y());
      vmax = std::max(vmax, uv.y());
      v.image_points.emplace_back(static_cast<float>(uv.x() + n(rng)),
                                  static_cast<float>(uv.y() + n(rng)));
    }
    EXPECT_TRUE(umin > 10 && vmin > 10 && umax < cam.width - 11 && vmax < cam.height - 11)
        << v.name << " leaves the image: u " << umin << ".." << umax << ", v " << vmin << ".."
        << vmax;
    views.push_back(std::move(v));
  }
  return views;
}

const cv::Size kSize(1280, 1024);

TEST(CalibrateSynthetic, RecoversTheCamera) {
  const CameraModel truth = trueCamera();
  const auto poses = boardPoses();
  const auto views = observe(truth, poses, 0.1);
  const CameraCalibrationResult r = calibrateCamera(views, kBoard, kSize, CalibrationFlags{});
  // 0.1 px per coordinate: the 2D residual RMS is about sqrt(2) * 0.1.
  EXPECT_GT(r.rms_px, 0.12);
  EXPECT_LT(r.rms_px, 0.15);
  std::printf(
      "synthetic: fx %.3f (sd %.3f) fy %.3f (sd %.3f) cx %.3f (sd %.3f) cy %.3f (sd %.3f)\n",
      r.model.fx, r.std_fx, r.model.fy, r.std_fy, r.model.cx, r.std_cx, r.model.cy, r.std_cy);
  EXPECT_NEAR(r.model.fx, truth.fx, 3.0);
  EXPECT_NEAR(r.model.fy, truth.fy, 3.0);
  EXPECT_NEAR(r.model.cx, truth.cx, 3.0);
  EXPECT_NEAR(r.model.cy, truth.cy, 3.0);
  EXPECT_NEAR(r.model.dist.k1, truth.dist.k1, 0.005);
  EXPECT_NEAR(r.model.dist.k2, truth.dist.k2, 0.02);
  EXPECT_NEAR(r.model.dist.p1, truth.dist.p1, 2e-4);
  EXPECT_NEAR(r.model.dist.p2, truth.dist.p2, 2e-4);
  EXPECT_EQ(r.model.dist.k3, 0.0);  // use_k3 off
  EXPECT_EQ(r.std_dist[4], 0.0);
  // The reported uncertainties are plausible: positive, small, and consistent with the errors.
  for (double s : {r.std_fx, r.std_fy, r.std_cx, r.std_cy, r.std_dist[0], r.std_dist[1]}) {
    EXPECT_GT(s, 0);
  }
  EXPECT_LT(r.std_fx, 2.0);
  EXPECT_LT(std::abs(r.model.fx - truth.fx), 5 * r.std_fx);
  EXPECT_LT(std::abs(r.model.cx - truth.cx), 5 * r.std_cx);
  EXPECT_EQ(r.model.width, 1280);
  EXPECT_EQ(r.model.height, 1024);

  ASSERT_EQ(r.views.size(), poses.size());
  double sum_sq = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(r.views[i].name, views[i].name);
    EXPECT_LT(translationDistance(r.views[i].T_cam_board, poses[i]), 3.0) << i;
    EXPECT_LT(rotationDistance(r.views[i].T_cam_board, poses[i]), 0.005) << i;
    ASSERT_EQ(r.views[i].residuals_px.size(), 88u);
    double s = 0;
    for (const auto& e : r.views[i].residuals_px) s += e.dot(e);
    EXPECT_NEAR(std::sqrt(s / 88), r.views[i].rms_px, 1e-6);
    sum_sq += s;
  }
  EXPECT_NEAR(std::sqrt(sum_sq / (88.0 * poses.size())), r.rms_px, 1e-6);
  EXPECT_TRUE(findOutlierViews(r).empty());
  EXPECT_GT(r.coverage.cell_fraction, 0.6);
}

TEST(CalibrateSynthetic, FlagsFixWhatTheySay) {
  CameraModel truth = trueCamera();
  truth.fy = truth.fx;
  truth.dist.p1 = truth.dist.p2 = 0;
  truth.dist.k3 = 0.01;
  truth.cx = (1280 - 1) / 2.0;  // where CALIB_FIX_PRINCIPAL_POINT puts it
  truth.cy = (1024 - 1) / 2.0;
  const auto views = observe(truth, boardPoses(), 0.1);
  CalibrationFlags f;
  f.fix_aspect_ratio = true;
  f.zero_tangent = true;
  f.use_k3 = true;
  f.fix_principal_point = true;
  const CameraCalibrationResult r = calibrateCamera(views, kBoard, kSize, f);
  EXPECT_DOUBLE_EQ(r.model.fx, r.model.fy);
  EXPECT_EQ(r.model.dist.p1, 0.0);
  EXPECT_EQ(r.model.dist.p2, 0.0);
  EXPECT_EQ(r.std_dist[2], 0.0);
  EXPECT_EQ(r.std_dist[3], 0.0);
  EXPECT_DOUBLE_EQ(r.model.cx, (1280 - 1) / 2.0);
  EXPECT_DOUBLE_EQ(r.model.cy, (1024 - 1) / 2.0);
  EXPECT_EQ(r.std_cx, 0.0);
  EXPECT_GT(r.std_dist[4], 0.0);  // k3 estimated
  EXPECT_NE(r.model.dist.k3, 0.0);
  EXPECT_NEAR(r.model.fx, truth.fx, 2.0);
  EXPECT_NEAR(r.model.dist.k3, truth.dist.k3, 0.02);
  EXPECT_TRUE(r.flags.use_k3);
}

TEST(CalibrateSynthetic, PerturbedViewIsFlaggedAsOutlier) {
  auto views = observe(trueCamera(), boardPoses(), 0.1);
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0, 2.0f);
  for (auto& p : views[6].image_points) p += cv::Point2f(n(rng), n(rng));
  const CameraCalibrationResult r = calibrateCamera(views, kBoard, kSize, CalibrationFlags{});
  const std::vector<size_t> out = findOutlierViews(r);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], 6u);
  EXPECT_TRUE(findOutlierViews(r, 1000).empty());
  EXPECT_THROW(findOutlierViews(r, 0), std::invalid_argument);
}

TEST(CalibrateSynthetic, TooFewViewsIsAClearError) {
  const auto views = observe(trueCamera(), boardPoses(), 0.1);
  const std::vector<ViewObservation> two(views.begin(), views.begin() + 2);
  try {
    calibrateCamera(two, kBoard, kSize, CalibrationFlags{});
    FAIL() << "calibrated from 2 views";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 views"), std::string::npos) << e.what();
  }
  const std::vector<ViewObservation> three(views.begin(), views.begin() + 3);
  EXPECT_THROW(leaveOneOut(three, kBoard, kSize, CalibrationFlags{}), std::invalid_argument);
}

TEST(CalibrateSynthetic, WrongPointCountNamesTheView) {
  auto views = observe(trueCamera(), boardPoses(), 0.1);
  views[4].name = "left_07.png";
  views[4].image_points.pop_back();
  try {
    calibrateCamera(views, kBoard, kSize, CalibrationFlags{});
    FAIL() << "accepted a view with 87 points";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("left_07.png"), std::string::npos) << msg;
    EXPECT_NE(msg.find("view 4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("87"), std::string::npos) << msg;
  }
  views[4].image_points.clear();
  EXPECT_THROW(calibrateCamera(views, kBoard, kSize, CalibrationFlags{}), std::invalid_argument);
  EXPECT_THROW(calibrateCamera(observe(trueCamera(), boardPoses(), 0.1), kBoard, cv::Size(0, 0),
                               CalibrationFlags{}),
               std::invalid_argument);
}

TEST(CalibrateSynthetic, LeaveOneOutIsNearTheNoise) {
  const auto poses = boardPoses();
  const auto views = observe(trueCamera(), poses, 0.1);
  const CrossValidation cv = leaveOneOut(views, kBoard, kSize, CalibrationFlags{});
  ASSERT_EQ(cv.per_view_rms_px.size(), poses.size());
  EXPECT_GT(cv.mean_rms_px, 0.12);
  EXPECT_LT(cv.mean_rms_px, 0.2);
}

TEST(Coverage, FrontoParallelView) {
  // A 3x2 grid of points with 100 px spacing starting at (100, 200) in a 1000x800 image.
  const BoardSpec board = BoardSpec::parse("chessboard:3x2:10");
  ViewObservation v;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) v.image_points.emplace_back(100 + 100 * j, 200 + 100 * i);
  const Coverage c = computeCoverage({v}, board, cv::Size(1000, 800));
  const double area = 200 * 100, b = std::sqrt(area);
  EXPECT_NEAR(c.size.min, std::sqrt(area / (1000 * 800)), 1e-12);
  EXPECT_NEAR(c.x.min, (200 - b / 2) / (1000 - b), 1e-12);
  EXPECT_NEAR(c.y.min, (250 - b / 2) / (800 - b), 1e-12);
  EXPECT_NEAR(c.skew.max, 0, 1e-12);
  EXPECT_EQ(c.x.range(), 0);
  ASSERT_EQ(c.cell_counts.size(), 80u);
  int total = 0, filled = 0;
  for (int k : c.cell_counts) {
    total += k;
    filled += k > 0;
  }
  EXPECT_EQ(total, 6);
  EXPECT_EQ(filled, 6);
  EXPECT_DOUBLE_EQ(c.cell_fraction, 6.0 / 80);
  // (100, 200): column floor(100.5 / 100) = 1, row floor(200.5 / 100) = 2.
  EXPECT_EQ(c.cell_counts[2 * 10 + 1], 1);

  // A sheared view: the first-row edge horizontal, the last-column edge at 45 degrees.
  ViewObservation s;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) s.image_points.emplace_back(100 + 100 * j + 100 * i, 200 + 100 * i);
  const Coverage c2 = computeCoverage({v, s}, board, cv::Size(1000, 800));
  // ROS: skew = min(1, 2 * |pi/2 - angle|) with angle = 135 degrees at the end of the first row.
  EXPECT_NEAR(c2.skew.max, std::min(1.0, 2 * std::abs(M_PI / 2 - 3 * M_PI / 4)), 1e-9);
  EXPECT_NEAR(c2.skew.min, 0, 1e-12);
  EXPECT_GT(c2.x.range(), 0);
}

}  // namespace
}  // namespace stria
