#include "core/ops/bench_detect.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "core/camera/detect.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/view_plan.h"

namespace stria::ops {

namespace {

using Clock = std::chrono::steady_clock;

// RMS distance of the found corners to their nearest true corner (the detectors may number the
// board from either end).
double rmsToTruth(const std::vector<cv::Point2f>& found, const std::vector<cv::Point2f>& truth) {
  double sum = 0;
  for (const auto& p : found) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : truth) best = std::min(best, static_cast<double>(cv::norm(p - t)));
    sum += best * best;
  }
  return std::sqrt(sum / static_cast<double>(found.size()));
}

// OpenCV's classic pipeline as its calibration tutorial runs it.
bool referenceDetect(const cv::Mat& gray, const BoardSpec& board, std::vector<cv::Point2f>* pts) {
  if (!cv::findChessboardCorners(gray, board.patternSize(), *pts)) return false;
  cv::cornerSubPix(gray, *pts, cv::Size(11, 11), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.1));
  return true;
}

}  // namespace

void DetectBenchOptions::check() const {
  if (images < 1) throw std::invalid_argument("bench detect: images must be >= 1");
  if (width < 320 || height < 240)
    throw std::invalid_argument("bench detect: the image must be at least 320x240");
  if (BoardSpec::parse(board).type != BoardType::Chessboard)
    throw std::invalid_argument("bench detect: the board must be a chessboard (" + board + ")");
}

DetectBenchResult measureDetectSpeed(const DetectBenchOptions& o) {
  o.check();
  sim::Rig rig = sim::builtinPaperRig();
  rig.board.spec = BoardSpec::parse(o.board);
  CameraModel& cam = rig.camera.model;
  cam.width = o.width;
  cam.height = o.height;
  cam.fx = cam.fy = 1400.0 * o.width / 1928;  // a 8 mm lens on 5.86 um pixels at 1928x1208
  cam.cx = (o.width - 1) / 2.0 + 3.1;
  cam.cy = (o.height - 1) / 2.0 - 2.4;
  cam.dist = {-0.11, 0.09, 0.0003, -0.0002, 0};
  // Distances at which the board fills 65-85 % of the image width, tilts up to 30 degrees.
  const BoardSpec& spec = rig.board.spec;
  const double board_w = (spec.cols + 1) * spec.spacing_mm + 2 * rig.board.margin_mm;
  const double fill = cam.fx * board_w / o.width;
  sim::BoardViewPlanOptions plan;
  plan.views = o.images;
  plan.min_distance_mm = fill / 0.85;
  plan.max_distance_mm = fill / 0.65;
  plan.min_tilt_deg = 5;
  plan.max_tilt_deg = 30;
  plan.seed = 7;
  const auto poses = sim::planBoardViews(rig, plan, {});
  const sim::Renderer renderer(rig.camera);
  const auto object = spec.objectPoints();
  std::vector<cv::Mat> images;
  std::vector<std::vector<cv::Point2f>> truth;
  for (size_t k = 0; k < poses.size(); ++k) {
    sim::Scene scene;
    scene.surfaces.push_back(sim::boardSurface(rig.board, poses[k]));
    images.push_back(renderer.render(scene, 900 + k));
    std::vector<cv::Point2f> t;
    for (const auto& p : object) {
      const Eigen::Vector2d uv = cam.project(poses[k] * Eigen::Vector3d(p.x, p.y, p.z));
      t.emplace_back(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
    }
    truth.push_back(std::move(t));
  }

  DetectBenchResult r;
  r.images = static_cast<int>(images.size());
  // Each image through each detector `kRepeats` times, alternating, and the fastest run of each
  // counted: the least disturbed by other work on the machine.
  constexpr int kRepeats = 3;
  std::vector<Detection> found(images.size());
  std::vector<std::vector<cv::Point2f>> ref(images.size());
  std::vector<bool> ref_found(images.size());
  double stria_s = 0, ref_s = 0;
  for (size_t k = 0; k < images.size(); ++k) {
    double best = std::numeric_limits<double>::infinity(), ref_best = best;
    for (int rep = 0; rep < kRepeats; ++rep) {
      const auto t0 = Clock::now();
      found[k] = detectBoard(images[k], spec);
      const auto t1 = Clock::now();
      ref[k].clear();
      ref_found[k] = referenceDetect(toGray8(images[k]), spec, &ref[k]);
      const auto t2 = Clock::now();
      best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
      ref_best = std::min(ref_best, std::chrono::duration<double>(t2 - t1).count());
    }
    stria_s += best;
    ref_s += ref_best;
  }
  double sum2 = 0, ref_sum2 = 0;
  for (size_t k = 0; k < images.size(); ++k) {
    if (found[k].found) {
      ++r.found;
      const double e = rmsToTruth(found[k].points, truth[k]);
      sum2 += e * e;
      r.method = found[k].method;
    }
    if (ref_found[k]) {
      ++r.reference_found;
      const double e = rmsToTruth(ref[k], truth[k]);
      ref_sum2 += e * e;
    }
  }
  r.seconds_per_image = stria_s / r.images;
  r.reference_seconds_per_image = ref_s / r.images;
  r.ratio = r.seconds_per_image / r.reference_seconds_per_image;
  r.rms_px = r.found > 0 ? std::sqrt(sum2 / r.found) : 0;
  r.reference_rms_px = r.reference_found > 0 ? std::sqrt(ref_sum2 / r.reference_found) : 0;
  return r;
}

}  // namespace stria::ops
