// ChArUco on the virtual rig (issue 15, "Must show"): with a third of the views partly out of the
// image, the camera calibration is as accurate as the chessboard's on the same poses (fx, fy
// within 0.1 %, cx, cy within 0.5 px), compared with OpenCV's plain ChArUco pipeline
// (interpolateCornersCharuco + calibrateCameraCharuco) on the same images; and a hand-eye set
// whose views see only part of the board calibrates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "camera/charuco_views.h"
#include "core/camera/charuco.h"
#include "core/camera/detect.h"
#include "core/io/atomic_write.h"
#include "core/io/calibration_file.h"
#include "core/ops/calibrate_camera.h"
#include "core/ops/calibrate_handeye.h"
#include "core/ops/simulate.h"
#include "core/sim/capture.h"
#include "core/sim/capture_steps.h"
#include "core/sim/ground_truth.h"
#include "core/sim/renderer.h"
#include "core/sim/robot_sim.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"
#include "support/test_support.h"

namespace stria::ops {
namespace {

namespace fs = std::filesystem;
constexpr const char* kCharuco = "charuco:12x9:25:18.75:DICT_5X5_100";  // same corners as
constexpr const char* kChessboard = "chessboard:11x8:25";               // the paper rig's board

struct Errors {
  double fx_pct = 0, fy_pct = 0, cx_px = 0, cy_px = 0, rms_px = 0;
  size_t views = 0;
  double std_cx = 0, std_cy = 0;  // the calibration's own 1-sigma (0 when not known)
};

Errors errorsOf(const CameraModel& m, const CameraModel& truth, double rms, size_t views) {
  Errors e;
  e.fx_pct = (m.fx - truth.fx) / truth.fx * 100;
  e.fy_pct = (m.fy - truth.fy) / truth.fy * 100;
  e.cx_px = m.cx - truth.cx;
  e.cy_px = m.cy - truth.cy;
  e.rms_px = rms;
  e.views = views;
  return e;
}

Errors errorsOf(const CameraCalibrationResult& r, const CameraModel& truth, size_t views) {
  Errors e = errorsOf(r.model, truth, r.rms_px, views);
  e.std_cx = r.std_cx;
  e.std_cy = r.std_cy;
  return e;
}

void print(const char* what, const Errors& e) {
  std::printf(
      "%-44s %2zu views: fx %+.4f%% fy %+.4f%% cx %+.3f px cy %+.3f px rms %.4f px "
      "(1-sigma cx %.3f cy %.3f px)\n",
      what, e.views, e.fx_pct, e.fy_pct, e.cx_px, e.cy_px, e.rms_px, e.std_cx, e.std_cy);
}

void expectAccurate(const Errors& e, const char* what) {
  EXPECT_LE(std::abs(e.fx_pct), 0.1) << what;
  EXPECT_LE(std::abs(e.fy_pct), 0.1) << what;
  EXPECT_LE(std::abs(e.cx_px), 0.5) << what;
  EXPECT_LE(std::abs(e.cy_px), 0.5) << what;
}

// OpenCV's plain pipeline: markers (default parameters), interpolateCornersCharuco, and
// calibrateCameraCharuco with Stria's default model (k1 k2 p1 p2, k3 = 0).
Errors openCVCharuco(const std::vector<cv::Mat>& images, const BoardSpec& board,
                     const CameraModel& truth) {
  const auto cv_board = openCVCharucoBoard(board);
  std::vector<std::vector<cv::Point2f>> all_corners;
  std::vector<std::vector<int>> all_ids;
  for (const cv::Mat& image : images) {
    std::vector<std::vector<cv::Point2f>> markers;
    std::vector<int> marker_ids;
    cv::aruco::detectMarkers(image, cv_board->dictionary, markers, marker_ids);
    if (marker_ids.empty()) continue;
    std::vector<cv::Point2f> corners;
    std::vector<int> ids;
    cv::aruco::interpolateCornersCharuco(markers, marker_ids, image, cv_board, corners, ids);
    if (ids.size() < 6) continue;
    all_corners.push_back(corners);
    all_ids.push_back(ids);
  }
  cv::Mat K, D;
  const double rms =
      cv::aruco::calibrateCameraCharuco(all_corners, all_ids, cv_board, images[0].size(), K, D,
                                        cv::noArray(), cv::noArray(), cv::CALIB_FIX_K3);
  return errorsOf(CameraModel::fromOpenCV(K, D, images[0].size()), truth, rms, all_ids.size());
}

TEST(CharucoCalibration, PartialViewsCalibrateAsAccuratelyAsTheChessboard) {
  test::TempDir tmp("stria-charuco");
  sim::Rig rig = sim::builtinPaperRig();
  const CameraModel& truth = rig.camera.model;
  const double W = truth.width, H = truth.height;
  sim::BoardViewPlanOptions plan;
  plan.views = 21;
  plan.seed = 11;
  const std::vector<Pose> planned = sim::planBoardViews(rig, plan, {});
  // Every third view moved so that the board's centre images near a border: it leaves the image.
  const double borders[5][2] = {{0.04 * W, 0.5 * H},
                                {0.96 * W, 0.35 * H},
                                {0.5 * W, 0.05 * H},
                                {0.6 * W, 0.95 * H},
                                {0.06 * W, 0.08 * H}};
  std::vector<Pose> poses = planned;
  std::vector<bool> partial(poses.size(), false);
  for (size_t k = 2, b = 0; k < poses.size(); k += 3, ++b) {
    poses[k] = test::shiftBoardCentreTo(rig, planned[k], borders[b % 5][0], borders[b % 5][1]);
    partial[k] = true;
  }
  const sim::Renderer renderer(rig.camera);

  // ChArUco: every view, a third of them partial.
  rig.board.spec = BoardSpec::parse(kCharuco);
  CalibrateCameraOptions charuco;
  charuco.board = rig.board.spec;
  std::vector<cv::Mat> charuco_images;
  size_t partial_points = 0, partial_inside = 0;
  for (size_t k = 0; k < poses.size(); ++k) {
    sim::Scene scene;
    scene.surfaces.push_back(sim::boardSurface(rig.board, poses[k]));
    charuco_images.push_back(renderer.render(scene, 900 + k));
    const fs::path file = tmp / ("charuco_" + std::to_string(k) + ".png");
    writeImageAtomic(file, charuco_images.back());
    charuco.images.push_back(file);
    if (partial[k]) {
      const Detection d = detectBoard(charuco_images.back(), rig.board.spec);
      ASSERT_TRUE(d.found) << "view " << k;
      EXPECT_LT(d.points.size(), static_cast<size_t>(rig.board.spec.pointCount()) * 3 / 4);
      partial_points += d.points.size();
      partial_inside += test::pointsInImage(rig, poses[k], 0);
    }
  }
  std::printf("partial views: %zu corners found of %zu inside the image (board: %d)\n",
              partial_points, partial_inside, rig.board.spec.pointCount());
  const CalibrateCameraResult rc = calibrateCameraFromImages(charuco);
  const Errors stria_charuco = errorsOf(rc.calibration, truth, rc.used_files.size());
  const Errors opencv_charuco = openCVCharuco(charuco_images, rig.board.spec, truth);

  // The chessboard with the same corners: at the planned (whole-board) poses, and only at the
  // poses the ChArUco views share with it (it cannot be found when it leaves the image).
  rig.board.spec = BoardSpec::parse(kChessboard);
  std::vector<ViewObservation> all, same;
  for (size_t k = 0; k < planned.size(); ++k) {
    sim::Scene scene;
    scene.surfaces.push_back(sim::boardSurface(rig.board, planned[k]));
    const Detection d = detectBoard(renderer.render(scene, 900 + k), rig.board.spec);
    ASSERT_TRUE(d.found) << "chessboard view " << k;
    all.push_back({"view" + std::to_string(k), d.points});
    if (!partial[k]) same.push_back(all.back());
  }
  const cv::Size size(truth.width, truth.height);
  const CameraCalibrationResult r_all = calibrateCamera(all, rig.board.spec, size, {});
  const CameraCalibrationResult r_same = calibrateCamera(same, rig.board.spec, size, {});
  const Errors chess_all = errorsOf(r_all, truth, all.size());
  const Errors chess_same = errorsOf(r_same, truth, same.size());

  print("Stria ChArUco (7 of 21 views partial)", stria_charuco);
  print("OpenCV calibrateCameraCharuco, same images", opencv_charuco);
  print("chessboard, the 14 poses it can see", chess_same);
  print("chessboard, 21 planned whole-board poses", chess_all);
  RecordProperty("charuco_fx_pct", std::to_string(stria_charuco.fx_pct));
  RecordProperty("charuco_cx_px", std::to_string(stria_charuco.cx_px));
  RecordProperty("opencv_charuco_fx_pct", std::to_string(opencv_charuco.fx_pct));
  EXPECT_EQ(stria_charuco.views, poses.size());
  // The targets. The paper rig's long lens leaves the principal point the weak part
  // (1 sigma ~0.5 px here for both boards), so cx, cy within 0.5 px is what this view set
  // reaches, not a margin; the chessboard figures are printed for comparison.
  expectAccurate(stria_charuco, "Stria ChArUco");
  EXPECT_LT(stria_charuco.rms_px, 0.2);
}

// A hand-eye session (eye-to-hand, the paper rig's board mount) with a ChArUco board: 8 poses
// from the simulator, and 4 more where the board leaves the image; calibrated with the camera's
// true intrinsics, so only the hand-eye step is under test.
TEST(CharucoCalibration, HandEyeWithPartialViewsCalibrates) {
  test::TempDir tmp("stria-charuco-he");
  SimulateOptions s;
  s.rig = sim::builtinPaperRig();
  s.rig.board.spec = BoardSpec::parse(kCharuco);
  s.out_dir = tmp.path() / "session";
  s.seed = 5;
  s.camera_views = 0;
  s.galvo_poses = 0;
  s.scan_steps = 0;
  s.handeye_poses = 8;
  simulate(s);
  const sim::Rig& rig = s.rig;
  const sim::GroundTruth truth = sim::readGroundTruth(s.out_dir / "ground_truth.yaml");
  ASSERT_EQ(truth.handeye_views.size(), 8u);

  // Four more poses, each one of the simulator's moved so the board runs out of the image.
  const sim::Renderer renderer(rig.camera);
  sim::RobotSim robot(rig.robot, 4242);
  sim::GroundTruth extra_truth = truth;
  sim::CaptureContext ctx{rig, renderer, robot, extra_truth, s.out_dir, s.seed, true};
  const double W = rig.camera.model.width, H = rig.camera.model.height;
  const double borders[8][2] = {{0.05 * W, 0.45 * H}, {0.95 * W, 0.55 * H}, {0.5 * W, 0.06 * H},
                                {0.45 * W, 0.94 * H}, {0.08 * W, 0.1 * H},  {0.92 * W, 0.9 * H},
                                {0.9 * W, 0.12 * H},  {0.1 * W, 0.88 * H}};
  int added = 0;
  for (size_t k = 0, next_border = 0; k < truth.handeye_views.size() && added < 4; ++k) {
    // The first border (in turn) where the robot can hold this view's board.
    std::optional<Pose> T;
    for (int tries = 0; tries < 8 && !T; ++tries, ++next_border) {
      const auto& b = borders[next_border % 8];
      const Pose candidate =
          test::shiftBoardCentreTo(rig, truth.handeye_views[k].T_cam_board, b[0], b[1]);
      if (sim::capture_steps::boardPlaceable(ctx, candidate)) T = candidate;
    }
    if (!T) continue;
    const int index = 8 + added;
    const std::string name = std::string(index < 10 ? "pose_00" : "pose_0") + std::to_string(index);
    const auto [state, T_cam_board] = sim::capture_steps::holdBoard(ctx, *T, name);
    const cv::Mat image =
        renderer.render(sim::capture_steps::sceneWithBoard(rig, T_cam_board), 777 + k);
    writeImageAtomic(s.out_dir / "handeye" / (name + ".png"), image);
    sim::capture_steps::writeFlangePose(ctx, state, s.out_dir / "handeye" / (name + ".yaml"));
    const Detection d = detectBoard(image, rig.board.spec);
    ASSERT_TRUE(d.found) << name;
    EXPECT_LT(test::pointsInImage(rig, T_cam_board, 0),
              static_cast<size_t>(rig.board.spec.pointCount()));
    std::printf("%s: %zu of %d corners\n", name.c_str(), d.points.size(),
                rig.board.spec.pointCount());
    ++added;
  }
  ASSERT_EQ(added, 4);
  RigCalibration c;
  CameraSection cam;
  cam.model = rig.camera.model;
  c.camera = cam;
  writeCalibration(tmp.path() / "camera.yaml", c);

  CalibrateHandEyeOptions o;
  o.session = s.out_dir;
  o.calib = tmp.path() / "camera.yaml";
  o.out = tmp.path() / "he.yaml";
  const CalibrateHandEyeResult r = calibrateHandEye(o);
  const double dx = translationDistance(r.chosen.X, truth.T_base_cam);
  const double dy = translationDistance(r.chosen.Y, truth.T_flange_board);
  const double rx = rotationDistance(r.chosen.X, truth.T_base_cam) * 180 / M_PI;
  std::printf(
      "hand-eye, %d poses (%d partial): X %.3f mm %.4f deg, Y %.3f mm from the truth, "
      "reprojection %.4f px, skipped %zu\n",
      r.poses_used, added, dx, rx, dy, r.rms_reproj_px, r.skipped_views.size());
  for (const auto& v : r.skipped_views) std::printf("  skipped %s\n", v.c_str());
  EXPECT_EQ(r.poses_used, 8 + added);
  EXPECT_TRUE(r.skipped_views.empty());
  // As the chessboard session of tests/ops/handeye_ops_test.cpp.
  EXPECT_LT(dx, 1.0);
  EXPECT_LT(rx, 0.1);
  EXPECT_LT(dy, 0.5);
  EXPECT_LT(r.rms_reproj_px, 0.5);
}

}  // namespace
}  // namespace stria::ops
