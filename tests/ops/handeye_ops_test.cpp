// `calibrate handeye` end to end on a small rendered session (the camera calibration given as
// the rig's true intrinsics, so only the hand-eye step is under test), and its bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/io/calibration_file.h"
#include "core/io/pose_pairs_file.h"
#include "core/ops/calibrate_handeye.h"
#include "core/ops/move.h"
#include "core/ops/simulate.h"
#include "core/sim/ground_truth.h"
#include "support/expect_throw.h"
#include "support/test_support.h"

namespace stria::ops {
namespace {

namespace fs = std::filesystem;
constexpr double kRad = 180.0 / M_PI;

using test::errorOf;

class HandEyeOps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new test::TempDir("stria-he");
    SimulateOptions s;
    s.rig = sim::builtinPaperRig();
    s.out_dir = tmp_->path() / "session";
    s.seed = 5;
    s.camera_views = 0;
    s.galvo_poses = 0;
    s.scan_steps = 0;
    s.handeye_poses = 12;
    simulate(s);
    RigCalibration c;
    CameraSection cam;
    cam.model = s.rig.camera.model;
    c.camera = cam;
    writeCalibration(tmp_->path() / "camera.yaml", c);
  }
  static void TearDownTestSuite() { delete tmp_; }
  static fs::path dir() { return tmp_->path(); }
  static test::TempDir* tmp_;
};
test::TempDir* HandEyeOps::tmp_ = nullptr;

TEST_F(HandEyeOps, SessionAndPairsRoutesRecoverTheTruth) {
  const sim::GroundTruth truth = sim::readGroundTruth(dir() / "session" / "ground_truth.yaml");
  CalibrateHandEyeOptions o;
  o.session = dir() / "session";
  o.calib = dir() / "camera.yaml";
  o.out = dir() / "he.yaml";
  const CalibrateHandEyeResult r = calibrateHandEye(o);
  EXPECT_EQ(r.setup, "eye-to-hand");
  EXPECT_EQ(r.poses_used, 12);
  ASSERT_EQ(r.methods.size(), 4u);
  for (const auto& m : r.methods) {
    // The base is seen through the nominal kinematics (~0.2 mm error), so X is near, not at,
    // the truth; every method must still be close.
    EXPECT_LT(translationDistance(m.solution.X, truth.T_base_cam), 2.0) << m.method;
    EXPECT_LT(rotationDistance(m.solution.X, truth.T_base_cam) * kRad, 0.1) << m.method;
  }
  EXPECT_LT(translationDistance(r.chosen.X, truth.T_base_cam), 1.0);
  EXPECT_LT(translationDistance(r.chosen.Y, truth.T_flange_board), 0.5);
  EXPECT_GT(r.refined.std_X.trans_mm.norm(), 0.0);
  EXPECT_GE(r.rms_reproj_px, 0.0);
  EXPECT_LT(r.rms_reproj_px, 0.5);
  EXPECT_TRUE(r.inconsistent_poses.empty());
  // The tool frame from the session's mount drawing.
  ASSERT_TRUE(r.T_flange_tool);
  EXPECT_LT(translationDistance(*r.T_flange_tool, truth.T_flange_tool), 0.5);
  const RigCalibration back = readCalibration(o.out);
  ASSERT_TRUE(back.handeye && back.tool && back.camera);
  EXPECT_TRUE(back.handeye->X.isApprox(r.chosen.X, 1e-12));
  EXPECT_EQ(back.handeye->method, "refined");

  // The pose-pairs file simulate wrote, every method.
  for (const char* method : {"linear", "shah", "li", "refined"}) {
    CalibrateHandEyeOptions p;
    p.pairs_file = dir() / "session" / "handeye" / "pairs.yaml";
    p.method = method;
    p.out = dir() / (std::string("pairs_") + method + ".yaml");
    const CalibrateHandEyeResult pr = calibrateHandEye(p);
    EXPECT_EQ(pr.method, method);
    EXPECT_LT(translationDistance(pr.chosen.X, truth.T_base_cam), 2.0) << method;
    EXPECT_FALSE(pr.T_flange_tool) << "no drawing was given";
  }
}

TEST_F(HandEyeOps, AWrongPoseIsNamedAndDegenerateInputRefused) {
  const PosePairsFile good = readPosePairs(dir() / "session" / "handeye" / "pairs.yaml");
  PosePairsFile bad = good;
  bad.pairs[4].T_base_flange.translation().x() += 25;  // a mistyped pose
  writePosePairs(dir() / "bad_pose.yaml", bad);
  CalibrateHandEyeOptions o;
  o.pairs_file = dir() / "bad_pose.yaml";
  o.out = dir() / "out.yaml";
  const CalibrateHandEyeResult r = calibrateHandEye(o);
  ASSERT_EQ(r.inconsistent_poses.size(), 1u);
  EXPECT_EQ(r.inconsistent_poses[0], good.pairs[4].name);
  EXPECT_FALSE(r.inconsistent_pairs.empty());

  PosePairsFile two = good;
  two.pairs.resize(2);
  writePosePairs(dir() / "two.yaml", two);
  o.pairs_file = dir() / "two.yaml";
  EXPECT_NE(errorOf([&] { calibrateHandEye(o); }).find("3"), std::string::npos);

  PosePairsFile same = good;  // no rotation between the stations: only translations
  for (auto& p : same.pairs) {
    p.T_base_flange.linear() = good.pairs[0].T_base_flange.linear();
    p.T_cam_board.linear() = good.pairs[0].T_cam_board.linear();
  }
  writePosePairs(dir() / "same.yaml", same);
  o.pairs_file = dir() / "same.yaml";
  const std::string msg = errorOf([&] { calibrateHandEye(o); });
  EXPECT_NE(msg.find("rotat"), std::string::npos) << msg;
}

TEST_F(HandEyeOps, BadOptionsAndFilesNameTheProblem) {
  CalibrateHandEyeOptions o;
  o.out = dir() / "x.yaml";
  EXPECT_NE(errorOf([&] { o.check(); }).find("--session"), std::string::npos);
  o.session = dir() / "session";
  EXPECT_NE(errorOf([&] { o.check(); }).find("--calib"), std::string::npos);
  o.calib = dir() / "camera.yaml";
  o.method = "tsai";
  EXPECT_NE(errorOf([&] { o.check(); }).find("linear, shah, li or refined"), std::string::npos);
  o.method = "refined";
  o.setup = "hand-on-eye";
  EXPECT_NE(errorOf([&] { o.check(); }).find("eye-to-hand"), std::string::npos);
  o.setup.clear();
  o.tool_board = dir() / "missing_drawing.yaml";
  EXPECT_NE(errorOf([&] { o.check(); }).find("missing_drawing.yaml"), std::string::npos);

  // A session image without its pose file.
  test::TempDir copy("stria-he-copy");
  fs::copy(dir() / "session", copy / "session", fs::copy_options::recursive);
  fs::remove(copy / "session" / "handeye" / "pose_003.yaml");
  CalibrateHandEyeOptions s;
  s.session = copy / "session";
  s.calib = dir() / "camera.yaml";
  s.out = copy / "he.yaml";
  EXPECT_NE(errorOf([&] { calibrateHandEye(s); }).find("pose_003.yaml"), std::string::npos);

  // A pose typed by hand in a convention Stria does not know.
  fs::remove(copy / "session" / "handeye" / "pose_003.png");
  std::ofstream(copy / "session" / "handeye" / "pose_005.yaml", std::ios::trunc)
      << "format_version: 1\nconvention: rpy\nxyz_mm: [500, 0, 300]\nrotation: [0, 180, 0]\n";
  const std::string msg = errorOf([&] { calibrateHandEye(s); });
  EXPECT_NE(msg.find("pose_005.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("kuka-abc"), std::string::npos) << msg;  // the valid names are listed
}

TEST_F(HandEyeOps, MoveRefusesUnreachableTargetsAndNeedsTheCalibration) {
  CalibrateHandEyeOptions h;
  h.session = dir() / "session";
  h.calib = dir() / "camera.yaml";
  h.out = dir() / "full.yaml";
  calibrateHandEye(h);
  const sim::Rig rig = sim::builtinPaperRig();
  MoveOptions m;
  m.calib = dir() / "full.yaml";
  m.robot = rig.robot.nominal;
  m.current_joints = rig.robot.home_joints;
  m.orientation = ApproachOrientation::parse("kuka-abc:0,0,180");
  m.vertex = Eigen::Vector3d(760, 20, 40);
  m.vertex_frame = "base";
  const MovePlan plan = planMove(m);
  EXPECT_LT(((plan.T_base_flange * readCalibration(m.calib).tool->T_flange_tool).translation() -
             *m.vertex)
                .norm(),
            1e-6);
  EXPECT_TRUE(rig.robot.nominal.forward(plan.joints).isApprox(plan.T_base_flange, 1e-6));
  m.vertex = Eigen::Vector3d(3000, 0, 40);  // beyond the arm's reach
  EXPECT_NE(errorOf([&] { planMove(m); }).find("cannot reach"), std::string::npos);
  m.calib = dir() / "camera.yaml";  // no hand-eye section
  m.vertex = Eigen::Vector3d(760, 20, 40);
  EXPECT_NE(errorOf([&] { planMove(m); }).find("calibrate handeye"), std::string::npos);
  EXPECT_NE(errorOf([&] { ApproachOrientation::parse("abc:1,2,3"); }).find("kuka-abc"),
            std::string::npos);
}

}  // namespace
}  // namespace stria::ops
