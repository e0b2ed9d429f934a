#include "core/scan/scan_processor.h"

#include <atomic>
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <stdexcept>

namespace stria {

namespace {

void processWithPlane(const ScanFrame& frame, const CameraModel& camera, const Plane& plane,
                      const StripeOptions& stripe, int row, OrganizedCloud* cloud) {
  const StripeResult r = extractStripe(frame.image, stripe);
  const bool rows = r.direction_used == ScanDirection::Rows;
  for (const StripePoint& p : r.points) {
    // The scan line this centre belongs to: its image row (or column).
    const int col = static_cast<int>(std::lround(rows ? p.v : p.u));
    if (col < 0 || col >= cloud->width) continue;
    const size_t i = cloud->index(row, col);
    if (cloud->valid(i)) continue;  // one centre per line
    const Eigen::Vector3d ray = camera.ray({p.u, p.v});
    const double denom = plane.normal.dot(ray);
    if (std::abs(denom) < 1e-9) continue;
    const double t = -plane.d / denom;
    if (!(t > 0)) continue;
    cloud->xyz[i] = (t * ray).cast<float>();
    cloud->intensity[i] = static_cast<float>(p.peak);
    cloud->quality[i] = static_cast<float>(p.quality);
  }
}

// `planeOf(frame)` gives each frame's laser plane.
template <class PlaneOf>
OrganizedCloud processFrames(const std::vector<ScanFrame>& frames, const CameraModel& camera,
                             const PlaneOf& planeOf, StripeOptions stripe,
                             const Progress& progress) {
  if (frames.empty()) throw std::invalid_argument("scan: no frames");
  if (stripe.direction == ScanDirection::Auto)
    stripe.direction = estimateStripeDirection(frames.front().image, stripe);
  const int width = stripe.direction == ScanDirection::Rows ? frames.front().image.rows
                                                            : frames.front().image.cols;
  for (size_t k = 0; k < frames.size(); ++k)
    if (frames[k].image.size() != frames.front().image.size())
      throw std::invalid_argument("scan: frame " + std::to_string(k) + " differs in size");
  OrganizedCloud cloud(width, static_cast<int>(frames.size()), "cam");
  std::atomic<int> done{0};
  cv::parallel_for_(cv::Range(0, static_cast<int>(frames.size())), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) {
      processWithPlane(frames[k], camera, planeOf(frames[k]), stripe, k, &cloud);
      ++done;
    }
  });
  // Progress is reported from the calling thread only (callers may touch a GUI from it).
  reportProgress(progress, static_cast<double>(done) / frames.size(), "scan frames processed");
  return cloud;
}

}  // namespace

void processScanFrame(const ScanFrame& frame, const CameraModel& camera, const GalvoModel& galvo,
                      const StripeOptions& stripe, int row, OrganizedCloud* cloud) {
  processWithPlane(frame, camera, galvo.planeAt(frame.voltage), stripe, row, cloud);
}

OrganizedCloud processScanFrames(const std::vector<ScanFrame>& frames, const CameraModel& camera,
                                 const GalvoModel& galvo, StripeOptions stripe,
                                 const Progress& progress) {
  if (frames.empty()) throw std::invalid_argument("scan: no frames");
  galvo.check();
  return processFrames(
      frames, camera, [&](const ScanFrame& f) { return galvo.planeAt(f.voltage); }, stripe,
      progress);
}

OrganizedCloud processScanFrames(const std::vector<ScanFrame>& frames, const CameraModel& camera,
                                 const Plane& laser, StripeOptions stripe,
                                 const Progress& progress) {
  if (!laser.normal.allFinite() || !std::isfinite(laser.d) ||
      std::abs(laser.normal.norm() - 1) > 1e-6)
    throw std::invalid_argument("scan: the fixed laser plane needs a unit normal and a finite d");
  return processFrames(
      frames, camera, [&](const ScanFrame&) { return laser; }, stripe, progress);
}

OrganizedCloud processScanFrames(const std::vector<ScanFrame>& frames, const CameraModel& camera,
                                 const std::function<Plane(double voltage)>& plane_at,
                                 StripeOptions stripe, const Progress& progress) {
  if (frames.empty()) throw std::invalid_argument("scan: no frames");
  return processFrames(
      frames, camera, [&](const ScanFrame& f) { return plane_at(f.voltage); }, stripe, progress);
}

}  // namespace stria
