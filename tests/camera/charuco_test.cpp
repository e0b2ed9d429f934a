// ChArUco boards: the spec, OpenCV's layout, and detection on renders of the virtual rig (full
// views, views where the board leaves the image, a board partly covered) against the projected
// truth; the board frame a pose gives is the one the renderer used.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/aruco.hpp>
#include <stdexcept>
#include <string>

#include "camera/charuco_views.h"
#include "core/camera/board_pose.h"
#include "core/camera/charuco.h"
#include "core/camera/detect.h"
#include "core/geometry/rotation.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace stria {
namespace {

constexpr const char* kPaperCharuco = "charuco:12x9:25:18.75:DICT_5X5_100";

TEST(CharucoSpec, ParsesAndRoundTrips) {
  const BoardSpec b = BoardSpec::parse("charuco:12x9:60:45:DICT_5X5_100");
  EXPECT_EQ(b.type, BoardType::Charuco);
  EXPECT_EQ(b.cols, 12);
  EXPECT_EQ(b.rows, 9);
  EXPECT_DOUBLE_EQ(b.spacing_mm, 60);
  EXPECT_DOUBLE_EQ(b.marker_mm, 45);
  EXPECT_EQ(b.dictionary, "DICT_5X5_100");
  EXPECT_EQ(b.pointCols(), 11);
  EXPECT_EQ(b.pointRows(), 8);
  EXPECT_EQ(b.pointCount(), 88);
  EXPECT_EQ(b.patternSize(), cv::Size(11, 8));
  EXPECT_EQ(b.toString(), "charuco:12x9:60:45:DICT_5X5_100");
  // Case-insensitive type, 'X' and dictionary; the canonical name is kept.
  EXPECT_EQ(BoardSpec::parse("ChArUco:12X9:60:45:dict_5x5_100"), b);
  for (const char* s :
       {"charuco:5x7:30.5:22.25:DICT_4X4_50", "charuco:3x4:10:7:DICT_APRILTAG_36h11",
        "charuco:6x5:0.1:0.07:DICT_ARUCO_ORIGINAL"})
    EXPECT_EQ(BoardSpec::parse(s).toString(), s);
  EXPECT_NE(BoardSpec::parse("charuco:12x9:60:45:DICT_5X5_100"),
            BoardSpec::parse("charuco:12x9:60:40:DICT_5X5_100"));
  EXPECT_NE(BoardSpec::parse("charuco:12x9:60:45:DICT_5X5_100"),
            BoardSpec::parse("charuco:12x9:60:45:DICT_6X6_100"));
}

TEST(CharucoSpec, BadSpecsSayWhatIsWrong) {
  const std::pair<const char*, const char*> cases[] = {
      {"charuco:12x9:60:45:DICT_9X9_1", "unknown ArUco dictionary \"DICT_9X9_1\""},
      {"charuco:12x9:60:60:DICT_5X5_100", "smaller than the square"},
      {"charuco:12x9:60:70:DICT_5X5_100", "smaller than the square"},
      {"charuco:12x9:60:0:DICT_5X5_100", "marker size \"0\""},
      {"charuco:12x9:60:45", "five ':'-separated fields"},
      {"charuco:12x9:60", "five ':'-separated fields"},
      {"charuco:12x9:abc:45:DICT_5X5_100", "square size \"abc\""},
      {"charuco:2x9:60:45:DICT_5X5_100", "too small"},
      {"charuco:3x3:60:45:DICT_5X5_100", "too small"},
      {"charuco:12x9:60:45:DICT_4X4_50", "need 54 markers but DICT_4X4_50 has 50"},
      {"chessboard:9x6:25:20:DICT_5X5_100", "three ':'-separated fields"},
  };
  for (const auto& [spec, why] : cases) {
    try {
      BoardSpec::parse(spec);
      ADD_FAILURE() << "accepted \"" << spec << "\"";
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(std::string("\"") + spec + "\""), std::string::npos) << msg;
      EXPECT_NE(msg.find(why), std::string::npos) << msg;
      EXPECT_NE(msg.find("charuco:COLSxROWS:SQUARE_MM:MARKER_MM:DICT"), std::string::npos) << msg;
    }
  }
}

TEST(CharucoSpec, DictionaryTableMatchesOpenCV) {
  for (const auto& d : charucoDictionaries()) {
    const auto dict = cv::aruco::getPredefinedDictionary(d.opencv_id);
    EXPECT_EQ(dict->bytesList.rows, d.markers) << d.name;
    EXPECT_EQ(findCharucoDictionary(d.name), &d);
  }
}

TEST(CharucoSpec, ObjectPointsAreOpenCVsCornerIdsOneSquareOn) {
  const BoardSpec b = BoardSpec::parse("charuco:7x5:30:22:DICT_4X4_50");
  const auto pts = b.objectPoints();
  const auto cv_board = openCVCharucoBoard(b);
  ASSERT_EQ(pts.size(), cv_board->chessboardCorners.size());
  for (size_t k = 0; k < pts.size(); ++k) {
    EXPECT_FLOAT_EQ(pts[k].x, cv_board->chessboardCorners[k].x - 30) << k;
    EXPECT_FLOAT_EQ(pts[k].y, cv_board->chessboardCorners[k].y - 30) << k;
    EXPECT_FLOAT_EQ(pts[k].z, 0) << k;
  }
  EXPECT_EQ(pts[0], cv::Point3f(0, 0, 0));
  EXPECT_EQ(pts[6 * 4 - 1], cv::Point3f(150, 90, 0));
  // The outer squares.
  const auto q = b.patternCorners();
  EXPECT_EQ(q[0], cv::Point2d(-30, -30));
  EXPECT_EQ(q[2], cv::Point2d(180, 120));
  // The markers sit in the white squares, id 0 in square (1, 0): x in [30, 60] - 30 + margins.
  EXPECT_FLOAT_EQ(cv_board->objPoints[0][0].x - 30, 4);
  EXPECT_FLOAT_EQ(cv_board->objPoints[0][0].y - 30, -26);
}

struct RenderedView {
  cv::Mat image;
  Pose T_cam_board;
};

sim::Rig charucoRig() {
  sim::Rig rig = sim::builtinPaperRig();
  rig.board.spec = BoardSpec::parse(kPaperCharuco);
  return rig;
}

std::vector<Pose> plannedPoses(const sim::Rig& rig, int views, uint64_t seed) {
  sim::BoardViewPlanOptions plan;
  plan.views = views;
  plan.seed = seed;
  return sim::planBoardViews(rig, plan, {});
}

TEST(CharucoRender, RendersWhatOpenCVDetectsWithTheRightIds) {
  const sim::Rig rig = charucoRig();
  const sim::Renderer renderer(rig.camera);
  const Pose T = plannedPoses(rig, 1, 5)[0];
  sim::Scene scene;
  scene.surfaces.push_back(sim::boardSurface(rig.board, T));
  const cv::Mat image = renderer.render(scene, 7);
  // OpenCV's own marker detector (default parameters: corners from its polygon fit, to about
  // a pixel) identifies every marker at the place the board puts it.
  const auto cv_board = openCVCharucoBoard(rig.board.spec);
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(image, cv_board->dictionary, corners, ids);
  EXPECT_EQ(ids.size(), cv_board->ids.size());
  const double s = rig.board.spec.spacing_mm;
  for (size_t m = 0; m < ids.size(); ++m) {
    ASSERT_GE(ids[m], 0);
    ASSERT_LT(ids[m], static_cast<int>(cv_board->objPoints.size()));
    for (int c = 0; c < 4; ++c) {
      const cv::Point3f& o =
          cv_board->objPoints[static_cast<size_t>(ids[m])][static_cast<size_t>(c)];
      const Eigen::Vector2d uv = rig.camera.model.project(T * Eigen::Vector3d(o.x - s, o.y - s, 0));
      EXPECT_NEAR(corners[m][static_cast<size_t>(c)].x, uv.x(), 2.0) << "marker " << ids[m];
      EXPECT_NEAR(corners[m][static_cast<size_t>(c)].y, uv.y(), 2.0) << "marker " << ids[m];
    }
  }
}

TEST(CharucoDetect, FullViewsMatchTheProjectedTruthAndGiveTheRenderedPose) {
  const sim::Rig rig = charucoRig();
  const sim::Renderer renderer(rig.camera);
  const auto poses = plannedPoses(rig, 6, 21);
  double sum_plain = 0, sum_subpix = 0;
  size_t n = 0;
  for (size_t k = 0; k < poses.size(); ++k) {
    sim::Scene scene;
    scene.surfaces.push_back(sim::boardSurface(rig.board, poses[k]));
    const cv::Mat image = renderer.render(scene, 40 + k);
    const Detection d = detectBoard(image, rig.board.spec);
    ASSERT_TRUE(d.found) << "view " << k;
    EXPECT_EQ(d.method, "charuco");
    EXPECT_TRUE(d.orientation_unique);
    EXPECT_EQ(d.points.size(), static_cast<size_t>(rig.board.spec.pointCount())) << "view " << k;
    for (size_t i = 1; i < d.ids.size(); ++i) EXPECT_LT(d.ids[i - 1], d.ids[i]);
    const test::TruthErrors e = test::errorsAgainstTruth(rig, poses[k], d);
    CharucoDetectOptions plain;
    plain.subpix = false;
    const Detection dp = detectCharuco(toGray8(image), rig.board.spec, plain);
    ASSERT_TRUE(dp.found);
    const test::TruthErrors ep = test::errorsAgainstTruth(rig, poses[k], dp);
    std::printf(
        "view %zu: %zu corners, rms %.4f px (max %.4f); OpenCV's refinement alone %.4f px\n", k,
        e.points, e.rms_px, e.max_px, ep.rms_px);
    sum_subpix += e.rms_px * e.rms_px * e.points;
    sum_plain += ep.rms_px * ep.rms_px * ep.points;
    n += e.points;
    EXPECT_LT(e.max_px, 0.3) << "view " << k;
    // The frame: the pose from the detection is the rendered one (z away from the camera).
    const BoardPose pose = estimateBoardPose(rig.camera.model, rig.board.spec, d);
    const Pose err = poses[k].inverse() * pose.T_cam_board;
    EXPECT_LT(err.translation().norm(), 1.0) << "view " << k;
    EXPECT_LT(Eigen::AngleAxisd(err.linear()).angle() * 180 / M_PI, 0.1) << "view " << k;
    EXPECT_GT((pose.T_cam_board.linear().col(2)).dot(pose.T_cam_board.translation()), 0);
  }
  const double rms = std::sqrt(sum_subpix / n), rms_plain = std::sqrt(sum_plain / n);
  std::printf("all views: corner rms %.4f px with the tight refinement, %.4f px OpenCV's alone\n",
              rms, rms_plain);
  RecordProperty("corner_rms_px", std::to_string(rms));
  RecordProperty("opencv_corner_rms_px", std::to_string(rms_plain));
  EXPECT_LT(rms, 0.08);
  EXPECT_LE(rms, rms_plain + 1e-3);
}

TEST(CharucoDetect, BoardLeavingTheImageGivesTheCornersInside) {
  const sim::Rig rig = charucoRig();
  const sim::Renderer renderer(rig.camera);
  const auto poses = plannedPoses(rig, 4, 33);
  const double W = rig.camera.model.width, H = rig.camera.model.height;
  const double targets[4][2] = {
      {0.02 * W, 0.5 * H}, {0.98 * W, 0.4 * H}, {0.5 * W, 0.03 * H}, {0.9 * W, 0.95 * H}};
  for (size_t k = 0; k < poses.size(); ++k) {
    const Pose T = test::shiftBoardCentreTo(rig, poses[k], targets[k][0], targets[k][1]);
    const size_t inside = test::pointsInImage(rig, T, 0);
    ASSERT_LT(inside, static_cast<size_t>(rig.board.spec.pointCount()));
    sim::Scene scene;
    scene.surfaces.push_back(sim::boardSurface(rig.board, T));
    const cv::Mat image = renderer.render(scene, 60 + k);
    const Detection d = detectBoard(image, rig.board.spec);
    ASSERT_TRUE(d.found) << "view " << k;
    const test::TruthErrors e = test::errorsAgainstTruth(rig, T, d);
    std::printf(
        "partial view %zu: %zu of %zu corners inside the image, %zu found, rms %.4f px "
        "(max %.4f)\n",
        k, inside, static_cast<size_t>(rig.board.spec.pointCount()), e.points, e.rms_px, e.max_px);
    EXPECT_GE(e.points, inside * 7 / 10) << "view " << k;
    EXPECT_LE(e.points, inside);
    EXPECT_LT(e.max_px, 0.3) << "view " << k;
    const BoardPose pose = estimateBoardPose(rig.camera.model, rig.board.spec, d);
    const Pose err = T.inverse() * pose.T_cam_board;
    EXPECT_LT(err.translation().norm(), 2.0) << "view " << k;
  }
}

TEST(CharucoDetect, PartlyCoveredBoardGivesOnlyTheVisibleCorners) {
  const sim::Rig rig = charucoRig();
  const sim::Renderer renderer(rig.camera);
  const Pose T = plannedPoses(rig, 1, 44)[0];
  // A grey plate 40 mm in front of the board over its left ~40 %, like a tool in the way.
  const BoardSpec& b = rig.board.spec;
  const double s = b.spacing_mm;
  sim::Surface cover;
  Pose T_board_cover = Pose::Identity();
  T_board_cover.translation() = Eigen::Vector3d(0, 0, -40);
  cover.T_cam_surface = T * T_board_cover;
  cover.albedo = 0.4;
  const double x_edge = 0.4 * b.cols * s - s;
  cover.polygon = {{-3 * s, -3 * s}, {x_edge, -3 * s}, {x_edge, b.rows * s}, {-3 * s, b.rows * s}};
  sim::Scene scene;
  scene.surfaces.push_back(sim::boardSurface(rig.board, T));
  scene.surfaces.push_back(cover);
  const cv::Mat image = renderer.render(scene, 77);
  const Detection d = detectBoard(image, b);
  ASSERT_TRUE(d.found);
  const test::TruthErrors e = test::errorsAgainstTruth(rig, T, d);
  std::printf("covered board: %zu of %d corners found, rms %.4f px (max %.4f)\n", e.points,
              b.pointCount(), e.rms_px, e.max_px);
  EXPECT_LT(e.points, static_cast<size_t>(b.pointCount()) * 3 / 4);
  EXPECT_GT(e.points, static_cast<size_t>(b.pointCount()) / 3);
  EXPECT_LT(e.max_px, 0.3);
  // No corner under the cover: seen from the camera, every found corner is clear of it.
  const auto object = detectedObjectPoints(b, d);
  for (const auto& p : object) {
    const Eigen::Vector3d ray = (T * Eigen::Vector3d(p.x, p.y, 0)).normalized();
    const Pose T_cover_cam = cover.T_cam_surface.inverse();
    const Eigen::Vector3d o = T_cover_cam.translation(), dir = T_cover_cam.linear() * ray;
    const double t = -o.z() / dir.z();
    const Eigen::Vector3d hit = o + t * dir;
    EXPECT_GT(hit.x(), x_edge) << "corner at board (" << p.x << ", " << p.y << ") is covered";
  }
}

TEST(CharucoDetect, NoBoardOrTooFewCornersIsNotFound) {
  const sim::Rig rig = charucoRig();
  const cv::Mat blank(rig.camera.model.height, rig.camera.model.width, CV_8U, cv::Scalar(128));
  const Detection d = detectBoard(blank, rig.board.spec);
  EXPECT_FALSE(d.found);
  EXPECT_TRUE(d.points.empty());
  EXPECT_TRUE(d.ids.empty());
  // A board almost entirely out of the image: a corner or two is not a pose.
  const sim::Renderer renderer(rig.camera);
  const Pose T = test::shiftBoardCentreTo(rig, plannedPoses(rig, 1, 5)[0], -250, -180);
  sim::Scene scene;
  scene.surfaces.push_back(sim::boardSurface(rig.board, T));
  const size_t inside = test::pointsInImage(rig, T, 0);
  const Detection far = detectBoard(renderer.render(scene, 3), rig.board.spec);
  std::printf("%zu corners inside the image: found %d with %zu\n", inside, far.found,
              far.points.size());
  if (inside < static_cast<size_t>(kCharucoMinCorners)) {
    EXPECT_FALSE(far.found);
  }
}

}  // namespace
}  // namespace stria
