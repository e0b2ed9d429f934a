// `stria calibrate laser` as scripts use it: the JSON keys, bad usage, and the file it writes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/io/calibration_file.h"
#include "core/io/laser_capture.h"
#include "core/sim/rig.h"
#include "support/test_support.h"

namespace stria {
namespace {

namespace fs = std::filesystem;
using test::runStria;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(CliFixedLaser, CalibrateLaserJsonAndUsage) {
  test::TempDir tmp;
  auto r = runStria("simulate --out " + q(tmp / "s") +
                    " --views 0 --galvo-voltages 3 --handeye-poses 0 --scan-steps 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // A laser/ set from the galvo set's middle voltage; the true camera as the calibration.
  for (const auto& pose : listIndexedFolders(tmp / "s" / kGalvoDir, kGalvoIndexFile)) {
    LaserCaptureIndex l = readLaserCaptureIndex(pose / kGalvoIndexFile);
    const fs::path out = tmp / "s" / "laser" / pose.filename();
    fs::create_directories(out);
    fs::copy_file(pose / l.laser_off, out / l.laser_off);
    fs::copy_file(pose / l.files.at(1), out / l.files.at(1));
    l.voltages = {0.0};
    l.files = {l.files.at(1)};
    writeLaserCaptureIndex(out / kGalvoIndexFile, l);
  }
  RigCalibration c;
  CameraSection cam;
  cam.model = sim::builtinPaperRig().camera.model;
  c.camera = cam;
  writeCalibration(tmp / "cam.yaml", c);

  r = runStria("calibrate laser --calib " + q(tmp / "cam.yaml") + " --session " + q(tmp / "s") +
               " --out " + q(tmp / "c.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"plane", "rms_mm", "std_angle_deg", "std_offset_mm", "poses_used", "points",
                        "inliers", "source", "channels", "skipped_poses"})
    EXPECT_TRUE(j.contains(k)) << k << " missing in " << j.dump();
  ASSERT_EQ(j["plane"]["normal"].size(), 3u);
  EXPECT_EQ(j["plane"]["frame"], "cam");
  EXPECT_EQ(j["source"], "laser");
  EXPECT_GE(j["poses_used"].get<int>(), 2);
  const RigCalibration back = readCalibration(tmp / "c.yaml");
  ASSERT_TRUE(back.laser);
  EXPECT_NEAR(back.laser->d_mm, j["plane"]["d_mm"].get<double>(), 1e-9);

  r = runStria("calibrate laser --calib " + q(tmp / "cam.yaml") + " --session " + q(tmp / "s") +
               " --out " + q(tmp / "c.yaml") + " --channel infrared");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("red|green|blue|gray|auto"), std::string::npos) << r.err;
  r = runStria("calibrate laser --calib " + q(tmp / "cam.yaml") + " --out " + q(tmp / "c.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--session"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace stria

namespace stria {
namespace {

// The fixed-laser rig from the command line: simulate writes a laser/ set and plates, and the
// demo scores the laser plane and the plates (no galvo or scan keys, no positioning).
TEST(CliFixedLaser, SimulateAndDemoOnTheFixedLaserRig) {
  test::TempDir tmp;
  auto r = test::runStria("simulate --rig fixed-laser --out '" + (tmp / "s").string() +
                          "' --views 0 --galvo-poses 3 --handeye-poses 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto sim = nlohmann::json::parse(r.out);
  EXPECT_TRUE(sim.at("fixed_laser").get<bool>());
  EXPECT_EQ(sim.at("laser_images").get<int>(), 6);
  EXPECT_EQ(sim.at("plates").get<int>(), 3);
  EXPECT_EQ(sim.at("galvo_images").get<int>(), 0);
  EXPECT_TRUE(std::filesystem::exists(tmp / "s" / "laser" / "pose_002" / "laser_on.png"));
  EXPECT_TRUE(std::filesystem::exists(tmp / "s" / "scan" / "plate_002" / "scan.yaml"));

  r = test::runStria(
      "demo --rig fixed-laser --views 8 --galvo-poses 3 --handeye-poses 0 "
      "--no-loo --json --work '" +
      (tmp / "d").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto demo = nlohmann::json::parse(r.out);
  EXPECT_EQ(demo.at("rig").get<std::string>(), "fixed-laser");
  EXPECT_FALSE(demo.contains("galvo"));
  EXPECT_FALSE(demo.contains("multi_position"));
  // Bounds for the plumbing: with 8 camera views the camera's own error (about 0.3 mm at 900 mm
  // here) dominates; the laser step's accuracy is tested with the true camera in
  // ops.FixedLaserRig (0.002 deg, 0.003 mm) and the 20-view demo gives 0.004 deg, 0.027 mm.
  const auto& laser = demo.at("laser");
  EXPECT_EQ(laser.at("poses_used").get<int>(), 3);
  EXPECT_LT(laser.at("angle_error_deg").get<double>(), 0.1);
  EXPECT_LT(laser.at("offset_error_mm").get<double>(), 1.0);
  ASSERT_EQ(laser.at("plates").size(), 3u);
  for (const auto& p : laser.at("plates")) {
    EXPECT_GT(p.at("points").get<int>(), 300) << p;
    EXPECT_LT(p.at("rms_to_true_plane_mm").get<double>(), 0.3) << p;
  }
  r = test::runStria("demo --rig fixed-laser --error-budget --work '" + (tmp / "e").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("galvo"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace stria
