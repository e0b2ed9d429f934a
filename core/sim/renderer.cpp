#include "core/sim/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace stria::sim {
namespace {

constexpr double kBackgroundRadiance = 0.02;
// Samples per pixel side for the laser term on pixels inside one surface region.
constexpr int kLaserSamples = 4;

// A surface with everything the inner loop needs precomputed.
struct PreparedSurface {
  const Surface* surface;
  Eigen::Vector3d normal, origin;  // camera frame
  double n_dot_o;
  Eigen::Matrix<double, 2, 3> to_local;  // first two rows of R^T
  std::vector<Eigen::Vector3d> edges;    // a x + b y + c >= 0 inside
  bool circles;
};

struct Hit {
  int surface = -1;  // -1: nothing hit
  double x = 0, y = 0, t = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

std::vector<PreparedSurface> prepare(const Scene& scene) {
  std::vector<PreparedSurface> out;
  for (const Surface& s : scene.surfaces) {
    PreparedSurface p;
    p.surface = &s;
    p.normal = s.T_cam_surface.linear().col(2);
    p.origin = s.T_cam_surface.translation();
    p.n_dot_o = p.normal.dot(p.origin);
    p.to_local = s.T_cam_surface.linear().transpose().topRows<2>();
    const size_t n = s.polygon.size();
    // Orientation-independent inside test: make every edge face the centroid.
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const auto& v : s.polygon) centroid += v;
    centroid /= static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = s.polygon[i], b = s.polygon[(i + 1) % n];
      Eigen::Vector3d e(-(b.y() - a.y()), b.x() - a.x(), 0);
      e.z() = -(e.x() * a.x() + e.y() * a.y());
      if (e.x() * centroid.x() + e.y() * centroid.y() + e.z() < 0) e = -e;
      p.edges.push_back(e);
    }
    p.circles = s.pattern == Pattern::Circles || s.pattern == Pattern::AsymmetricCircles;
    out.push_back(std::move(p));
  }
  return out;
}

inline bool intersect(const PreparedSurface& s, const Eigen::Vector3d& ray, Hit* hit) {
  const double denom = s.normal.dot(ray);
  if (std::abs(denom) < 1e-12) return false;
  const double t = s.n_dot_o / denom;
  if (t <= 0) return false;
  const Eigen::Vector3d p = t * ray;
  const Eigen::Vector2d l = s.to_local * (p - s.origin);
  for (const auto& e : s.edges)
    if (e.x() * l.x() + e.y() * l.y() + e.z() < 0) return false;
  hit->x = l.x();
  hit->y = l.y();
  hit->t = t;
  hit->point = p;
  return true;
}

Hit nearestHit(const std::vector<PreparedSurface>& surfaces, const Eigen::Vector3d& ray) {
  Hit best;
  best.t = std::numeric_limits<double>::infinity();
  Hit h;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    if (intersect(surfaces[i], ray, &h) && h.t < best.t) {
      best = h;
      best.surface = static_cast<int>(i);
    }
  }
  if (best.surface < 0) best.t = 0;
  return best;
}

// True when another surface lies between the hit point and the laser's (virtual) source.
bool shadowed(const std::vector<PreparedSurface>& surfaces, const Hit& hit,
              const Eigen::Vector3d& source) {
  const Eigen::Vector3d dir = source - hit.point;
  const double length = dir.norm();
  const Eigen::Vector3d u = dir / length;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    if (static_cast<int>(i) == hit.surface) continue;
    const PreparedSurface& s = surfaces[i];
    const double denom = s.normal.dot(u);
    if (std::abs(denom) < 1e-12) continue;
    const double t = (s.n_dot_o - s.normal.dot(hit.point)) / denom;
    if (t <= 1e-6 || t >= length) continue;
    const Eigen::Vector2d l = s.to_local * (hit.point + t * u - s.origin);
    bool inside = true;
    for (const auto& e : s.edges) inside = inside && e.x() * l.x() + e.y() * l.y() + e.z() >= 0;
    if (inside) return true;
  }
  return false;
}

double baseShade(const std::vector<PreparedSurface>& surfaces, const Hit& hit,
                 const Eigen::Vector3d& ray, double ambient) {
  if (hit.surface < 0) return kBackgroundRadiance;
  const PreparedSurface& s = surfaces[static_cast<size_t>(hit.surface)];
  const double albedo = patternRegion(*s.surface, hit.x, hit.y).albedo;
  // Light along the line of sight (a ring light at the lens), so shading is the view cosine.
  const double cos_view = std::abs(s.normal.dot(ray)) / ray.norm();
  return albedo * (ambient + (1 - ambient) * cos_view);
}

double laserShade(const std::vector<PreparedSurface>& surfaces, const Hit& hit,
                  const LaserSheet& laser) {
  if (hit.surface < 0) return 0;
  const double z = (laser.normal.dot(hit.point) + laser.d) / laser.sigma_mm;
  if (z * z >= 60 || shadowed(surfaces, hit, laser.source)) return 0;
  const PreparedSurface& s = surfaces[static_cast<size_t>(hit.surface)];
  const double albedo = patternRegion(*s.surface, hit.x, hit.y).albedo;
  const double cos_in = std::abs(s.normal.dot((laser.source - hit.point).normalized()));
  return laser.power * albedo * cos_in * std::exp(-0.5 * z * z);
}

// Ray through fractional position (a, b) of a pixel, bilinear between its corner rays (the
// distortion is smooth enough that this is exact to ~1e-6 px).
inline Eigen::Vector3d pixelRay(const Eigen::Vector2d& r00, const Eigen::Vector2d& r10,
                                const Eigen::Vector2d& r01, const Eigen::Vector2d& r11, double a,
                                double b) {
  const Eigen::Vector2d xy = (1 - b) * ((1 - a) * r00 + a * r10) + b * ((1 - a) * r01 + a * r11);
  return {xy.x(), xy.y(), 1.0};
}

}  // namespace

Renderer::Renderer(const SimCamera& camera) : camera_(camera) {
  camera_.model.check();
  const int W = camera_.model.width, H = camera_.model.height;
  corner_rays_.resize(static_cast<size_t>(W + 1) * (H + 1));
  cv::parallel_for_(cv::Range(0, H + 1), [&](const cv::Range& r) {
    for (int j = r.start; j < r.end; ++j)
      for (int i = 0; i <= W; ++i)
        corner_rays_[static_cast<size_t>(j) * (W + 1) + i] =
            camera_.model.undistortToNormalized({i - 0.5, j - 0.5});
  });
}

struct StaticScene::Impl {
  const Renderer* renderer;
  Scene scene;
  std::vector<PreparedSurface> surfaces;
  cv::Mat base;  // CV_32F radiance without laser
  // Per pixel: what its centre sees and how large its footprint is, to find laser pixels fast.
  std::vector<Eigen::Vector3f> centre_point;
  std::vector<int16_t> centre_surface;
  std::vector<float> footprint_mm;
};

StaticScene::StaticScene(const Renderer& renderer, Scene scene) : impl_(std::make_shared<Impl>()) {
  Impl& m = *impl_;
  m.renderer = &renderer;
  m.scene = std::move(scene);
  m.surfaces = prepare(m.scene);
  if (m.surfaces.size() > 32000) throw std::invalid_argument("scene: too many surfaces");
  const SimCamera& cam = renderer.camera();
  const int W = cam.model.width, H = cam.model.height;
  const int N = cam.edge_samples;
  const double ambient = cam.ambient;
  const auto& rays = renderer.cornerRays();
  const auto& surfaces = m.surfaces;
  m.base.create(H, W, CV_32F);
  m.centre_point.resize(static_cast<size_t>(W) * H);
  m.centre_surface.resize(static_cast<size_t>(W) * H);
  m.footprint_mm.resize(static_cast<size_t>(W) * H);
  cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& rows) {
    struct Corner {
      Hit hit;
      int64_t region;
    };
    auto cornerAt = [&](int i, int j) {
      const Eigen::Vector2d& xy = rays[static_cast<size_t>(j) * (W + 1) + i];
      Corner c;
      c.hit = nearestHit(surfaces, Eigen::Vector3d(xy.x(), xy.y(), 1.0));
      c.region = c.hit.surface < 0
                     ? -1
                     : patternRegion(*surfaces[static_cast<size_t>(c.hit.surface)].surface, c.hit.x,
                                     c.hit.y)
                           .id;
      return c;
    };
    std::vector<Corner> top(W + 1), bottom(W + 1);
    for (int i = 0; i <= W; ++i) top[i] = cornerAt(i, rows.start);
    for (int j = rows.start; j < rows.end; ++j) {
      for (int i = 0; i <= W; ++i) bottom[i] = cornerAt(i, j + 1);
      float* row = m.base.ptr<float>(j);
      const Eigen::Vector2d* ray_top = &rays[static_cast<size_t>(j) * (W + 1)];
      const Eigen::Vector2d* ray_bottom = ray_top + (W + 1);
      for (int i = 0; i < W; ++i) {
        const Corner* c[4] = {&top[i], &top[i + 1], &bottom[i], &bottom[i + 1]};
        const size_t pixel = static_cast<size_t>(j) * W + i;
        bool uniform = true;
        for (int k = 1; k < 4 && uniform; ++k)
          uniform = c[k]->hit.surface == c[0]->hit.surface && c[k]->region == c[0]->region;
        const int s = c[0]->hit.surface;
        // Footprint: how far the pixel's corners spread in 3D around its first corner.
        double foot = 0;
        for (int k = 1; k < 4; ++k)
          if (c[k]->hit.surface >= 0 && s >= 0)
            foot = std::max(foot, (c[k]->hit.point - c[0]->hit.point).norm());
        if (uniform && s >= 0) {
          const PreparedSurface& ps = surfaces[static_cast<size_t>(s)];
          if (ps.circles && circleEdgeDistance(*ps.surface, c[0]->hit.x, c[0]->hit.y) < 2 * foot)
            uniform = false;
        }
        const Eigen::Vector3d centre_ray =
            pixelRay(ray_top[i], ray_top[i + 1], ray_bottom[i], ray_bottom[i + 1], 0.5, 0.5);
        Hit centre;
        if (s >= 0 && uniform && intersect(surfaces[static_cast<size_t>(s)], centre_ray, &centre))
          centre.surface = s;
        else
          centre = nearestHit(surfaces, centre_ray);
        m.centre_point[pixel] = centre.point.cast<float>();
        m.centre_surface[pixel] = static_cast<int16_t>(centre.surface);
        m.footprint_mm[pixel] = static_cast<float>(uniform ? foot : std::max(foot, 1e3));
        if (uniform) {
          row[i] = static_cast<float>(baseShade(surfaces, centre, centre_ray, ambient));
          continue;
        }
        double sum = 0;
        for (int b = 0; b < N; ++b)
          for (int a = 0; a < N; ++a) {
            const Eigen::Vector3d ray = pixelRay(ray_top[i], ray_top[i + 1], ray_bottom[i],
                                                 ray_bottom[i + 1], (a + 0.5) / N, (b + 0.5) / N);
            sum += baseShade(surfaces, nearestHit(surfaces, ray), ray, ambient);
          }
        row[i] = static_cast<float>(sum / (N * N));
      }
      std::swap(top, bottom);
    }
  });
}

const cv::Mat& StaticScene::baseRadiance() const { return impl_->base; }

cv::Mat StaticScene::radiance(const LaserSheet& laser) const {
  const Impl& m = *impl_;
  const SimCamera& cam = m.renderer->camera();
  const int W = cam.model.width, H = cam.model.height;
  const int N = cam.edge_samples;
  const auto& rays = m.renderer->cornerRays();
  cv::Mat out = m.base.clone();
  const float reach = static_cast<float>(6 * laser.sigma_mm);
  const Eigen::Vector3f n = laser.normal.cast<float>();
  const float d = static_cast<float>(laser.d);
  cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& rows) {
    for (int j = rows.start; j < rows.end; ++j) {
      float* row = out.ptr<float>(j);
      const Eigen::Vector2d* ray_top = &rays[static_cast<size_t>(j) * (W + 1)];
      const Eigen::Vector2d* ray_bottom = ray_top + (W + 1);
      for (int i = 0; i < W; ++i) {
        const size_t pixel = static_cast<size_t>(j) * W + i;
        // Pixels whose footprint cannot reach the sheet get nothing (< exp(-18) of the peak).
        if (m.centre_surface[pixel] < 0 && m.footprint_mm[pixel] < 1e3f) continue;
        if (m.centre_surface[pixel] >= 0 &&
            std::abs(n.dot(m.centre_point[pixel]) + d) > reach + 2 * m.footprint_mm[pixel])
          continue;
        const int surface = m.centre_surface[pixel];
        const bool uniform = surface >= 0 && m.footprint_mm[pixel] < 1e3f;
        double sum = 0;
        if (uniform) {
          // One surface, one print region: the sheet's Gaussian is smooth across the pixel, so
          // kLaserSamples^2 samples on that surface suffice; shading and shadow from the centre.
          const PreparedSurface& ps = m.surfaces[static_cast<size_t>(surface)];
          const Eigen::Vector3d centre = m.centre_point[pixel].cast<double>();
          Hit c;
          c.surface = surface;
          c.point = centre;
          const Eigen::Vector2d l = ps.to_local * (centre - ps.origin);
          c.x = l.x();
          c.y = l.y();
          if (shadowed(m.surfaces, c, laser.source)) continue;
          const double albedo = patternRegion(*ps.surface, c.x, c.y).albedo;
          const double cos_in = std::abs(ps.normal.dot((laser.source - centre).normalized()));
          const double scale = laser.power * albedo * cos_in;
          Hit h;
          for (int b = 0; b < kLaserSamples; ++b)
            for (int a = 0; a < kLaserSamples; ++a) {
              const Eigen::Vector3d ray =
                  pixelRay(ray_top[i], ray_top[i + 1], ray_bottom[i], ray_bottom[i + 1],
                           (a + 0.5) / kLaserSamples, (b + 0.5) / kLaserSamples);
              if (!intersect(ps, ray, &h)) continue;
              const double z = (laser.normal.dot(h.point) + laser.d) / laser.sigma_mm;
              sum += scale * std::exp(-0.5 * z * z);
            }
          row[i] += static_cast<float>(sum / (kLaserSamples * kLaserSamples));
          continue;
        }
        for (int b = 0; b < N; ++b)
          for (int a = 0; a < N; ++a) {
            const Eigen::Vector3d ray = pixelRay(ray_top[i], ray_top[i + 1], ray_bottom[i],
                                                 ray_bottom[i + 1], (a + 0.5) / N, (b + 0.5) / N);
            sum += laserShade(m.surfaces, nearestHit(m.surfaces, ray), laser);
          }
        row[i] += static_cast<float>(sum / (N * N));
      }
    }
  });
  return out;
}

cv::Mat Renderer::renderRadiance(const Scene& scene, const LaserSheet* laser) const {
  const StaticScene prepared(*this, scene);
  return laser ? prepared.radiance(*laser) : prepared.baseRadiance().clone();
}

cv::Mat Renderer::expose(const cv::Mat& radiance, uint64_t seed, bool noise,
                         double exposure_scale) const {
  const double full_scale = std::ldexp(1.0, camera_.bit_depth) - 1;
  const double gain = full_scale * camera_.white_level * camera_.exposure * exposure_scale;
  cv::Mat signal;
  if (camera_.blur_sigma_px > 0)
    cv::GaussianBlur(radiance, signal, cv::Size(0, 0), camera_.blur_sigma_px, 0,
                     cv::BORDER_REFLECT);
  else
    signal = radiance.clone();
  signal = signal * gain + camera_.black_level_dn;
  if (noise) {
    cv::Mat normal(signal.size(), CV_32F);
    cv::RNG rng(seed ^ 0x9e3779b97f4a7c15ULL);
    rng.fill(normal, cv::RNG::NORMAL, 0.0, 1.0);
    const double dn_per_electron =
        camera_.full_well_electrons > 0 ? full_scale / camera_.full_well_electrons : 0.0;
    const double read_var = camera_.read_noise_dn * camera_.read_noise_dn;
    for (int j = 0; j < signal.rows; ++j) {
      float* s = signal.ptr<float>(j);
      const float* n = normal.ptr<float>(j);
      for (int i = 0; i < signal.cols; ++i) {
        const double shot_var = std::max(0.0, s[i] - camera_.black_level_dn) * dn_per_electron;
        s[i] += static_cast<float>(std::sqrt(shot_var + read_var) * n[i]);
      }
    }
  }
  cv::Mat out;
  signal.convertTo(out, camera_.bit_depth == 8 ? CV_8U : CV_16U);  // rounds and saturates
  if (camera_.bit_depth == 12) out = cv::min(out, 4095);
  return out;
}

cv::Mat Renderer::render(const Scene& scene, uint64_t seed, const LaserSheet* laser,
                         bool noise) const {
  return expose(renderRadiance(scene, laser), seed, noise);
}

}  // namespace stria::sim
