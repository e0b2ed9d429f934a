// The `stria` command line as scripts use it: exit codes, messages, JSON keys.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/test_support.h"

namespace stria {
namespace {

using test::runStria;

std::string leftImages() {
  const auto dir = test::sharedDataDir() / "opencv-left";
  std::string s;
  for (const char* n :
       {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"})
    s += " '" + (dir / (std::string("left") + n + ".jpg")).string() + "'";
  return s;
}

TEST(Cli, HelpAndUsage) {
  auto r = runStria("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* c : {"demo", "simulate", "calibrate camera"})
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
  r = runStria("calibrate camera --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--cross-validate"), std::string::npos);
  r = runStria("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command"), std::string::npos);
  r = runStria("calibrate camera --images a.png --out x.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--board is required"), std::string::npos) << r.err;
  r = runStria("calibrate camera --board chessboard:9x6 --images a.png --out x.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("chessboard:9x6"), std::string::npos) << r.err;
  r = runStria("simulate --out /tmp/x --views many");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--views"), std::string::npos) << r.err;
  r = runStria("simulate --out /tmp/stria-never --views 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--views"), std::string::npos) << r.err;
  {
    test::TempDir full;
    { std::ofstream(full / "stray.png") << "x"; }
    r = runStria("simulate --out '" + full.path().string() + "'");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("not empty"), std::string::npos) << r.err;
  }
  r = runStria("demo --views 0");
  EXPECT_EQ(r.exit_code, 2);
  r = runStria("demo --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
}

TEST(Cli, CalibrateCameraBadInput) {
  test::TempDir tmp;
  const std::string out = " --out '" + (tmp / "c.yaml").string() + "'";
  // Missing file.
  auto r = runStria("calibrate camera --board chessboard:9x6:25 --images /nonexistent/a.png" + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/a.png"), std::string::npos) << r.err;
  // Not an image.
  { std::ofstream(tmp / "notes.png") << "this is text, not a PNG"; }
  r = runStria("calibrate camera --board chessboard:9x6:25 --images '" +
               (tmp / "notes.png").string() + "'" + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("notes.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a readable image"), std::string::npos) << r.err;
  // Images without a board.
  const cv::Mat blank(480, 640, CV_8U, cv::Scalar(128));
  std::string blanks;
  for (int i = 0; i < 4; ++i) {
    const auto p = tmp / ("blank" + std::to_string(i) + ".png");
    cv::imwrite(p.string(), blank);
    blanks += " '" + p.string() + "'";
  }
  r = runStria("calibrate camera --board chessboard:9x6:25 --images" + blanks + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("only 0 of 4 images show the board"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "c.yaml"));
}

TEST(Cli, CalibrateCameraTooFewViews) {
  const auto dir = test::sharedDataDir() / "opencv-left";
  STRIA_REQUIRE_DATA(dir);
  test::TempDir tmp;
  const auto r = runStria("calibrate camera --board chessboard:9x6:25 --images '" +
                          (dir / "left01.jpg").string() + "' '" + (dir / "left02.jpg").string() +
                          "' --out '" + (tmp / "c.yaml").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("at least 3"), std::string::npos) << r.err;
}

TEST(Cli, CalibrateCameraGarbageExistingFile) {
  const auto dir = test::sharedDataDir() / "opencv-left";
  STRIA_REQUIRE_DATA(dir);
  test::TempDir tmp;
  { std::ofstream(tmp / "c.yaml") << "%YAML:1.0\n---\nformat_version: 1\ncamera: {fx: [1, 2\n"; }
  const auto r = runStria("calibrate camera --board chessboard:9x6:25 --images" + leftImages() +
                          " --out '" + (tmp / "c.yaml").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("c.yaml"), std::string::npos) << r.err;
}

// One corrupt file among the 13 real views (overwritten with garbage, as a failed copy can leave
// it) costs that view only: the other 12 calibrate, and the file is named in views_rejected.
TEST(Cli, CalibrateCameraSkipsACorruptImage) {
  const auto dir = test::sharedDataDir() / "opencv-left";
  STRIA_REQUIRE_DATA(dir);
  test::TempDir tmp;
  int copied = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".jpg") {
      std::filesystem::copy_file(e.path(), tmp / e.path().filename());
      ++copied;
    }
  ASSERT_EQ(copied, 13);
  const auto bad = tmp / "left07.jpg";
  std::ofstream(bad, std::ios::binary | std::ios::trunc) << std::string(4096, 'Z');
  const auto r =
      runStria("calibrate camera --board chessboard:9x6:25 --json --images '" +
               (tmp / "left*.jpg").string() + "' --out '" + (tmp / "c.yaml").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("views_used").get<int>(), 12);
  ASSERT_EQ(j.at("views_rejected").size(), 1u) << r.out;
  EXPECT_EQ(j["views_rejected"][0].at("file").get<std::string>(), bad.string());
  EXPECT_NE(j["views_rejected"][0].at("reason").get<std::string>().find("not a readable image"),
            std::string::npos);
}

TEST(Cli, CalibrateCameraJsonOnRealData) {
  const auto dir = test::sharedDataDir() / "opencv-left";
  STRIA_REQUIRE_DATA(dir);
  test::TempDir tmp;
  const auto calib = tmp / "calib.yaml";
  const auto r = runStria(
      "calibrate camera --board chessboard:9x6:25 --fix-aspect-ratio --cross-validate --json "
      "--images '" +
      (dir / "left*.jpg").string() + "' --out '" + calib.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"rms_px", "fx", "fy", "cx", "cy", "dist", "std_fx", "std_fy", "std_cx", "std_cy",
        "views_used", "views_rejected", "per_view_rms_px", "coverage", "loo_rms_px"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["views_used"], 13);
  EXPECT_EQ(j["dist"].size(), 5u);
  EXPECT_EQ(j["per_view_rms_px"].size(), 13u);
  EXPECT_LT(j["rms_px"].get<double>(), 0.45);
  EXPECT_DOUBLE_EQ(j["fx"].get<double>(), j["fy"].get<double>());
  EXPECT_GT(j["loo_rms_px"].get<double>(), j["rms_px"].get<double>());  // held-out is harder
  EXPECT_TRUE(std::filesystem::exists(calib));
  // Human-readable mode prints the same figures.
  const auto h =
      runStria("calibrate camera --board chessboard:9x6:25 --fix-aspect-ratio --images '" +
               (dir / "left*.jpg").string() + "' --out '" + calib.string() + "'");
  ASSERT_EQ(h.exit_code, 0) << h.err;
  EXPECT_NE(h.out.find("RMS reprojection error"), std::string::npos);
}

TEST(Cli, ExportAndImportCamera) {
  const auto ref = test::sharedDataDir() / "opencv-left" / "left_intrinsics.yml";
  STRIA_REQUIRE_DATA(ref);
  test::TempDir tmp;
  const std::string c = "'" + (tmp / "c.yaml").string() + "'";
  auto r = runStria("import camera --from '" + ref.string() + "' --format opencv --out " + c);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runStria("export camera --calib " + c + " --format ros --camera-name left --out '" +
               (tmp / "ros.yaml").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runStria("import camera --from '" + (tmp / "ros.yaml").string() + "' --format ros --out '" +
               (tmp / "c2.yaml").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runStria("export camera --calib '" + (tmp / "c2.yaml").string() +
               "' --format opencv --out '" + (tmp / "cv.yml").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(tmp / "cv.yml");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const char* key : {"camera_matrix", "distortion_coefficients", "image_width", "image_height",
                          "avg_reprojection_error"})
    EXPECT_NE(text.find(key), std::string::npos) << key;
  EXPECT_NE(text.find("5.35915733961"), std::string::npos) << "fx survives both round trips";
  r = runStria("export camera --calib " + c + " --format matlab --out x");
  EXPECT_EQ(r.exit_code, 2);
  r = runStria("import camera --from /nonexistent.yml --format ros --out " + c);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent.yml"), std::string::npos) << r.err;
}

TEST(Cli, SimulateRejectsBadRigFile) {
  test::TempDir tmp;
  { std::ofstream(tmp / "rig.yaml") << "%YAML:1.0\n---\nformat_version: 1\ncamera: {width: 640\n"; }
  const auto r = runStria("simulate --rig '" + (tmp / "rig.yaml").string() + "' --out '" +
                          (tmp / "s").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("rig.yaml"), std::string::npos) << r.err;
}

TEST(Cli, DemoJson) {
  test::TempDir tmp;
  const auto r = runStria("demo --views 8 --scan-steps 30 --handeye-poses 0 --json --work '" +
                          (tmp / "w").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* side : {"true", "estimated"})
    for (const char* key : {"fx", "fy", "cx", "cy", "dist"})
      EXPECT_TRUE(j["camera"][side].contains(key)) << side << "." << key;
  EXPECT_TRUE(j["camera"].contains("rms_px"));
  EXPECT_NEAR(j["camera"]["estimated"]["fx"].get<double>(), j["camera"]["true"]["fx"].get<double>(),
              0.01 * j["camera"]["true"]["fx"].get<double>());
  EXPECT_TRUE(std::filesystem::exists(tmp / "w" / "session" / "ground_truth.yaml"));
  for (const char* key : {"rms_mm", "holdout_rms_mm", "calibrated_voltages", "between_voltages"})
    EXPECT_TRUE(j["galvo"].contains(key)) << key;
  for (const char* key : {"frames", "valid_points", "plate"})
    EXPECT_TRUE(j["scan"].contains(key)) << key;
  EXPECT_EQ(j["scan"]["frames"], 30);
}

}  // namespace
}  // namespace stria
