// Real data: OpenCV's left01..left14 sample chessboard images (9x6 inner corners, 25 mm).
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "core/camera/calibrate.h"
#include "core/camera/detect.h"
#include "support/test_support.h"

namespace stria {
namespace {

const BoardSpec kBoard = BoardSpec::parse("chessboard:9x6:25");
const cv::Size kSize(640, 480);

std::filesystem::path dataDir() { return test::sharedDataDir() / "opencv-left"; }

// Detections of all left*.jpg images with one detector (cached: detection takes a while).
const std::vector<ViewObservation>& detections(ChessboardDetector detector) {
  static std::map<ChessboardDetector, std::vector<ViewObservation>> cache;
  auto it = cache.find(detector);
  if (it != cache.end()) return it->second;
  std::vector<ViewObservation> views;
  for (int i = 1; i <= 14; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "left%02d.jpg", i);
    const std::filesystem::path path = dataDir() / name;
    if (!std::filesystem::exists(path)) continue;  // left10 is not in the sample set
    const cv::Mat img = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    EXPECT_FALSE(img.empty()) << path;
    EXPECT_EQ(img.size(), kSize) << path;
    const Detection d = detectBoard(img, kBoard, detector);
    EXPECT_TRUE(d.found) << path;
    if (d.found) views.push_back({name, d.points});
  }
  return cache.emplace(detector, std::move(views)).first->second;
}

cv::Mat referenceCameraMatrix() {
  cv::FileStorage fs((dataDir() / "left_intrinsics.yml").string(), cv::FileStorage::READ);
  EXPECT_TRUE(fs.isOpened());
  cv::Mat K;
  fs["camera_matrix"] >> K;
  EXPECT_EQ(K.size(), cv::Size(3, 3));
  return K;
}

TEST(CalibrateReal, OpenCVLeftMatchesTheReference) {
  STRIA_REQUIRE_DATA(dataDir() / "left_intrinsics.yml");
  const auto& views = detections(ChessboardDetector::Auto);
  ASSERT_EQ(views.size(), 13u);
  CalibrationFlags f;
  f.fix_aspect_ratio = true;
  const CameraCalibrationResult r = calibrateCamera(views, kBoard, kSize, f);
  const cv::Mat K = referenceCameraMatrix();
  const double fx_ref = K.at<double>(0, 0), cx_ref = K.at<double>(0, 2),
               cy_ref = K.at<double>(1, 2);
  std::printf(
      "opencv-left, SB, fix aspect, k3 off: rms %.4f px  fx %.3f  fy %.3f  cx %.3f  "
      "cy %.3f  (reference fx %.3f cx %.3f cy %.3f)  std fx %.3f cx %.3f cy %.3f  "
      "coverage %.2f\n",
      r.rms_px, r.model.fx, r.model.fy, r.model.cx, r.model.cy, fx_ref, cx_ref, cy_ref, r.std_fx,
      r.std_cx, r.std_cy, r.coverage.cell_fraction);
  EXPECT_EQ(r.views.size(), 13u);
  EXPECT_GT(r.std_fx, 0);
  EXPECT_NEAR(r.std_fx, r.std_fy, 1e-12);  // fixed aspect ratio 1
  EXPECT_TRUE(findOutlierViews(r).empty());
  EXPECT_LT(r.rms_px, 0.45);
  EXPECT_NEAR(r.model.fx, fx_ref, 0.02 * fx_ref);
  EXPECT_DOUBLE_EQ(r.model.fx, r.model.fy);
  EXPECT_NEAR(r.model.cx, cx_ref, 3.0);
  EXPECT_NEAR(r.model.cy, cy_ref, 3.0);

  f.use_k3 = true;
  const CameraCalibrationResult r3 = calibrateCamera(views, kBoard, kSize, f);
  std::printf(
      "opencv-left, SB, fix aspect, k3 on:  rms %.4f px  fx %.3f  cx %.3f  cy %.3f  "
      "k1 %.4f k2 %.4f k3 %.4f\n",
      r3.rms_px, r3.model.fx, r3.model.cx, r3.model.cy, r3.model.dist.k1, r3.model.dist.k2,
      r3.model.dist.k3);
  EXPECT_LT(r3.rms_px, 0.45);
  EXPECT_NEAR(r3.model.fx, fx_ref, 0.02 * fx_ref);
  EXPECT_NEAR(r3.model.cx, cx_ref, 3.0);
  EXPECT_NEAR(r3.model.cy, cy_ref, 3.0);
}

TEST(CalibrateReal, ClassicDetectorFindsAllViewsToo) {
  STRIA_REQUIRE_DATA(dataDir() / "left_intrinsics.yml");
  EXPECT_EQ(detections(ChessboardDetector::Classic).size(), 13u);
}

// Held-out (leave-one-out) reprojection error is the honest measure of corner accuracy.
// The hypothesis to check was "SB (Auto) corners generalise at least as well as classic corners +
// cornerSubPix". On these 13 images it is FALSE, with and without k3 (OpenCV 4.6):
//   k3 off: SB 0.259 px, classic + cornerSubPix (half-window spacing/3, here 8..11) 0.182 px
//   k3 on:  SB 0.259 px, classic 0.182 px
// (cornerSubPix with OpenCV's sample 11x11 half-window, which the reference yml used, gives
// 0.310 px; SB corners refined by the same cornerSubPix give the classic numbers.) The test pins
// the measured relation and both levels so a regression in either detector shows up; it does not
// tune anything to make SB win.
TEST(CalibrateReal, LeaveOneOutSectorBasedVersusClassic) {
  STRIA_REQUIRE_DATA(dataDir() / "left_intrinsics.yml");
  const auto& sb = detections(ChessboardDetector::SectorBased);
  const auto& autod = detections(ChessboardDetector::Auto);
  const auto& classic = detections(ChessboardDetector::Classic);
  ASSERT_EQ(sb.size(), 13u);
  ASSERT_EQ(classic.size(), 13u);
  double loo[2][2] = {};  // [k3][0 = SB, 1 = classic]
  for (int k3 = 0; k3 < 2; ++k3) {
    CalibrationFlags f;
    f.fix_aspect_ratio = true;
    f.use_k3 = k3 == 1;
    loo[k3][0] = leaveOneOut(sb, kBoard, kSize, f).mean_rms_px;
    loo[k3][1] = leaveOneOut(classic, kBoard, kSize, f).mean_rms_px;
    const double loo_auto = leaveOneOut(autod, kBoard, kSize, f).mean_rms_px;
    std::printf(
        "opencv-left LOO mean RMS, k3 %s: SB %.4f px, SB+subpix (auto) %.4f px, classic %.4f px\n",
        k3 ? "on " : "off", loo[k3][0], loo_auto, loo[k3][1]);
    // The requirement: the default detector is no worse than classic + cornerSubPix. Both end
    // in the same refinement, so they agree to well under a thousandth of a pixel.
    EXPECT_LE(loo_auto, loo[k3][1] + 1e-3) << "k3 " << k3;
    RecordProperty(k3 ? "loo_sb_k3" : "loo_sb", std::to_string(loo[k3][0]));
    RecordProperty(k3 ? "loo_classic_k3" : "loo_classic", std::to_string(loo[k3][1]));
    EXPECT_LT(loo[k3][0], 0.30) << "SB, k3 " << k3;
    EXPECT_LT(loo[k3][1], 0.22) << "classic, k3 " << k3;
    // Measured: classic + cornerSubPix beats SB by ~30 % here (see above).
    EXPECT_LT(loo[k3][1], loo[k3][0]) << "k3 " << k3;
  }
}

}  // namespace
}  // namespace stria
