// The rigs shipped in resources/rigs: each parses, is compiled in under its file name, and the
// fixed-laser rig (`galvo: none`) gives one laser sheet where its file puts it.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/sim/galvo_sim.h"
#include "core/sim/rig.h"
#include "support/expect_throw.h"
#include "support/test_support.h"

namespace stria::sim {
namespace {

TEST(ShippedRigs, EveryFileIsBuiltInAndParses) {
  const auto& names = builtinRigNames();
  for (const char* name : {"paper", "wide12", "ur10e-cell", "fixed-laser"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  for (const auto& name : names) {
    const Rig shipped = loadRig(test::sourceDir() / "resources/rigs" / (name + ".yaml"));
    const Rig builtin = builtinRig(name);
    EXPECT_EQ(builtin.name, name);
    EXPECT_EQ(shipped.camera.model.fx, builtin.camera.model.fx) << name;
    EXPECT_EQ(shipped.has_galvo, builtin.has_galvo) << name;
  }
  EXPECT_EQ(loadRigByName("wide12").camera.bit_depth, 12);
  EXPECT_EQ(loadRigByName("ur10e-cell").robot.model_name, "ur10e");
  const std::string msg = test::errorOf([] { loadRigByName("no-such-rig"); });
  EXPECT_NE(msg.find("no-such-rig"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fixed-laser"), std::string::npos) << msg;  // lists the built-in ones
}

TEST(ShippedRigs, FixedLaserRigHasOneSheetThroughTheCameraAxisAt900mm) {
  const Rig rig = builtinRig("fixed-laser");
  EXPECT_FALSE(rig.has_galvo);
  const LaserSheet s = fixedLaserSheet(rig);
  // The sheet contains the camera's y (the line runs down the image) and meets the optical
  // axis 900 mm out, from a laser 250 mm to the side.
  EXPECT_NEAR(std::abs(s.normal.y()), 0, 1e-9);
  EXPECT_NEAR(s.normal.dot(Eigen::Vector3d(0, 0, 900)) + s.d, 0, 0.05);
  EXPECT_NEAR(s.normal.dot(Eigen::Vector3d(250, 0, 0)) + s.d, 0, 1e-6);
  // Any angle gives the same sheet; the simulated galvo takes 0 V only.
  EXPECT_NEAR((laserSheetAtAngle(rig, 0.3).normal - s.normal).norm(), 0, 1e-12);
  GalvoSim galvo(rig, 1);
  EXPECT_NEAR((galvo.command(0.0).normal - s.normal).norm(), 0, 1e-12);
  const std::string msg = test::errorOf([&] { galvo.command(1.0); });
  EXPECT_NE(msg.find("fixed laser"), std::string::npos) << msg;
}

TEST(ShippedRigs, LaserPlacementMatchesTheGalvoSection) {
  std::string yaml = builtinRigYaml("fixed-laser");
  // A fixed laser placed like a galvo's is refused, naming the key.
  const auto at = yaml.find("  T_cam_laser:");
  ASSERT_NE(at, std::string::npos);
  std::string bad = yaml;
  bad.insert(at, "  origin_galvo_mm: [0.0, 0.0, -60.0]\n");
  std::string msg = test::errorOf([&] { parseRig(bad, "bad.yaml"); });
  EXPECT_NE(msg.find("origin_galvo_mm"), std::string::npos) << msg;
  // A galvo rig's laser with T_cam_laser likewise.
  std::string paper = builtinPaperRigYaml();
  const auto laser = paper.find("laser:\n");
  ASSERT_NE(laser, std::string::npos);
  paper.insert(laser + 7, "  T_cam_laser: {xyz_mm: [0.0, 0.0, 0.0], abc_deg: [0.0, 0.0, 0.0]}\n");
  msg = test::errorOf([&] { parseRig(paper, "bad.yaml"); });
  EXPECT_NE(msg.find("T_cam_laser"), std::string::npos) << msg;
}

}  // namespace
}  // namespace stria::sim
