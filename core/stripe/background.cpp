#include "core/stripe/background.h"

#include <stdexcept>

namespace stria {

cv::Mat subtractLaserOff(const cv::Mat& on, const cv::Mat& off, double on_exposure,
                         double off_exposure) {
  if (on.size() != off.size() || on.type() != off.type())
    throw std::invalid_argument("laser-off image differs in size or depth from the laser image");
  if (!(on_exposure > 0) || !(off_exposure > 0))
    throw std::invalid_argument("laser-off subtraction: exposures must be > 0");
  cv::Mat laser;
  if (on_exposure == off_exposure) {
    cv::subtract(on, off, laser);  // saturating: negative differences clip to 0
    return laser;
  }
  cv::Mat on_f, off_f;
  on.convertTo(on_f, CV_32F);
  off.convertTo(off_f, CV_32F, on_exposure / off_exposure);
  cv::Mat diff = cv::max(on_f - off_f, 0.0);
  diff.convertTo(laser, on.type());
  return laser;
}

}  // namespace stria
