// Stria's Aravis backend against a real GigE Vision camera on loopback (Aravis's simulator):
// discovery, opening by id / IP / serial, features, streaming without loss, trigger modes,
// region of interest, and reconnecting after the camera goes away.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "cell/fake_gige_camera.h"
#include "core/devices/aravis_camera.h"
#include "core/devices/camera_factory.h"
#include "support/expect_throw.h"

namespace stria::devices {
namespace {

using test::errorOf;
using test::expectThrowWith;
using test::FakeGigeCamera;
using test::kFakeCameraId;

class AravisCameraTest : public ::testing::Test {
 protected:
  void SetUp() override {
    log_ = std::filesystem::temp_directory_path() /
           ("stria_fake_gv_" + std::to_string(::getpid()) + ".log");
    fake_ = std::make_unique<FakeGigeCamera>(log_);
  }
  void TearDown() override { fake_.reset(); }
  std::filesystem::path log_;
  std::unique_ptr<FakeGigeCamera> fake_;
};

TEST_F(AravisCameraTest, ListsTheFakeCamera) {
  bool found = false;
  for (const auto& c : listCameras())
    if (c.id == std::string("aravis:") + kFakeCameraId) {
      found = true;
      EXPECT_EQ(c.serial, "GV01");
      EXPECT_EQ(c.address, "127.0.0.1");
      EXPECT_EQ(c.protocol, "GigEVision");
    }
  EXPECT_TRUE(found);
}

TEST_F(AravisCameraTest, OpensByIdAddressAndSerial) {
  for (const std::string& device :
       {std::string(kFakeCameraId), std::string("127.0.0.1"), std::string("GV01")}) {
    SCOPED_TRACE(device);
    AravisCamera camera(device);
    EXPECT_NE(camera.description().find("Fake"), std::string::npos) << camera.description();
    EXPECT_EQ(camera.size(), cv::Size(512, 512));
    EXPECT_EQ(camera.bitDepth(), 8);
    EXPECT_EQ(camera.pixelFormat(), "Mono8");
  }
  auto through_factory = openCamera(std::string("aravis:") + kFakeCameraId);
  EXPECT_EQ(through_factory->size(), cv::Size(512, 512));
}

TEST_F(AravisCameraTest, UnknownCameraNamesItAndWhatIsThere) {
  const std::string message = errorOf([] { AravisCamera camera("NoSuchCamera-42"); });
  EXPECT_NE(message.find("NoSuchCamera-42"), std::string::npos) << message;
  EXPECT_NE(message.find(kFakeCameraId), std::string::npos) << message;
}

TEST_F(AravisCameraTest, SetsExposureGainAndFeaturesByName) {
  AravisCamera camera(kFakeCameraId);
  camera.setExposureUs(20000);
  EXPECT_NEAR(camera.exposureUs(), 20000, 1);
  camera.setGainDb(3);
  EXPECT_NEAR(camera.gainDb(), 3, 1e-9);
  expectThrowWith<DeviceError>([&] { camera.setExposureUs(1e9); }, "outside");
  expectThrowWith<DeviceError>([&] { camera.setGainDb(99); }, "outside");
  // The fake camera names it ExposureTimeAbs; the SFNC name works through the alias.
  camera.setFeature("ExposureTime", "15000");
  EXPECT_NEAR(camera.exposureUs(), 15000, 1);
  EXPECT_EQ(camera.feature("Width"), "512");
  expectThrowWith<DeviceError>([&] { camera.setFeature("NoSuchFeature", "1"); }, "NoSuchFeature");
  const Frame frame = camera.grab();
  EXPECT_NEAR(frame.exposure_us, 15000, 1);
  EXPECT_NEAR(frame.gain_db, 3, 1e-9);
  EXPECT_EQ(frame.pixel_format, "Mono8");
}

TEST_F(AravisCameraTest, StreamsHundredFramesWithoutLossAtItsFrameRate) {
  AravisOptions options;
  options.trigger = TriggerMode::FreeRun;
  AravisCamera camera(kFakeCameraId, options);
  ASSERT_EQ(camera.triggerMode(), TriggerMode::FreeRun);
  std::vector<uint64_t> stamps;
  for (int i = 0; i < 100; ++i) {
    const Frame frame = camera.grab(2000);
    ASSERT_EQ(frame.image.size(), cv::Size(512, 512));
    stamps.push_back(frame.device_timestamp_ns);
  }
  // The simulator runs at 25 frames/s: consecutive frames are one period apart. The simulator
  // shares the machine's cores with the tests running beside it, so it may send a frame late now
  // and then (seen once in CI: one 140 ms gap); a receiver losing frames would show as many long
  // gaps and as failures or underruns below.
  std::vector<double> gaps;
  for (size_t i = 1; i < stamps.size(); ++i) gaps.push_back((stamps[i] - stamps[i - 1]) / 1e6);
  const auto late = std::count_if(gaps.begin(), gaps.end(), [](double g) { return g >= 60.0; });
  std::sort(gaps.begin(), gaps.end());
  EXPECT_NEAR(gaps[gaps.size() / 2], 40.0, 4.0);
  EXPECT_LE(late, 2) << "gaps of 60 ms or more: frames lost; longest " << gaps.back() << " ms";
  const auto stats = camera.statistics();
  EXPECT_EQ(stats.failures, 0u);
  EXPECT_EQ(stats.underruns, 0u);
  EXPECT_GE(stats.completed, 100u);
}

TEST_F(AravisCameraTest, SoftwareTriggerGivesOneFreshFramePerGrab) {
  AravisCamera camera(kFakeCameraId);
  ASSERT_EQ(camera.triggerMode(), TriggerMode::Software);
  std::set<uint64_t> device_stamps;
  uint64_t previous = 0;
  for (int i = 0; i < 10; ++i) {
    const Frame frame = camera.grab(2000);
    EXPECT_GT(frame.device_timestamp_ns, previous);
    previous = frame.device_timestamp_ns;
    device_stamps.insert(frame.device_timestamp_ns);
  }
  EXPECT_EQ(device_stamps.size(), 10u);
  // Nothing streams between grabs.
  EXPECT_LE(camera.statistics().completed, 11u);
}

TEST_F(AravisCameraTest, RegionOfInterestChangesTheFrame) {
  AravisCamera camera(kFakeCameraId);
  camera.setRoi({0, 0, 256, 128});
  EXPECT_EQ(camera.size(), cv::Size(256, 128));
  EXPECT_EQ(camera.grab().image.size(), cv::Size(256, 128));
}

TEST_F(AravisCameraTest, ReconnectsAfterTheCameraRestarts) {
  AravisCamera camera(kFakeCameraId);
  camera.setExposureUs(12000);
  ASSERT_FALSE(camera.grab().image.empty());
  fake_->stop();
  fake_->start();
  const Frame frame = camera.grab(3000);
  EXPECT_EQ(frame.image.size(), cv::Size(512, 512));
  EXPECT_EQ(camera.statistics().reconnects, 1);
  EXPECT_NEAR(camera.exposureUs(), 12000, 1) << "settings are re-applied after a reconnect";
}

TEST_F(AravisCameraTest, LostCameraIsAClearError) {
  AravisCamera camera(kFakeCameraId);
  ASSERT_FALSE(camera.grab().image.empty());
  fake_->stop();
  const std::string message = errorOf([&] { camera.grab(1000); });
  EXPECT_NE(message.find("lost"), std::string::npos) << message;
  EXPECT_NE(message.find("GV01"), std::string::npos) << message;
  // Back again: the next grab reconnects.
  fake_->start();
  EXPECT_FALSE(camera.grab(3000).image.empty());
}

}  // namespace
}  // namespace stria::devices
