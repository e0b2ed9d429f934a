#include "core/stripe/reference_hessian.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdint>

#include "core/stripe/input_check.h"

namespace stria {
namespace {

struct Planes {
  cv::Mat raw, gu, gv, guu, guv, gvv;
};

// Strongest ridge pixel along one line, walked by `at(i) -> (u, v)` for i in [0, n).
template <typename At>
void bestOnLine(const Planes& p, const cv::Mat& mask, int n, double min_peak, At at,
                StripeResult& res) {
  double mx = 0, sum = 0;
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const cv::Point q = at(i);
    if (!mask.empty() && !mask.at<std::uint8_t>(q)) continue;
    const double x = p.raw.at<float>(q);
    mx = std::max(mx, x);
    sum += x;
    ++count;
  }
  if (count == 0 || mx - sum / count < min_peak) return;
  double best = 0;
  cv::Point bq(-1, -1);
  for (int i = 0; i < n; ++i) {
    const cv::Point q = at(i);
    if (!mask.empty() && !mask.at<std::uint8_t>(q)) continue;
    const double a = p.guu.at<float>(q), b = p.guv.at<float>(q), c = p.gvv.at<float>(q);
    const double l = 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + b * b);
    if (l < best) best = l, bq = q;
  }
  if (bq.x < 0) return;
  const double a = p.guu.at<float>(bq), b = p.guv.at<float>(bq), c = p.gvv.at<float>(bq);
  double nu = b, nv = best - a;
  if (nu * nu + nv * nv < 1e-12) nu = best - c, nv = b;
  const double nn = std::sqrt(nu * nu + nv * nv);
  if (nn < 1e-12) return;
  nu /= nn;
  nv /= nn;
  const double t = -(p.gu.at<float>(bq) * nu + p.gv.at<float>(bq) * nv) / best;
  StripePoint pt;
  pt.u = bq.x + t * nu;
  pt.v = bq.y + t * nv;
  pt.peak = p.raw.at<float>(bq);
  pt.quality = -best;
  res.points.push_back(pt);
}

}  // namespace

StripeResult extractStripeReferenceHessian(const cv::Mat& image, const StripeOptions& options) {
  const cv::Rect roi =
      stripe_internal::checkStripeInput(image, options, "extractStripeReferenceHessian");
  StripeResult res;
  res.direction_used = options.direction == ScanDirection::Auto
                           ? estimateStripeDirection(image, options)
                           : options.direction;
  Planes p;
  image.convertTo(p.raw, CV_32F);
  cv::Mat smooth;
  cv::GaussianBlur(p.raw, smooth, cv::Size(0, 0), options.sigma_px);
  cv::Sobel(smooth, p.gu, CV_32F, 1, 0, 3, 1.0 / 8);
  cv::Sobel(smooth, p.gv, CV_32F, 0, 1, 3, 1.0 / 8);
  cv::Sobel(smooth, p.guu, CV_32F, 2, 0, 3, 1.0 / 4);
  cv::Sobel(smooth, p.guv, CV_32F, 1, 1, 3, 1.0 / 4);
  cv::Sobel(smooth, p.gvv, CV_32F, 0, 2, 3, 1.0 / 4);
  if (res.direction_used == ScanDirection::Rows) {
    for (int v = roi.y; v < roi.y + roi.height; ++v)
      bestOnLine(
          p, options.mask, roi.width, options.min_peak,
          [&](int i) { return cv::Point(roi.x + i, v); }, res);
  } else {
    for (int u = roi.x; u < roi.x + roi.width; ++u)
      bestOnLine(
          p, options.mask, roi.height, options.min_peak,
          [&](int i) { return cv::Point(u, roi.y + i); }, res);
  }
  return res;
}

}  // namespace stria
