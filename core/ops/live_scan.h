#pragma once
// A scan processed while it is captured: each frame becomes its row of the organized cloud as it
// arrives, so a viewer can show the cloud growing. The same per-frame processing as
// `stria scan` (laser-off subtraction, stripe centres, Eq. 4), so the finished cloud equals what
// scanSession() gives for the same frames.
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "core/io/calibration_file.h"
#include "core/scan/cloud.h"
#include "core/stripe/stripe.h"

namespace stria::ops {

class LiveScan {
 public:
  // Needs the camera and galvo sections; `frame` "base" also needs an eye-to-hand section.
  // Throws std::runtime_error naming what is missing.
  LiveScan(const RigCalibration& calibration, int steps, std::string frame = "cam",
           StripeOptions stripe = {});
  // The background frame and the relative exposure it was taken with.
  void setLaserOff(const cv::Mat& image, double laser_off_exposure);
  // Frame `row` (0-based) at `voltage`. The first frame fixes the scan direction when the
  // stripe options leave it on Auto.
  void addFrame(int row, double voltage, const cv::Mat& image, double exposure);
  const OrganizedCloud& cloud() const { return cloud_; }

 private:
  RigCalibration calibration_;
  int steps_;
  std::string frame_;
  StripeOptions stripe_;
  cv::Mat laser_off_;
  double laser_off_exposure_ = 1.0;
  OrganizedCloud cloud_;
};

}  // namespace stria::ops
