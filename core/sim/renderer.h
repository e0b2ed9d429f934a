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

class Renderer {
 public:
  explicit Renderer(const SimCamera& camera);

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

 private:
  SimCamera camera_;
  // Undistorted normalized (x, y) of every pixel corner: (width + 1) x (height + 1), row-major.
  std::vector<Eigen::Vector2d> corner_rays_;
};

// A scene that does not move, rendered once; laser sheets are then added per frame by
// re-sampling only the pixels near the sheet. This is what makes a 400-frame scan quick.
class StaticScene {
 public:
  StaticScene(const Renderer& renderer, Scene scene);
  const cv::Mat& baseRadiance() const;
  cv::Mat radiance(const LaserSheet& laser) const;

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;  // keeps the scene alive; copies share it
};

}  // namespace stria::sim
