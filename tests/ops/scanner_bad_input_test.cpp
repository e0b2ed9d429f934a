// The scanner's operations on broken input: clear errors naming what is wrong, or captures
// reported as skipped; never a crash or a silent wrong result.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/io/calibration_file.h"
#include "core/io/laser_capture.h"
#include "core/ops/calibrate_galvo.h"
#include "core/ops/scan.h"
#include "core/ops/simulate.h"
#include "core/stripe/stripe.h"
#include "support/expect_throw.h"
#include "support/test_support.h"

namespace stria::ops {
namespace {

namespace fs = std::filesystem;

// These operations throw invalid_argument for bad options and runtime_error for bad data.
using test::errorOf;

// A small session (galvo set and a short scan) and a calibration file with the TRUE camera, so
// the tests run quickly; the galvo step is what is under test.
class ScannerBadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new test::TempDir("stria-bad");
    SimulateOptions s;
    s.rig = sim::builtinPaperRig();
    s.out_dir = tmp_->path() / "session";
    s.camera_views = 0;
    s.galvo_voltages = 5;
    s.scan_steps = 20;
    simulate(s);
    RigCalibration c;
    CameraSection cam;
    cam.model = s.rig.camera.model;
    c.camera = cam;
    writeCalibration(tmp_->path() / "camera_only.yaml", c);
  }
  static void TearDownTestSuite() { delete tmp_; }
  static fs::path dir() { return tmp_->path(); }
  static test::TempDir* tmp_;
};
test::TempDir* ScannerBadInput::tmp_ = nullptr;

TEST_F(ScannerBadInput, GalvoNeedsACameraSection) {
  RigCalibration empty;
  writeCalibration(dir() / "empty.yaml", empty);
  CalibrateGalvoOptions o;
  o.calib = dir() / "empty.yaml";
  o.session = dir() / "session";
  o.out = dir() / "out.yaml";
  EXPECT_NE(errorOf([&] { calibrateGalvoFromSession(o); }).find("no camera section"),
            std::string::npos);
}

TEST_F(ScannerBadInput, GalvoReportsStripesOffTheBoardAndSkipsThinVoltages) {
  CalibrateGalvoOptions o;
  o.calib = dir() / "camera_only.yaml";
  o.session = dir() / "session";
  o.out = dir() / "galvo.yaml";
  const auto r = calibrateGalvoFromSession(o);
  EXPECT_EQ(r.poses_used, 4);
  // Each board catches the stripe at some voltages only: those images are reported, not used.
  int skipped = 0;
  for (const auto& im : r.images) skipped += im.skipped.empty() ? 0 : 1;
  EXPECT_GT(skipped, 0);
  for (const auto& im : r.images) {
    if (!im.skipped.empty()) {
      EXPECT_NE(im.skipped.find("not on the board"), std::string::npos);
    }
  }
  EXPECT_GE(r.calibration.planes.size(), 3u);
  EXPECT_TRUE(readCalibration(o.out).galvo.has_value());
}

TEST_F(ScannerBadInput, GalvoCorruptImageNamesTheFile) {
  const fs::path copy = dir() / "corrupt";
  fs::copy(dir() / "session", copy, fs::copy_options::recursive);
  const LaserCaptureIndex idx = readLaserCaptureIndex(copy / "galvo/pose_001" / kGalvoIndexFile);
  { std::ofstream(copy / "galvo/pose_001" / idx.files[2], std::ios::binary) << "garbage"; }
  CalibrateGalvoOptions o;
  o.calib = dir() / "camera_only.yaml";
  o.session = copy;
  o.out = dir() / "x.yaml";
  const std::string e = errorOf([&] { calibrateGalvoFromSession(o); });
  EXPECT_NE(e.find(idx.files[2]), std::string::npos) << e;
  // A missing image is caught by the index reader, naming it.
  fs::remove(copy / "galvo/pose_001" / idx.files[3]);
  const std::string m = errorOf([&] { calibrateGalvoFromSession(o); });
  EXPECT_NE(m.find("missing"), std::string::npos) << m;
  EXPECT_NE(m.find(idx.files[3]), std::string::npos) << m;
}

TEST_F(ScannerBadInput, GalvoWithoutCapturesOrWithOnePose) {
  const fs::path one = dir() / "one_pose";
  fs::copy(dir() / "session", one, fs::copy_options::recursive);
  for (const char* p : {"pose_001", "pose_002", "pose_003"}) fs::remove_all(one / "galvo" / p);
  CalibrateGalvoOptions o;
  o.calib = dir() / "camera_only.yaml";
  o.session = one;
  o.out = dir() / "y.yaml";
  const std::string e = errorOf([&] { calibrateGalvoFromSession(o); });
  EXPECT_NE(e.find("at least 2 board poses"), std::string::npos) << e;
  fs::remove_all(one / "galvo");
  EXPECT_NE(errorOf([&] { calibrateGalvoFromSession(o); }).find("no galvo captures"),
            std::string::npos);
}

TEST_F(ScannerBadInput, ScanNeedsAGalvoSectionAndAValidOutput) {
  ScanOptions o;
  o.calib = dir() / "camera_only.yaml";
  o.session = dir() / "session";
  o.out = dir() / "c.ply";
  EXPECT_NE(errorOf([&] { scanSession(o); }).find("no galvo section"), std::string::npos);
  o.out = dir() / "c.stl";
  EXPECT_NE(errorOf([&] { scanSession(o); }).find(".ply, .pcd or .xyz"), std::string::npos);
  o.out = dir() / "c.ply";
  o.frame = "base";
  o.calib = dir() / "galvo.yaml";
  {
    CalibrateGalvoOptions g;  // ctest runs each test in its own process: make the file here
    g.calib = dir() / "camera_only.yaml";
    g.session = dir() / "session";
    g.out = o.calib;
    calibrateGalvoFromSession(g);
  }
  EXPECT_NE(errorOf([&] { scanSession(o); }).find("hand-eye"), std::string::npos);
}

TEST(StripeBadInput, NoStripeGivesNoPoints) {
  const cv::Mat dark(480, 640, CV_8U, cv::Scalar(12));
  StripeOptions o;
  o.direction = ScanDirection::Rows;
  EXPECT_TRUE(extractStripe(dark, o).points.empty());
  const cv::Mat colour(48, 64, CV_8UC3);
  EXPECT_THROW(extractStripe(colour, o), std::invalid_argument);
}

}  // namespace
}  // namespace stria::ops
