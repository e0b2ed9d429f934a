#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <regex>

#include "core/sim/rig.h"
#include "support/test_support.h"

namespace stria::sim {
namespace {

std::string paperYaml() { return builtinPaperRigYaml(); }

std::string expectParseError(const std::string& yaml) {
  try {
    parseRig(yaml, "test-rig.yaml");
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error";
  return {};
}

TEST(Rig, BuiltinMatchesShippedFile) {
  const Rig shipped = loadRig(test::sourceDir() / "resources/rigs/paper.yaml");
  const Rig builtin = builtinPaperRig();
  EXPECT_EQ(shipped.name, "paper");
  EXPECT_EQ(builtin.camera.model.fx, shipped.camera.model.fx);
  EXPECT_EQ(builtin.objects.size(), shipped.objects.size());
}

TEST(Rig, PaperRigIsShapedLikeThePaper) {
  const Rig rig = builtinPaperRig();
  // ~900 mm from the camera to the field centre on the table.
  const Pose T_cam_base = rig.camera.T_base_cam.inverse();
  const Eigen::Vector3d centre = T_cam_base * Eigen::Vector3d(750, 0, 0);
  EXPECT_NEAR(centre.norm(), 900, 10);
  EXPECT_NEAR(centre.x(), 0, 5);  // on the optical axis
  EXPECT_NEAR(centre.y(), 0, 5);
  // ~500 x 400 mm field there.
  EXPECT_NEAR(rig.camera.model.width * centre.z() / rig.camera.model.fx, 500, 20);
  EXPECT_NEAR(rig.camera.model.height * centre.z() / rig.camera.model.fy, 400, 20);
  // The defaults the issue asks for.
  EXPECT_EQ(rig.camera.bit_depth, 8);
  EXPECT_DOUBLE_EQ(rig.camera.read_noise_dn, 2.0);
  EXPECT_DOUBLE_EQ(rig.camera.blur_sigma_px, 0.7);
  EXPECT_DOUBLE_EQ(rig.galvo.angle_jitter_deg, 0.001);
  EXPECT_DOUBLE_EQ(rig.robot.repeatability_mm, 0.02);
  EXPECT_EQ(rig.robot.nominal.dof(), 6);
}

TEST(Rig, KinematicErrorIsAboutPointTwoMillimetresRms) {
  const Rig rig = builtinPaperRig();
  // Over random joint configurations that put the flange in the cell's workspace.
  std::mt19937_64 rng(5);
  double sum2 = 0;
  int n = 0;
  for (int i = 0; i < 4000 && n < 300; ++i) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) {
      const auto& J = rig.robot.nominal.joints()[j];
      q[j] = std::uniform_real_distribution<double>(std::max(J.min_rad, -2.0),
                                                    std::min(J.max_rad, 2.0))(rng);
    }
    const Pose nominal = rig.robot.nominal.forward(q);
    const Eigen::Vector3d p = nominal.translation();
    if (p.x() < 450 || p.x() > 1050 || std::abs(p.y()) > 400 || p.z() < 50 || p.z() > 600) continue;
    sum2 += (rig.robot.truth.forward(q).translation() - p).squaredNorm();
    ++n;
  }
  ASSERT_GT(n, 50);
  const double rms = std::sqrt(sum2 / n);
  std::printf("absolute flange error over %d workspace poses: %.3f mm RMS\n", n, rms);
  EXPECT_GT(rms, 0.15);
  EXPECT_LT(rms, 0.25);
}

TEST(Rig, ErrorsNameTheKey) {
  std::string y = paperYaml();
  EXPECT_NE(
      expectParseError(std::regex_replace(y, std::regex("fx: 2268.5"), "fx: -3")).find("camera"),
      std::string::npos);
  const std::string bad_depth =
      expectParseError(std::regex_replace(y, std::regex("bit_depth: 8"), "bit_depth: 10"));
  EXPECT_NE(bad_depth.find("camera.bit_depth"), std::string::npos) << bad_depth;
  const std::string bad_type =
      expectParseError(std::regex_replace(y, std::regex("type: prism"), "type: sphere"));
  EXPECT_NE(bad_type.find("objects[1].type"), std::string::npos) << bad_type;
  const std::string newer =
      expectParseError(std::regex_replace(y, std::regex("format_version: 1"), "format_version: 7"));
  EXPECT_NE(newer.find("newer"), std::string::npos) << newer;
  const std::string board =
      expectParseError(std::regex_replace(y, std::regex("chessboard:11x8:25"), "chessboard:11x8"));
  EXPECT_NE(board.find("board.spec"), std::string::npos) << board;
  EXPECT_NE(expectParseError("just: [text").find("test-rig.yaml"), std::string::npos);
  EXPECT_NE(expectParseError(y.substr(0, y.size() / 2)).find("test-rig.yaml"), std::string::npos);
}

TEST(Rig, MissingFile) {
  try {
    loadRig("/nonexistent/rig.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rig.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace stria::sim
