#include "core/stripe/input_check.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stria {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("StripeOptions: " + what);
}

bool finite(double x) { return std::isfinite(x); }

std::string rectText(const cv::Rect& r) {
  return "(x " + std::to_string(r.x) + ", y " + std::to_string(r.y) + ", " +
         std::to_string(r.width) + " x " + std::to_string(r.height) + ")";
}

}  // namespace

void StripeOptions::check() const {
  if (method != StripeMethod::Steger && method != StripeMethod::Gravity)
    fail("method is not a StripeMethod value");
  if (direction != ScanDirection::Rows && direction != ScanDirection::Cols &&
      direction != ScanDirection::Auto)
    fail("direction is not a ScanDirection value");
  if (!finite(sigma_px) || sigma_px < 0.5 || sigma_px > 10)
    fail("sigma_px must be in [0.5, 10] px (got " + std::to_string(sigma_px) + ")");
  if (!finite(min_peak) || min_peak < 0)
    fail("min_peak must be >= 0 DN (got " + std::to_string(min_peak) + ")");
  if (!finite(min_peak_sigmas) || min_peak_sigmas < 0)
    fail("min_peak_sigmas must be >= 0 (got " + std::to_string(min_peak_sigmas) + ")");
  if (!finite(min_width_px) || min_width_px < 0)
    fail("min_width_px must be >= 0 px (got " + std::to_string(min_width_px) + ")");
  if (!finite(max_width_px) || max_width_px <= min_width_px || max_width_px > 1000)
    fail("max_width_px must be in (min_width_px, 1000] px (got " + std::to_string(max_width_px) +
         ")");
  if (roi.x < 0 || roi.y < 0 || roi.width < 0 || roi.height < 0)
    fail("roi " + rectText(roi) + " has a negative field");
  if (!mask.empty() && mask.type() != CV_8UC1) fail("mask must be CV_8UC1 (nonzero = allowed)");
  if (!finite(max_jump_px) || max_jump_px <= 0)
    fail("max_jump_px must be > 0 px (got " + std::to_string(max_jump_px) + ")");
}

namespace stripe_internal {

cv::Rect checkStripeInput(const cv::Mat& image, const StripeOptions& options, const char* where) {
  options.check();
  const std::string w = where;
  if (image.empty()) throw std::invalid_argument(w + ": image is empty");
  if (image.type() != CV_8UC1 && image.type() != CV_16UC1)
    throw std::invalid_argument(w + ": image must be CV_8UC1 or CV_16UC1 (got type " +
                                std::to_string(image.type()) + ", " +
                                std::to_string(image.channels()) + " channel(s))");
  const cv::Rect whole(0, 0, image.cols, image.rows);
  if (!options.mask.empty() && options.mask.size() != image.size())
    throw std::invalid_argument(w + ": StripeOptions.mask is " + std::to_string(options.mask.cols) +
                                " x " + std::to_string(options.mask.rows) + ", image is " +
                                std::to_string(image.cols) + " x " + std::to_string(image.rows));
  if (options.roi.empty()) return whole;
  if ((options.roi & whole) != options.roi)
    throw std::invalid_argument(w + ": StripeOptions.roi " + rectText(options.roi) +
                                " is outside the " + std::to_string(image.cols) + " x " +
                                std::to_string(image.rows) + " image");
  return options.roi;
}

}  // namespace stripe_internal
}  // namespace stria
