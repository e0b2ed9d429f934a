// The operations on data (solveHandEye, solveGalvo, locateInCloud) give what their file adapters
// (calibrate handeye / galvo, locate) give, from data in memory, and the method table drives
// both.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/handeye/methods.h"
#include "core/io/calibration_file.h"
#include "core/io/laser_capture.h"
#include "core/io/session.h"
#include "core/ops/calibrate_galvo.h"
#include "core/ops/calibrate_handeye.h"
#include "core/ops/locate.h"
#include "core/ops/simulate.h"
#include "core/scan/cloud_io.h"
#include "support/expect_throw.h"
#include "support/test_support.h"
#include "support/true_camera.h"

namespace stria::ops {
namespace {
namespace fs = std::filesystem;

class OpsOnData : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new test::TempDir("stria-ops-data");
    SimulateOptions s;
    s.rig = sim::builtinPaperRig();
    s.out_dir = tmp_->path() / "session";
    s.seed = 11;
    s.camera_views = 0;
    s.galvo_poses = 4;
    s.galvo_voltages = 5;
    s.handeye_poses = 8;
    s.scan_steps = 0;
    simulate(s);
    camera_ = new CameraModel(s.rig.camera.model);
    test::writeTrueCameraCalibration(tmp_->path() / "camera.yaml", *camera_);
  }
  static void TearDownTestSuite() {
    delete tmp_;
    delete camera_;
  }
  static fs::path dir() { return tmp_->path(); }
  static test::TempDir* tmp_;
  static CameraModel* camera_;
};
test::TempDir* OpsOnData::tmp_ = nullptr;
CameraModel* OpsOnData::camera_ = nullptr;

TEST_F(OpsOnData, HandEyeInMemoryEqualsTheFileAdapter) {
  CalibrateHandEyeOptions o;
  o.session = dir() / "session";
  o.calib = dir() / "camera.yaml";
  o.out = dir() / "he.yaml";
  o.method = "linear";
  const CalibrateHandEyeResult from_files = calibrateHandEye(o);

  const HandEyeData data = readHandEyeSession(dir() / "session", *camera_);
  EXPECT_EQ(data.pairs.size(), 8u);
  EXPECT_EQ(data.observations.size(), 8u);
  HandEyeParams params;
  params.method = handeye::Method::Linear;
  const CalibrateHandEyeResult in_memory = solveHandEye(data, params);
  EXPECT_EQ(in_memory.method, "linear");
  EXPECT_TRUE(in_memory.chosen.X.isApprox(from_files.chosen.X, 1e-12));
  EXPECT_TRUE(in_memory.chosen.Y.isApprox(from_files.chosen.Y, 1e-12));
  // Every method of the table is reported, in the table's order.
  ASSERT_EQ(in_memory.methods.size(), handeye::methods().size());
  for (size_t k = 0; k < in_memory.methods.size(); ++k)
    EXPECT_EQ(in_memory.methods[k].method, handeye::methods()[k].name);
  // What is saved is the section of the result, on either route.
  const RigCalibration saved = readCalibration(o.out);
  ASSERT_TRUE(saved.handeye);
  EXPECT_EQ(saved.handeye->method, in_memory.section.method);
  EXPECT_TRUE(saved.handeye->X.isApprox(in_memory.section.X, 1e-12));
  const RigCalibration merged = withHandEyeResult(readCalibration(o.calib), in_memory);
  ASSERT_TRUE(merged.camera && merged.handeye);
  EXPECT_EQ(merged.handeye->method, "linear");
}

TEST_F(OpsOnData, HandEyeMethodNamesComeFromOneTable) {
  EXPECT_EQ(tableNames(handeye::methods()), "linear|shah|li|refined");
  EXPECT_EQ(handeye::parseMethod(" Refined "), handeye::Method::Refined);
  test::expectThrowWith<std::invalid_argument>([] { handeye::parseMethod("tsai"); },
                                               "--method must be linear, shah, li or refined");
  CalibrateHandEyeOptions o;
  o.pairs_file = dir() / "session" / "handeye" / "pairs.yaml";
  o.out = dir() / "x.yaml";
  o.method = "tsai";
  test::expectThrowWith<std::invalid_argument>([&] { o.check(); },
                                               "calibrate handeye: --method must be linear");
}

TEST_F(OpsOnData, GalvoFromImagesInMemoryEqualsTheFileAdapter) {
  CalibrateGalvoOptions o;
  o.calib = dir() / "camera.yaml";
  o.session = dir() / "session";
  o.out = dir() / "galvo.yaml";
  const CalibrateGalvoResult from_files = calibrateGalvoFromSession(o);

  // The same images, decoded into memory first: the operation never sees a path.
  std::vector<GalvoPoseImages> poses = readGalvoSession(dir() / "session");
  ASSERT_EQ(poses.size(), 4u);
  for (auto& p : poses) {
    auto off = std::make_shared<cv::Mat>(p.laser_off());
    auto on = std::make_shared<std::vector<cv::Mat>>();
    for (size_t i = 0; i < p.voltages.size(); ++i) on->push_back(p.laser_image(i));
    p.laser_off = [off] { return *off; };
    p.laser_image = [on](size_t i) { return on->at(i); };
  }
  const CalibrateGalvoResult in_memory =
      solveGalvo(poses, *camera_, sessionBoard(dir() / "session"), o);
  EXPECT_EQ(in_memory.poses_used, from_files.poses_used);
  EXPECT_EQ(in_memory.board_poses.size(), static_cast<size_t>(in_memory.poses_used));
  ASSERT_EQ(in_memory.calibration.planes.size(), from_files.calibration.planes.size());
  EXPECT_DOUBLE_EQ(in_memory.calibration.rms_mm, from_files.calibration.rms_mm);
  const RigCalibration saved = readCalibration(o.out);
  ASSERT_TRUE(saved.galvo);
  EXPECT_EQ(saved.galvo->voltages, in_memory.section.voltages);

  // An unreadable image is named by the label its source gives.
  poses[1].laser_image = [](size_t) -> cv::Mat {
    throw std::runtime_error("'camera frame 7' lost");
  };
  test::expectThrowWith<std::runtime_error>(
      [&] { solveGalvo(poses, *camera_, sessionBoard(dir() / "session"), o); }, "camera frame 7");
}

// A flat patch at z = 500 mm in front of the camera.
OrganizedCloud flatPatch(const std::string& frame = "cam") {
  OrganizedCloud c(40, 30, frame);
  for (int r = 0; r < c.height; ++r)
    for (int k = 0; k < c.width; ++k)
      c.xyz[c.index(r, k)] = Eigen::Vector3f(k - 20.f, r - 15.f, 500.f);
  return c;
}

TEST(LocateOnData, PointTargetInMemoryEqualsTheFileAdapter) {
  test::TempDir tmp("stria-locate-data");
  const OrganizedCloud cloud = flatPatch();
  writeCloud(tmp / "patch.ply", cloud);
  LocateOptions o;
  o.cloud = tmp / "patch.ply";
  o.target = "point";
  o.point = Eigen::Vector3d(1, 2, 500);
  const LocateResult from_file = locateTarget(o);

  LocateParams p;
  p.target = LocateTargetKind::Point;
  p.point = o.point;
  const LocateResult in_memory = locateInCloud(cloud, std::nullopt, p);
  EXPECT_EQ(in_memory.target, "point");
  EXPECT_TRUE(in_memory.T_cam_target.isApprox(from_file.T_cam_target, 1e-6));
  EXPECT_LT((in_memory.T_cam_target.translation() - Eigen::Vector3d(1, 2, 500)).norm(), 1e-3);
  // The normal faces the camera.
  EXPECT_LT(in_memory.T_cam_target.linear().col(2).z(), 0);
  EXPECT_FALSE(in_memory.T_base_target);

  // With the camera's pose in base, the target is known there too.
  Pose T_base_cam = Pose::Identity();
  T_base_cam.translation() = Eigen::Vector3d(100, 0, 900);
  const LocateResult in_base = locateInCloud(cloud, T_base_cam, p);
  ASSERT_TRUE(in_base.T_base_target);
  EXPECT_TRUE(in_base.T_base_target->isApprox(T_base_cam * in_base.T_cam_target, 1e-9));
  // A cloud in base needs that pose.
  test::expectThrowWith<std::runtime_error>(
      [&] { locateInCloud(flatPatch("base"), std::nullopt, p); }, "base frame");
  p.point.reset();
  test::expectThrowWith<std::invalid_argument>([&] { locateInCloud(cloud, std::nullopt, p); },
                                               "--point");
}

}  // namespace
}  // namespace stria::ops
