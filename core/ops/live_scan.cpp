#include "core/ops/live_scan.h"

#include <stdexcept>

#include "core/scan/scan_processor.h"
#include "core/stripe/background.h"

namespace stria::ops {

LiveScan::LiveScan(const RigCalibration& calibration, int steps, std::string frame,
                   StripeOptions stripe)
    : calibration_(calibration), steps_(steps), frame_(std::move(frame)), stripe_(stripe) {
  if (!calibration_.camera)
    throw std::runtime_error("live scan: the calibration has no camera section");
  if (!calibration_.galvo)
    throw std::runtime_error(
        "live scan: the calibration has no galvo section; calibrate the galvo first");
  if (frame_ != "cam" && frame_ != "base")
    throw std::invalid_argument("live scan: frame must be cam or base (got '" + frame_ + "')");
  if (frame_ == "base" && !(calibration_.handeye && calibration_.handeye->eyeToHand()))
    throw std::runtime_error("live scan: a base-frame cloud needs an eye-to-hand calibration");
  if (steps_ < 1) throw std::invalid_argument("live scan: steps must be >= 1");
  stripe_.check();
}

void LiveScan::setLaserOff(const cv::Mat& image, double laser_off_exposure) {
  laser_off_ = image.clone();
  laser_off_exposure_ = laser_off_exposure;
}

void LiveScan::addFrame(int row, double voltage, const cv::Mat& image, double exposure) {
  if (row < 0 || row >= steps_)
    throw std::out_of_range("live scan: frame " + std::to_string(row) + " is outside 0.." +
                            std::to_string(steps_ - 1));
  if (cloud_.width == 0) {
    if (stripe_.direction == ScanDirection::Auto)
      stripe_.direction = estimateStripeDirection(image, stripe_);
    const int width = stripe_.direction == ScanDirection::Rows ? image.rows : image.cols;
    cloud_ = OrganizedCloud(width, steps_, "cam");
  }
  cv::Mat frame = image;
  if (!laser_off_.empty())
    frame = subtractLaserOff(image, laser_off_, exposure, laser_off_exposure_);
  if (frame_ == "cam") {
    processScanFrame({frame, voltage}, calibration_.camera->model, calibration_.galvo->model,
                     stripe_, row, &cloud_);
  } else {
    OrganizedCloud row_cloud(cloud_.width, 1, "cam");
    processScanFrame({frame, voltage}, calibration_.camera->model, calibration_.galvo->model,
                     stripe_, 0, &row_cloud);
    const OrganizedCloud in_base = transformCloud(row_cloud, calibration_.handeye->X, "base");
    for (int c = 0; c < cloud_.width; ++c) {
      const size_t i = cloud_.index(row, c);
      cloud_.xyz[i] = in_base.xyz[c];
      cloud_.intensity[i] = in_base.intensity[c];
      cloud_.quality[i] = in_base.quality[c];
    }
    cloud_.frame = "base";
  }
}

}  // namespace stria::ops
