#include "core/ops/bench_scan.h"

#include <chrono>
#include <opencv2/core/utility.hpp>

#include "core/galvo/galvo_model.h"
#include "core/scan/scan_processor.h"
#include "core/stripe/stripe_bench.h"

namespace stria::ops {

ScanBenchResult measureScanSpeed(int width, int height, int count) {
  // A plausible camera and galvo: 12 mm lens on 5.3 um pixels, galvo 250 mm to the side.
  CameraModel camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 2268.5;
  camera.cx = (width - 1) / 2.0;
  camera.cy = (height - 1) / 2.0;
  camera.dist = {-0.118, 0.171, 0.0004, -0.0003, 0};
  GalvoModel galvo;
  galvo.T_cam_galvo.linear() << 0, -0.964, -0.267, 1, 0, 0, 0, -0.267, 0.964;  // x = axis
  galvo.T_cam_galvo.linear() = orthonormalize(galvo.T_cam_galvo.linear());
  galvo.T_cam_galvo.translation() << 250, 0, 0;
  galvo.phi_coeffs = {0, 0.0524};
  const cv::Mat image = makeStripeBenchFrame(width, height);
  std::vector<ScanFrame> frames;
  for (int i = 0; i < count; ++i) frames.push_back({image, -5.0 + 10.0 * i / count});
  StripeOptions stripe = stripeBenchOptions();
  stripe.direction = ScanDirection::Rows;
  processScanFrames({frames.front()}, camera, galvo, stripe);  // warm up
  const auto t0 = std::chrono::steady_clock::now();
  const OrganizedCloud cloud = processScanFrames(frames, camera, galvo, stripe);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ScanBenchResult r;
  r.fps = count / s;
  r.width = width;
  r.height = height;
  r.frames = count;
  r.threads = cv::getNumThreads();
  r.valid_fraction = static_cast<double>(cloud.validCount()) / cloud.size();
  return r;
}

}  // namespace stria::ops
