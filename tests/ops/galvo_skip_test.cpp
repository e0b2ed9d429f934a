// `calibrate galvo` on a session where one voltage loses its second board pose in the galvo step
// (after outlier rejection): that voltage is skipped and reported like the others, the calibration
// goes on. The session is rendered from the paper rig; the calibration file holds the TRUE camera
// so only the galvo step is under test.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/io/calibration_file.h"
#include "core/io/laser_capture.h"
#include "core/io/session.h"
#include "core/ops/calibrate_galvo.h"
#include "core/ops/simulate.h"
#include "core/sim/rig.h"
#include "support/test_support.h"
#include "support/true_camera.h"

namespace stria::ops {
namespace {

namespace fs = std::filesystem;

TEST(GalvoSkip, AVoltageThatLosesItsSecondBoardInTheGalvoStepIsSkippedAndReported) {
  test::TempDir tmp("stria-gskip");
  SimulateOptions s;
  s.rig = sim::builtinPaperRig();
  s.out_dir = tmp / "session";
  s.camera_views = 0;
  s.galvo_voltages = 7;
  s.handeye_poses = 0;
  s.scan_steps = 0;
  simulate(s);
  test::writeTrueCameraCalibration(tmp / "camera.yaml", s.rig.camera.model);

  CalibrateGalvoOptions o;
  o.calib = tmp / "camera.yaml";
  o.session = tmp / "session";
  o.out = tmp / "clean.yaml";
  const CalibrateGalvoResult clean = calibrateGalvoFromSession(o);

  // Which poses see the stripe at which voltage (from the clean run's image report).
  std::map<double, std::vector<std::string>> seen;  // voltage -> poses with the stripe
  std::map<std::string, std::set<double>> by_pose;  // pose -> voltages it sees
  for (const auto& im : clean.images)
    if (im.skipped.empty()) {
      seen[im.voltage].push_back(im.pose);
      by_pose[im.pose].insert(im.voltage);
    }
  // The voltage seen by the fewest (but >= 2) poses; its other poses get the image of another
  // voltage each, as if the board had moved: their stripes no longer share its plane.
  double target = 0;
  size_t fewest = 1000;
  for (const auto& [u, poses] : seen)
    if (poses.size() >= 2 && poses.size() < fewest) {
      fewest = poses.size();
      target = u;
    }
  ASSERT_LT(fewest, 1000u) << "no voltage is seen by two boards";
  std::set<double> used{target};
  for (size_t k = 1; k < seen[target].size(); ++k) {
    const std::string& pose = seen[target][k];
    const fs::path index_file = o.session / kGalvoDir / pose / kGalvoIndexFile;
    LaserCaptureIndex index = readLaserCaptureIndex(index_file);
    int from = -1, to = -1;
    for (size_t i = 0; i < index.voltages.size(); ++i) {
      if (index.voltages[i] == target) to = static_cast<int>(i);
      if (from < 0 && !used.count(index.voltages[i]) && by_pose[pose].count(index.voltages[i]))
        from = static_cast<int>(i);
    }
    ASSERT_GE(to, 0);
    ASSERT_GE(from, 0) << pose << " sees no other voltage";
    used.insert(index.voltages[from]);
    index.files[to] = index.files[from];
    writeLaserCaptureIndex(index_file, index);
  }

  o.out = tmp / "skipped.yaml";
  const CalibrateGalvoResult r = calibrateGalvoFromSession(o);
  ASSERT_EQ(r.skipped_voltages.size(), clean.skipped_voltages.size() + 1);
  int reported = 0;
  for (const auto& why : r.skipped_voltages)
    reported += why.rfind(voltageLabel(target) + ": after outlier rejection", 0) == 0;
  EXPECT_EQ(reported, 1) << ::testing::PrintToString(r.skipped_voltages);
  EXPECT_EQ(r.calibration.planes.size(), clean.calibration.planes.size() - 1);
  for (const auto& p : r.calibration.planes) EXPECT_NE(p.voltage, target);
  // The saved section has the voltages that were calibrated, and the model still predicts the
  // skipped voltage's plane as the clean calibration does.
  const RigCalibration back = readCalibration(o.out);
  ASSERT_TRUE(back.galvo);
  EXPECT_EQ(back.galvo->voltages.size(), r.calibration.planes.size());
  const Plane a = r.calibration.model.planeAt(target), b = clean.calibration.model.planeAt(target);
  EXPECT_LT(std::acos(std::min(1.0, std::abs(a.normal.dot(b.normal)))) * 180 / M_PI, 0.02);
  EXPECT_LT(r.calibration.rms_mm, 2 * clean.calibration.rms_mm + 0.01);
}

}  // namespace
}  // namespace stria::ops
