// Camera calibration from rendered circle-grid views of the virtual rig: as accurate as the
// chessboard (tests/ops/demo_accuracy_test.cpp): fx, fy within 0.1 %, cx, cy within 0.5 px.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/camera/calibrate.h"
#include "core/camera/detect.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace stria {
namespace {

void calibrateOnRig(const std::string& spec, int views) {
  sim::Rig rig = sim::builtinPaperRig();
  rig.board.spec = BoardSpec::parse(spec);
  const sim::Renderer renderer(rig.camera);
  sim::BoardViewPlanOptions plan;
  plan.views = views;
  plan.seed = 11;
  const auto poses = sim::planBoardViews(rig, plan, {});
  std::vector<ViewObservation> obs;
  for (size_t k = 0; k < poses.size(); ++k) {
    sim::Scene scene;
    scene.surfaces.push_back(sim::boardSurface(rig.board, poses[k]));
    const cv::Mat image = renderer.render(scene, 500 + k);
    const Detection d = detectBoard(image, rig.board.spec);
    EXPECT_TRUE(d.found) << spec << " view " << k;
    if (!d.found) continue;
    obs.push_back({"view" + std::to_string(k), d.points});
  }
  const CameraModel& truth = rig.camera.model;
  const CameraCalibrationResult r =
      calibrateCamera(obs, rig.board.spec, cv::Size(truth.width, truth.height), CalibrationFlags{});
  const double fx_pct = (r.model.fx - truth.fx) / truth.fx * 100;
  const double fy_pct = (r.model.fy - truth.fy) / truth.fy * 100;
  std::printf("%s, %zu views: fx %+.4f%% fy %+.4f%% cx %+.3f px cy %+.3f px rms %.4f px\n",
              spec.c_str(), obs.size(), fx_pct, fy_pct, r.model.cx - truth.cx,
              r.model.cy - truth.cy, r.rms_px);
  EXPECT_EQ(obs.size(), poses.size());
  EXPECT_LE(std::abs(fx_pct), 0.1);
  EXPECT_LE(std::abs(fy_pct), 0.1);
  EXPECT_LE(std::abs(r.model.cx - truth.cx), 0.5);
  EXPECT_LE(std::abs(r.model.cy - truth.cy), 0.5);
  EXPECT_LT(r.rms_px, 0.2);
}

TEST(CalibrateCirclesVirtual, SymmetricGridAsAccurateAsTheChessboard) {
  calibrateOnRig("circles:11x8:25", 12);
}

TEST(CalibrateCirclesVirtual, AsymmetricGridAsAccurateAsTheChessboard) {
  calibrateOnRig("acircles:5x13:15", 12);
}

}  // namespace
}  // namespace stria
