// Teach by clicking: the target at a picked cloud point (point + plane normal, cam or base frame),
// the cloud point seen at a live-image pixel, the targets file (round trip, errors naming the
// file and key), and the Teach dock's list (teach, rename, delete, save / load, move there).
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <cmath>
#include <fstream>
#include <random>

#include "app/gui/robot_panel.h"
#include "app/gui/targets_file.h"
#include "app/gui/teach_panel.h"
#include "app/gui/workbench.h"
#include "core/io/calibration_file.h"
#include "core/sim/rig.h"
#include "gui/gui_test_support.h"
#include "support/test_support.h"

namespace stria::gui {
namespace {
namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;

// The tilted plane all cloud tests use, in cam: through (20, -10, 800), normal away from the
// camera along `kAway` (so the outward normal, towards the camera, is -kAway).
const Eigen::Vector3d kOrigin(20, -10, 800);
const Eigen::Vector3d kAway = Eigen::Vector3d(0.35, -0.25, 1).normalized();

// A width x height organized cloud on the plane, 1 mm spacing, 0.02 mm noise, with holes.
OrganizedCloud tiltedPlane(int width = 60, int height = 40) {
  const Eigen::Vector3d e1 = kAway.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d e2 = kAway.cross(e1);
  OrganizedCloud cloud(width, height, "cam");
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.02);
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const size_t i = cloud.index(r, c);
      if ((r * 7 + c * 3) % 17 == 0) continue;  // a hole (stays NaN)
      const Eigen::Vector3d p =
          kOrigin + (c - width / 2) * e1 + (r - height / 2) * e2 + noise(rng) * kAway;
      cloud.xyz[i] = p.cast<float>();
      cloud.intensity[i] = 200;
      cloud.quality[i] = 1;
    }
  return cloud;
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
}

Pose someBaseFromCam() {
  Pose T = Pose::Identity();
  T.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(2.6, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(900, -300, 1500);
  return T;
}

TEST(Teach, TargetFromPickIsThePointWithThePlaneNormal) {
  const OrganizedCloud cloud = tiltedPlane();
  const int index = static_cast<int>(cloud.index(20, 30));
  ASSERT_TRUE(cloud.valid(index));
  const Eigen::Vector3d picked = cloud.xyz[index].cast<double>();

  const TaughtTarget t = targetFromPick(cloud, index, std::nullopt, 5.0);
  EXPECT_EQ(t.frame, "cam");
  EXPECT_LT((t.T_target.translation() - picked).norm(), 0.1);
  EXPECT_LT(angleDeg(t.T_target.linear().col(2), -kAway), 0.5);  // outward: towards the camera
  EXPECT_TRUE(t.source.contains("pick")) << t.source.toStdString();
}

TEST(Teach, TargetFromPickWithHandEyeIsInBase) {
  const OrganizedCloud cloud = tiltedPlane();
  const int index = static_cast<int>(cloud.index(10, 12));
  const Pose T_base_cam = someBaseFromCam();
  const TaughtTarget in_cam = targetFromPick(cloud, index, std::nullopt, 5.0);
  const TaughtTarget in_base = targetFromPick(cloud, index, T_base_cam, 5.0);
  EXPECT_EQ(in_base.frame, "base");
  EXPECT_LT(translationDistance(in_base.T_target, T_base_cam * in_cam.T_target), 1e-6);
  EXPECT_LT(rotationDistance(in_base.T_target, T_base_cam * in_cam.T_target), 1e-9);

  // The same cloud already in base gives the same target.
  const OrganizedCloud base_cloud = transformCloud(cloud, T_base_cam, "base");
  const TaughtTarget from_base = targetFromPick(base_cloud, index, T_base_cam, 5.0);
  EXPECT_EQ(from_base.frame, "base");
  EXPECT_LT(translationDistance(from_base.T_target, in_base.T_target), 1e-3);
  EXPECT_LT(angleDeg(from_base.T_target.linear().col(2), in_base.T_target.linear().col(2)), 0.01);
  // ... but not without the hand-eye, nor at a hole or outside the cloud.
  EXPECT_THROW(targetFromPick(base_cloud, index, std::nullopt, 5.0), std::runtime_error);
  EXPECT_THROW(targetFromPick(cloud, 0, std::nullopt, 5.0), std::invalid_argument);  // a hole
  EXPECT_THROW(targetFromPick(cloud, -1, std::nullopt, 5.0), std::invalid_argument);
  EXPECT_THROW(targetFromPick(cloud, static_cast<int>(cloud.size()), std::nullopt, 5.0),
               std::invalid_argument);
}

// A cloud whose point (r, c) is the ray through a known pixel intersected with the tilted plane,
// as a scan makes it (columns are image lines: v grows with c).
struct PixelCloud {
  OrganizedCloud cloud{24, 30, "cam"};
  std::vector<Eigen::Vector2d> pixels;  // per organized index
};
PixelCloud cloudFromPixels(const CameraModel& camera) {
  PixelCloud pc;
  pc.pixels.resize(pc.cloud.size());
  for (int r = 0; r < pc.cloud.height; ++r)
    for (int c = 0; c < pc.cloud.width; ++c) {
      const size_t i = pc.cloud.index(r, c);
      const Eigen::Vector2d uv(500 + 9.0 * r + 0.2 * c, 400 + 2.0 * c);
      const Eigen::Vector3d ray = camera.ray(uv);
      const double t = kAway.dot(kOrigin) / kAway.dot(ray);  // ray meets the plane
      pc.cloud.xyz[i] = (t * ray).cast<float>();
      pc.cloud.intensity[i] = 100;
      pc.cloud.quality[i] = 1;
      pc.pixels[i] = uv;
    }
  pc.cloud.xyz[pc.cloud.index(5, 5)] = kInvalidPoint;
  return pc;
}

TEST(Teach, CloudIndexForPixelFindsThePointSeenThere) {
  const sim::Rig rig = sim::builtinPaperRig();
  const CameraModel& camera = rig.camera.model;
  const PixelCloud pc = cloudFromPixels(camera);
  for (const auto& [r, c] : std::vector<std::pair<int, int>>{{0, 0}, {7, 11}, {29, 23}, {12, 3}}) {
    const size_t i = pc.cloud.index(r, c);
    const Eigen::Vector2d uv = pc.pixels[i] + Eigen::Vector2d(0.6, -0.4);
    const auto found = cloudIndexForPixel(pc.cloud, camera, uv.x(), uv.y());
    ASSERT_TRUE(found) << r << "," << c;
    EXPECT_EQ(*found, static_cast<int>(i)) << r << "," << c;
  }
  // A pixel far from every point, and the hole's pixel (its neighbours are 2 px away in v).
  EXPECT_FALSE(cloudIndexForPixel(pc.cloud, camera, 100, 100));
  const Eigen::Vector2d hole = pc.pixels[pc.cloud.index(5, 5)];
  const auto near_hole = cloudIndexForPixel(pc.cloud, camera, hole.x(), hole.y());
  ASSERT_TRUE(near_hole);
  EXPECT_NE(*near_hole, static_cast<int>(pc.cloud.index(5, 5)));
  EXPECT_THROW(cloudIndexForPixel(transformCloud(pc.cloud, Pose::Identity(), "base"), camera, 0, 0),
               std::invalid_argument);
}

TEST(Teach, TargetsFileRoundTripAndErrors) {
  test::TempDir dir("stria-teach");
  std::vector<TaughtTarget> targets(2);
  targets[0] = {"corner A", someBaseFromCam(), "base", "pick (1, 2, 3) on scan.ply"};
  targets[1].name = QString::fromUtf8("\xe7\x9b\xae\xe6\xa0\x87 2");  // a Chinese name
  targets[1].T_target = someBaseFromCam().inverse();
  targets[1].frame = "cam";
  const fs::path file = dir / "targets.json";
  writeTargetsFile(file, targets);
  const std::vector<TaughtTarget> back = readTargetsFile(file);
  ASSERT_EQ(back.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].name, targets[i].name);
    EXPECT_EQ(back[i].frame, targets[i].frame);
    EXPECT_EQ(back[i].source, targets[i].source);
    EXPECT_LT((back[i].T_target.matrix() - targets[i].T_target.matrix()).cwiseAbs().maxCoeff(),
              1e-12);
  }

  auto expectError = [&](const std::string& text, const std::string& key) {
    const fs::path broken = dir / "broken.json";
    std::ofstream(broken) << text;
    try {
      readTargetsFile(broken);
      ADD_FAILURE() << "no error for " << text;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(broken.string()), std::string::npos) << what;
      EXPECT_NE(what.find(key), std::string::npos) << what;
    }
  };
  expectError("{ \"format_version\": 1, \"targets\": [", "JSON");
  expectError("{ \"targets\": [] }", "format_version");
  expectError("{ \"format_version\": 99, \"targets\": [] }", "newer");
  expectError("{ \"format_version\": 1, \"targets\": [ { \"name\": 3 } ] }", "targets[0].name");
  expectError(
      "{ \"format_version\": 1, \"targets\": [ { \"name\": \"a\", \"frame\": \"base\", "
      "\"T_target\": [1, 0, 0] } ] }",
      "targets[0].T_target");
  expectError(
      "{ \"format_version\": 1, \"targets\": [ { \"name\": \"a\", \"frame\": \"tool\", "
      "\"T_target\": [] } ] }",
      "targets[0].frame");
  try {
    readTargetsFile(dir / "missing.json");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos);
  }
}

struct PanelFixture {
  explicit PanelFixture(bool with_handeye) : rig(sim::builtinPaperRig()) {
    RigCalibration calib;
    CameraSection cam;
    cam.model = rig.camera.model;
    cam.rms_px = 0.1;
    cam.views_used = 10;
    calib.camera = cam;
    if (with_handeye) {
      HandEyeSection he;
      he.method = "refined";
      he.X = rig.camera.T_base_cam;
      he.Y = rig.robot.T_flange_board;
      he.poses_used = 10;
      calib.handeye = he;
      ToolSection tool;
      tool.T_flange_tool = rig.robot.T_flange_tool;
      tool.source = "test";
      calib.tool = tool;
    }
    writeCalibration(dir / "calib.yaml", calib);
    workbench.useVirtualRig(rig);
    workbench.setSessionDir(dir / "session");
    workbench.setCalibrationFile(dir / "calib.yaml");
  }
  test::TempDir dir{"stria-teach-panel"};
  sim::Rig rig;
  Workbench workbench;
};

TEST(Teach, PanelTeachesRenamesDeletesSavesAndLoads) {
  PanelFixture f(/*with_handeye=*/false);
  const OrganizedCloud cloud = tiltedPlane();
  f.workbench.setCloud(cloud, f.dir / "scan_000.ply");
  TeachPanel panel(f.workbench);
  std::vector<int> taught;
  QObject::connect(&panel, &TeachPanel::targetTaught, [&](int i) { taught.push_back(i); });

  const int index = static_cast<int>(cloud.index(20, 30));
  ASSERT_TRUE(panel.teachFromPick("scan", index, cloud.xyz[index].cast<double>()))
      << panel.lastMessage().toStdString();
  ASSERT_TRUE(panel.teachFromPick("scan", static_cast<int>(cloud.index(25, 40)), {}));
  EXPECT_FALSE(panel.teachFromPick("scan", 0, {}));  // a hole: refused with a message
  EXPECT_TRUE(panel.lastMessage().contains("not valid")) << panel.lastMessage().toStdString();
  ASSERT_EQ(f.workbench.targets().size(), 2u);
  EXPECT_EQ(taught, (std::vector<int>{0, 1}));
  EXPECT_EQ(f.workbench.targets()[0].name, "target_1");
  EXPECT_EQ(f.workbench.targets()[1].name, "target_2");
  EXPECT_EQ(f.workbench.targets()[0].frame, "cam");  // no hand-eye yet
  EXPECT_TRUE(f.workbench.targets()[0].source.contains("scan_000.ply"));
  ASSERT_EQ(panel.table()->rowCount(), 2);

  // Rename in place: editing the name cell renames the workbench's target.
  panel.table()->item(0, 0)->setText("corner");
  EXPECT_EQ(f.workbench.targets()[0].name, "corner");
  panel.table()->item(1, 0)->setText("  ");  // empty: refused, the old name stays
  EXPECT_EQ(f.workbench.targets()[1].name, "target_2");
  EXPECT_EQ(panel.table()->item(1, 0)->text(), "target_2");

  // Save, delete through the button, load back.
  const QString file = QString::fromStdString((f.dir / "targets.json").string());
  ASSERT_TRUE(panel.saveTargets(file)) << panel.lastMessage().toStdString();
  panel.table()->selectRow(0);
  QPushButton* del = nullptr;
  for (QPushButton* b : panel.findChildren<QPushButton*>())
    if (b->text() == QObject::tr("Delete")) del = b;
  ASSERT_TRUE(del);
  del->click();
  ASSERT_EQ(f.workbench.targets().size(), 1u);
  EXPECT_EQ(f.workbench.targets()[0].name, "target_2");
  EXPECT_EQ(panel.table()->rowCount(), 1);
  ASSERT_TRUE(panel.loadTargets(file));
  ASSERT_EQ(f.workbench.targets().size(), 2u);
  EXPECT_EQ(f.workbench.targets()[0].name, "corner");
  // A broken file: the message names it, the list is kept.
  std::ofstream(f.dir / "bad.json") << "not json";
  const QString bad = QString::fromStdString((f.dir / "bad.json").string());
  EXPECT_FALSE(panel.loadTargets(bad));
  EXPECT_TRUE(panel.lastMessage().contains(bad)) << panel.lastMessage().toStdString();
  EXPECT_EQ(f.workbench.targets().size(), 2u);
}

TEST(Teach, PixelTeachInBaseAndMoveThere) {
  PanelFixture f(/*with_handeye=*/true);
  const PixelCloud pc = cloudFromPixels(f.rig.camera.model);
  f.workbench.setCloud(pc.cloud, f.dir / "scan.ply");
  TeachPanel panel(f.workbench);
  RobotPanel robot(f.workbench);
  panel.setRobotPanel(&robot);
  QStringList asked;
  robot.setConfirmationHandler([&](const QString& text) {
    asked << text;
    return false;  // never actually moves in this test
  });

  const size_t i = pc.cloud.index(12, 10);
  ASSERT_TRUE(panel.teachFromPixel(pc.pixels[i].x() + 0.5, pc.pixels[i].y()))
      << panel.lastMessage().toStdString();
  ASSERT_EQ(f.workbench.targets().size(), 1u);
  const TaughtTarget& t = f.workbench.targets()[0];
  EXPECT_EQ(t.frame, "base");
  const Eigen::Vector3d expected = f.rig.camera.T_base_cam * pc.cloud.xyz[i].cast<double>();
  EXPECT_LT((t.T_target.translation() - expected).norm(), 0.5);
  EXPECT_LT(angleDeg(t.T_target.linear().col(2), f.rig.camera.T_base_cam.linear() * -kAway), 0.5);
  EXPECT_FALSE(panel.teachFromPixel(5, 5));  // nothing there
  EXPECT_TRUE(panel.lastMessage().contains("px")) << panel.lastMessage().toStdString();

  // "Move there" goes through the robot panel, which asks before anything moves.
  EXPECT_FALSE(panel.moveToTarget(0));
  ASSERT_EQ(asked.size(), 1) << robot.lastMessage().toStdString();
  EXPECT_TRUE(asked[0].contains("Flange"));
  EXPECT_TRUE(robot.lastMessage().contains("nothing moved")) << robot.lastMessage().toStdString();
}

TEST(Teach, Screenshot) {
  PanelFixture f(/*with_handeye=*/true);
  const OrganizedCloud cloud = tiltedPlane();
  f.workbench.setCloud(cloud, f.dir / "scan_000.ply");
  TeachPanel panel(f.workbench);
  panel.teachFromPick("scan", static_cast<int>(cloud.index(20, 30)), {});
  panel.teachFromPick("scan", static_cast<int>(cloud.index(10, 50)), {});
  panel.teachFromPick("scan", 0, {});  // shows an error message
  panel.resize(520, 420);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  QCoreApplication::processEvents();
  EXPECT_TRUE(panel.grab().save("/tmp/teach_panel.png"));
}

}  // namespace
}  // namespace stria::gui
