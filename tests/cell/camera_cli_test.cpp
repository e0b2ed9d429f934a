// `stria camera list`, `stria camera grab` and `stria bench acquisition` against a real GigE
// Vision camera on loopback: the JSON keys scripts depend on, files on disk, clear errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cell/fake_gige_camera.h"
#include "support/test_support.h"

namespace stria::test {
namespace {
namespace fs = std::filesystem;

class CameraCli : public ::testing::Test {
 protected:
  void SetUp() override { fake_ = std::make_unique<FakeGigeCamera>(tmp_ / "fake.log"); }
  TempDir tmp_{"stria-camera-cli"};
  std::unique_ptr<FakeGigeCamera> fake_;
};

TEST_F(CameraCli, ListFindsTheCamera) {
  const CliResult r = runStria("camera list --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  bool found = false;
  for (const auto& c : j.at("cameras"))
    if (c.at("id") == std::string("aravis:") + kFakeCameraId) {
      found = true;
      EXPECT_EQ(c.at("serial"), "GV01");
      EXPECT_EQ(c.at("backend"), "aravis");
    }
  EXPECT_TRUE(found) << r.out;
  EXPECT_GE(j.at("count").get<int>(), 1);
}

TEST_F(CameraCli, GrabWritesTheFramesAndReports) {
  const fs::path out = tmp_ / "frames";
  const CliResult r = runStria(std::string("camera grab --device aravis:") + kFakeCameraId +
                               " --count 12 --exposure-us 5000 --out " + out.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("frames"), 12);
  // Loss over loopback UDP is asserted by AravisCameraTest; here only that it is reported.
  EXPECT_GE(j.at("dropped").get<int>(), 0);
  EXPECT_GT(j.at("fps").get<double>(), 5.0);
  EXPECT_EQ(j.at("width"), 512);
  EXPECT_EQ(j.at("height"), 512);
  EXPECT_EQ(j.at("pixel_format"), "Mono8");
  for (int i = 0; i < 12; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", i);
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  EXPECT_TRUE(fs::exists(out / "frames.yaml"));
}

TEST_F(CameraCli, BadDeviceAndCountAreClearErrors) {
  const CliResult missing =
      runStria("camera grab --device aravis:NoSuchCam --count 2 --out " + (tmp_ / "x").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("NoSuchCam"), std::string::npos) << missing.err;
  const CliResult zero = runStria(std::string("camera grab --device ") + kFakeCameraId +
                                  " --count 0 --out " + (tmp_ / "y").string());
  EXPECT_EQ(zero.exit_code, 2) << zero.err;
  const CliResult scheme =
      runStria("camera grab --device gige:1 --count 1 --out " + (tmp_ / "z").string());
  EXPECT_NE(scheme.exit_code, 0);
  EXPECT_NE(scheme.err.find("unknown backend"), std::string::npos) << scheme.err;
}

// The benchmark runs and reports both sides; its figures are measurements, not asserted.
TEST_F(CameraCli, BenchAcquisitionReportsStriaAndTheReference) {
  const CliResult r = runStria(std::string("bench acquisition --device ") + kFakeCameraId +
                               " --width 640 --height 480 --frame-rate 50 --seconds 1 --rounds 1"
                               " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"fps", "reference_fps", "ratio", "frames", "dropped", "width", "height",
                          "reference_command", "fps_samples", "reference_fps_samples"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j.at("fps").get<double>(), 0);
  EXPECT_GT(j.at("reference_fps").get<double>(), 0) << j.at("reference_command");
  EXPECT_EQ(j.at("width"), 640);
}

}  // namespace
}  // namespace stria::test
