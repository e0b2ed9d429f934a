#pragma once
// Renders what the virtual camera sees: rays through the distorted lens, nearest surface, its
// printed pattern and Lambertian shading; edge pixels are supersampled so area coverage is
// accurate; then optical blur, shot and read noise and quantisation to the sensor's bit depth.
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "core/sim/rig.h"
#include "core/sim/scene.h"

namespace stria::sim {

// A laser sheet in the camera frame: radiance added at a surface point p is
// power * albedo * cos(incidence) * exp(-dist(p, plane)^2 / (2 sigma^2)).
struct LaserSheet {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit
  double d = 0;                                       // normal . p + d = 0 on the sheet
  Eigen::Vector3d source = Eigen::Vector3d::Zero();   // where the light comes from (incidence)
  double sigma_mm = 0.25;
  double power = 1.0;
};

namespace render {
struct TileGrid;
}

class Renderer {
 public:
  // `threads`: how many threads each frame uses; 0 (the default) follows OpenCV's setting
  // (cv::getNumThreads()). The images do not depend on it.
  explicit Renderer(const SimCamera& camera, int threads = 0);
  void setThreads(int threads) { threads_ = threads; }
  int threads() const;  // the number in use now

  // Noise-free scene radiance (CV_32F, 1 = white surface facing the light), before blur.
  cv::Mat renderRadiance(const Scene& scene, const LaserSheet* laser = nullptr) const;
  // The sensor: blur, exposure, shot and read noise (when `noise`), quantisation.
  // CV_8U for 8-bit cameras, CV_16U otherwise. Deterministic for a given seed.
  // `exposure_scale` multiplies the camera's exposure (laser captures use shorter exposures).
  cv::Mat expose(const cv::Mat& radiance, uint64_t seed, bool noise = true,
                 double exposure_scale = 1.0) const;
  cv::Mat render(const Scene& scene, uint64_t seed, const LaserSheet* laser = nullptr,
                 bool noise = true) const;

  const SimCamera& camera() const { return camera_; }
  const std::vector<Eigen::Vector2d>& cornerRays() const { return corner_rays_; }
  const render::TileGrid& tiles() const { return *tiles_; }

 private:
  SimCamera camera_;
  int threads_ = 0;
  // Undistorted normalized (x, y) of every pixel corner: (width + 1) x (height + 1), row-major.
  std::vector<Eigen::Vector2d> corner_rays_;
  std::shared_ptr<const render::TileGrid> tiles_;  // the image's tiles and their ray bounds
};

// A scene that does not move, rendered once; laser sheets are then added per frame by
// re-sampling only the pixels near the sheet. This is what makes a 400-frame scan quick.
class StaticScene {
 public:
  StaticScene(const Renderer& renderer, Scene scene);
  // The same, reusing what `previous` (rendered by the same renderer) already shows: every image
  // tile whose surfaces did not change (the same surfaces, bit for bit, in the same order) is
  // copied, not rendered again. After a robot move only the tiles the board covers, or covered,
  // are rendered. The result is identical to StaticScene(renderer, scene).
  StaticScene(const Renderer& renderer, Scene scene, const StaticScene& previous);
  // Tiles rendered (not copied from a previous scene) and tiles in all.
  int tilesRendered() const;
  int tilesTotal() const;
  const cv::Mat& baseRadiance() const;
  cv::Mat radiance(const LaserSheet& laser) const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;  // keeps the scene alive; copies share it
};

}  // namespace stria::sim
