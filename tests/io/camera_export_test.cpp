#include "core/io/camera_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "io/io_test_util.h"
#include "support/test_support.h"

namespace stria {
namespace {

using test::contains;
using test::countEntries;
using test::errorOf;
using test::readText;
using test::TempDir;
using test::writeText;

CameraModel sampleModel() {
  CameraModel m;
  m.width = 2448;
  m.height = 2048;
  m.fx = 3456.0 / 7.0;
  m.fy = std::nextafter(m.fx, 0.0);
  m.cx = 1223.5 + 1.0 / 3;
  m.cy = 0.1 + 0.2 + 1023;
  m.dist = {-0.2663726090966068, 1e-300, 1.7831947042852964e-03 / 3, -2.8122100441115472e-04,
            std::numeric_limits<double>::denorm_min()};
  return m;
}

void expectSame(const CameraModel& a, const CameraModel& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.fx, b.fx);
  EXPECT_EQ(a.fy, b.fy);
  EXPECT_EQ(a.cx, b.cx);
  EXPECT_EQ(a.cy, b.cy);
  EXPECT_TRUE(a.dist == b.dist);
}

// ---- OpenCV sample style ---------------------------------------------------------------------

TEST(OpenCvCameraYaml, RoundTripIsExact) {
  TempDir dir("io");
  const auto path = dir / "cam.yml";
  writeOpenCvCameraYaml(path, sampleModel(), 0.39259098975581364);
  writeOpenCvCameraYaml(path, sampleModel(), 0.39259098975581364);  // replaces
  EXPECT_EQ(countEntries(dir.path()), 1);
  double err = 0;
  expectSame(readOpenCvCameraYaml(path, &err), sampleModel());
  EXPECT_EQ(err, 0.39259098975581364);
  const std::string text = readText(path);
  for (const char* key :
       {"%YAML:1.0", "camera_matrix: !!opencv-matrix", "distortion_coefficients: !!opencv-matrix",
        "rows: 5", "cols: 1", "image_width: 2448", "image_height: 2048", "avg_reprojection_error:"})
    EXPECT_TRUE(contains(text, key)) << key << "\n" << text;
}

TEST(OpenCvCameraYaml, ReadsRealOpenCvSampleFile) {
  const auto path = test::sharedDataDir() / "opencv-left/left_intrinsics.yml";
  STRIA_REQUIRE_DATA(path);
  double err = 0;
  const CameraModel m = readOpenCvCameraYaml(path, &err);
  EXPECT_EQ(m.width, 640);
  EXPECT_EQ(m.height, 480);
  EXPECT_EQ(m.fx, 5.3591573396163199e+02);
  EXPECT_EQ(m.fy, 5.3591573396163199e+02);
  EXPECT_EQ(m.cx, 3.4228315473308373e+02);
  EXPECT_EQ(m.cy, 2.3557082909788173e+02);
  EXPECT_EQ(m.dist.k1, -2.6637260909660682e-01);
  EXPECT_EQ(m.dist.k2, -3.8588898922304653e-02);
  EXPECT_EQ(m.dist.p1, 1.7831947042852964e-03);
  EXPECT_EQ(m.dist.p2, -2.8122100441115472e-04);
  EXPECT_EQ(m.dist.k3, 2.3839153080878486e-01);
  EXPECT_EQ(err, 3.9259098975581364e-01);
}

TEST(OpenCvCameraYaml, AcceptsFourOrEightCoefficientsAndMissingError) {
  TempDir dir("io");
  writeText(dir / "c.yml",
            "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
            "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: f\n"
            "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n"
            "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 4\n   dt: d\n"
            "   data: [ 0.1, 0.01, 0.001, 0.0001 ]\n");
  double err = 0;
  const CameraModel m = readOpenCvCameraYaml(dir / "c.yml", &err);
  EXPECT_EQ(m.dist.p2, 0.0001);
  EXPECT_EQ(m.dist.k3, 0.0);
  EXPECT_TRUE(std::isnan(err));
}

TEST(OpenCvCameraYaml, ErrorsNameFileAndKey) {
  TempDir dir("io");
  writeOpenCvCameraYaml(dir / "good.yml", sampleModel(), 0.5);
  const std::string good = readText(dir / "good.yml");
  struct Case {
    std::string text;
    std::string expect;
  };
  const std::string k_block =
      good.substr(good.find("camera_matrix:"),
                  good.find("distortion_coefficients:") - good.find("camera_matrix:"));
  for (const Case& c : {
           Case{std::regex_replace(good, std::regex("image_width: 2448\n"), ""),
                "'image_width' is missing"},
           Case{std::regex_replace(good, std::regex("camera_matrix:"), "camera_matrix_x:"),
                "'camera_matrix' is missing"},
           Case{std::regex_replace(good, std::regex("rows: 5\n   cols: 1"), "rows: 1\n   cols: 5"),
                ""},  // 1x5 is fine
           Case{std::regex_replace(good, std::regex("avg_reprojection_error: .*"),
                                   "avg_reprojection_error: .nan"),
                "'avg_reprojection_error' must be a finite number"},
           Case{std::regex_replace(good, std::regex("image_height: 2048"), "image_height: -3"),
                "width and height must be positive"},
           Case{
               std::regex_replace(good, std::regex(R"(data: \[ ([^,]+), 0\.,)"), "data: [ $1, 2.,"),
               "'camera_matrix' has a non-zero skew"},
           Case{std::regex_replace(good, std::regex(R"(data: \[ ([^,]+), 0\.,)"),
                                   "data: [ $1, .nan,"),
                "'camera_matrix' has a non-finite entry"},
       }) {
    writeText(dir / "bad.yml", c.text);
    if (c.expect.empty()) {
      EXPECT_NO_THROW(readOpenCvCameraYaml(dir / "bad.yml"));
      continue;
    }
    const std::string msg = errorOf([&] { readOpenCvCameraYaml(dir / "bad.yml"); });
    EXPECT_TRUE(contains(msg, "bad.yml") && contains(msg, c.expect)) << c.expect << ": " << msg;
  }
  const std::string msg = errorOf([&] { readOpenCvCameraYaml(dir / "absent.yml"); });
  EXPECT_TRUE(contains(msg, "absent.yml")) << msg;
}

TEST(OpenCvCameraYaml, WriteRejectsUnusableInput) {
  TempDir dir("io");
  CameraModel bad = sampleModel();
  bad.cx = std::nan("");
  EXPECT_THROW(writeOpenCvCameraYaml(dir / "a.yml", bad, 0.1), std::invalid_argument);
  EXPECT_THROW(writeOpenCvCameraYaml(dir / "a.yml", sampleModel(), -1), std::invalid_argument);
  EXPECT_EQ(countEntries(dir.path()), 0);
}

// ---- ROS camera_info -------------------------------------------------------------------------

TEST(RosCameraInfo, RoundTripIsExactAndPlainYaml) {
  TempDir dir("io");
  const auto path = dir / "ost.yaml";
  writeRosCameraInfo(path, sampleModel(), "narrow_stereo/left");
  std::string name;
  expectSame(readRosCameraInfo(path, &name), sampleModel());
  EXPECT_EQ(name, "narrow_stereo/left");
  const std::string text = readText(path);
  EXPECT_EQ(text.rfind("image_width: 2448\nimage_height: 2048\ncamera_name: narrow_stereo/left\n"
                       "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [",
                       0),
            0u)
      << text;
  EXPECT_FALSE(contains(text, "%YAML"));
  EXPECT_FALSE(contains(text, "!!"));
  EXPECT_TRUE(contains(text, "\ndistortion_model: plumb_bob\n"));
  EXPECT_TRUE(contains(text, "distortion_coefficients:\n  rows: 1\n  cols: 5\n"));
  EXPECT_TRUE(contains(text,
                       "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1.0, 0.0, "
                       "0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]\n"));
  EXPECT_TRUE(contains(text, "projection_matrix:\n  rows: 3\n  cols: 4\n"));
  EXPECT_EQ(countEntries(dir.path()), 1);
}

TEST(RosCameraInfo, ProjectionMatrixIsKWithZeroColumn) {
  TempDir dir("io");
  CameraModel m = sampleModel();
  m.fx = 500;
  m.fy = 501;
  m.cx = 320.5;
  m.cy = 240.25;
  writeRosCameraInfo(dir / "p.yaml", m, "cam");
  EXPECT_TRUE(contains(readText(dir / "p.yaml"),
                       "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [500.0, 0.0, 320.5, "
                       "0.0, 0.0, 501.0, 240.25, 0.0, 0.0, 0.0, 1.0, 0.0]\n"));
}

TEST(RosCameraInfo, QuotedCameraNamesRoundTrip) {
  TempDir dir("io");
  for (const std::string& name :
       {std::string("my \"cam\" \\ 1"), std::string(""), std::string("123"),
        std::string("a: b # c"), std::string("[x]")}) {
    writeRosCameraInfo(dir / "n.yaml", sampleModel(), name);
    std::string back;
    readRosCameraInfo(dir / "n.yaml", &back);
    EXPECT_EQ(back, name);
  }
  EXPECT_THROW(writeRosCameraInfo(dir / "n.yaml", sampleModel(), "a\nb"), std::invalid_argument);
}

// As camera_calibration_parsers / the ROS camera_calibration tool write it.
const char* kRosExample =
    "image_width: 640\n"
    "image_height: 480\n"
    "camera_name: narrow_stereo\n"
    "camera_matrix:\n"
    "  rows: 3\n"
    "  cols: 3\n"
    "  data: [ 423.0, 0.0, 319.5,\n"
    "          0.0, 424, 239.5,\n"
    "          0.0, 0.0, 1.0]\n"
    "distortion_model: plumb_bob\n"
    "distortion_coefficients:\n"
    "  rows: 1\n"
    "  cols: 5\n"
    "  data: [-0.1, 0.02, 0.0, -0.001, 0.0]\n"
    "rectification_matrix:\n"
    "  rows: 3\n"
    "  cols: 3\n"
    "  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]\n"
    "projection_matrix:\n"
    "  rows: 3\n"
    "  cols: 4\n"
    "  data: [400.0, 0.0, 320.0, 0.0, 0.0, 410.0, 240.0, 0.0, 0.0, 0.0, 1.0, 0.0]\n";

TEST(RosCameraInfo, ReadsRosWrittenFile) {
  TempDir dir("io");
  writeText(dir / "head_camera.yaml", kRosExample);
  std::string name;
  const CameraModel m = readRosCameraInfo(dir / "head_camera.yaml", &name);
  EXPECT_EQ(name, "narrow_stereo");
  EXPECT_EQ(m.width, 640);
  EXPECT_EQ(m.fx, 423.0);
  EXPECT_EQ(m.fy, 424.0);
  EXPECT_EQ(m.cx, 319.5);
  EXPECT_EQ(m.cy, 239.5);
  EXPECT_EQ(m.dist.k1, -0.1);
  EXPECT_EQ(m.dist.p2, -0.001);
}

TEST(RosCameraInfo, ErrorsNameFileAndKey) {
  TempDir dir("io");
  const std::string good = kRosExample;
  struct Case {
    std::string text;
    std::string expect;
  };
  for (const Case& c : {
           Case{std::regex_replace(good, std::regex("plumb_bob"), "rational_polynomial"),
                "'distortion_model' is \"rational_polynomial\": only plumb_bob"},
           Case{std::regex_replace(good, std::regex("distortion_model: plumb_bob\n"), ""),
                "'distortion_model' is missing"},
           Case{std::regex_replace(good, std::regex("0.0, -0.001, 0.0\\]"), "0.0, -0.001]"),
                "'distortion_coefficients.data' has 4 numbers but rows x cols is 1x5"},
           Case{std::regex_replace(good, std::regex("424,"), "x,"),
                "'camera_matrix.data[4]' must be a number"},
           Case{std::regex_replace(good, std::regex("424,"), ".nan,"),
                "'camera_matrix.data[4]' must be a finite number"},
           Case{std::regex_replace(good, std::regex("image_height: 480\n"), ""),
                "'image_height' is missing"},
           Case{std::regex_replace(good, std::regex("0.0, 424"), "0.5, 424"),
                "'camera_matrix' must have the form"},
           Case{good.substr(0, good.size() / 2), "ros.yaml"},
       }) {
    writeText(dir / "ros.yaml", c.text);
    const std::string msg = errorOf([&] { readRosCameraInfo(dir / "ros.yaml"); });
    EXPECT_TRUE(contains(msg, "ros.yaml") && contains(msg, c.expect)) << c.expect << ": " << msg;
  }
  writeText(dir / "empty.yaml", "");
  std::string msg = errorOf([&] { readRosCameraInfo(dir / "empty.yaml"); });
  EXPECT_TRUE(contains(msg, "empty.yaml")) << msg;
  msg = errorOf([&] { readRosCameraInfo(dir / "absent.yaml"); });
  EXPECT_TRUE(contains(msg, "absent.yaml")) << msg;
}

TEST(RosCameraInfo, ZeroDistortionCoefficientsAreAccepted) {
  TempDir dir("io");
  writeText(dir / "nodist.yaml",
            std::regex_replace(kRosExample, std::regex("rows: 1\n  cols: 5\n  data: \\[[^\\]]*\\]"),
                               "rows: 1\n  cols: 0\n  data: []"));
  const CameraModel m = readRosCameraInfo(dir / "nodist.yaml");
  EXPECT_TRUE(m.dist == Distortion{});
}

}  // namespace
}  // namespace stria
