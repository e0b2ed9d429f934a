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

double shade(const std::vector<PreparedSurface>& surfaces, const Hit& hit,
             const Eigen::Vector3d& ray, double ambient, const LaserSheet* laser) {
  if (hit.surface < 0) return kBackgroundRadiance;
  const PreparedSurface& s = surfaces[static_cast<size_t>(hit.surface)];
  const double albedo = patternRegion(*s.surface, hit.x, hit.y).albedo;
  // Light along the line of sight (a ring light at the lens), so shading is the view cosine.
  const double cos_view = std::abs(s.normal.dot(ray)) / ray.norm();
  double radiance = albedo * (ambient + (1 - ambient) * cos_view);
  if (laser) {
    const double dist = laser->normal.dot(hit.point) + laser->d;
    const double z = dist / laser->sigma_mm;
    if (z * z < 60) {
      const Eigen::Vector3d to_source = (laser->source - hit.point).normalized();
      const double cos_in = std::abs(s.normal.dot(to_source));
      radiance += laser->power * albedo * cos_in * std::exp(-0.5 * z * z);
    }
  }
  return radiance;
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

cv::Mat Renderer::renderRadiance(const Scene& scene, const LaserSheet* laser) const {
  const int W = camera_.model.width, H = camera_.model.height;
  const int N = camera_.edge_samples;
  const double ambient = camera_.ambient;
  const auto surfaces = prepare(scene);
  cv::Mat out(H, W, CV_32F);
  cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& rows) {
    struct Corner {
      Hit hit;
      int64_t region;
      double laser_dist;
    };
    auto cornerAt = [&](int i, int j) {
      const Eigen::Vector2d& xy = corner_rays_[static_cast<size_t>(j) * (W + 1) + i];
      Corner c;
      const Eigen::Vector3d ray(xy.x(), xy.y(), 1.0);
      c.hit = nearestHit(surfaces, ray);
      c.region = c.hit.surface < 0
                     ? -1
                     : patternRegion(*surfaces[static_cast<size_t>(c.hit.surface)].surface,
                                     c.hit.x, c.hit.y)
                           .id;
      c.laser_dist = (laser && c.hit.surface >= 0)
                         ? std::abs(laser->normal.dot(c.hit.point) + laser->d)
                         : std::numeric_limits<double>::infinity();
      return c;
    };
    std::vector<Corner> top(W + 1), bottom(W + 1);
    for (int i = 0; i <= W; ++i) top[i] = cornerAt(i, rows.start);
    for (int j = rows.start; j < rows.end; ++j) {
      for (int i = 0; i <= W; ++i) bottom[i] = cornerAt(i, j + 1);
      float* row = out.ptr<float>(j);
      const Eigen::Vector2d* ray_top = &corner_rays_[static_cast<size_t>(j) * (W + 1)];
      const Eigen::Vector2d* ray_bottom = ray_top + (W + 1);
      for (int i = 0; i < W; ++i) {
        const Corner* c[4] = {&top[i], &top[i + 1], &bottom[i], &bottom[i + 1]};
        bool uniform = true;
        for (int k = 1; k < 4 && uniform; ++k)
          uniform = c[k]->hit.surface == c[0]->hit.surface && c[k]->region == c[0]->region;
        const Eigen::Vector2d r00 = ray_top[i], r10 = ray_top[i + 1], r01 = ray_bottom[i],
                              r11 = ray_bottom[i + 1];
        auto rayAt = [&](double a, double b) {  // bilinear inside the pixel; distortion is smooth
          const Eigen::Vector2d xy =
              (1 - b) * ((1 - a) * r00 + a * r10) + b * ((1 - a) * r01 + a * r11);
          return Eigen::Vector3d(xy.x(), xy.y(), 1.0);
        };
        const int s = c[0]->hit.surface;
        if (uniform && s >= 0) {
          // Footprint size on the surface, for the circle-edge and laser tests.
          double foot = 0;
          for (int k = 1; k < 4; ++k)
            foot = std::max(foot, std::hypot(c[k]->hit.x - c[0]->hit.x, c[k]->hit.y - c[0]->hit.y));
          const PreparedSurface& ps = surfaces[static_cast<size_t>(s)];
          if (ps.circles && circleEdgeDistance(*ps.surface, c[0]->hit.x, c[0]->hit.y) < 2 * foot)
            uniform = false;
          if (laser) {
            double near = c[0]->laser_dist;
            for (int k = 1; k < 4; ++k) near = std::min(near, c[k]->laser_dist);
            if (near < 6 * laser->sigma_mm + 2 * foot) uniform = false;
          }
        }
        if (uniform) {
          const Eigen::Vector3d ray = rayAt(0.5, 0.5);
          Hit hit;
          if (s >= 0 && intersect(surfaces[static_cast<size_t>(s)], ray, &hit)) {
            hit.surface = s;
          } else {
            hit = nearestHit(surfaces, ray);
          }
          row[i] = static_cast<float>(shade(surfaces, hit, ray, ambient, laser));
          continue;
        }
        double sum = 0;
        for (int b = 0; b < N; ++b)
          for (int a = 0; a < N; ++a) {
            const Eigen::Vector3d ray = rayAt((a + 0.5) / N, (b + 0.5) / N);
            sum += shade(surfaces, nearestHit(surfaces, ray), ray, ambient, laser);
          }
        row[i] = static_cast<float>(sum / (N * N));
      }
      std::swap(top, bottom);
    }
  });
  return out;
}

cv::Mat Renderer::expose(const cv::Mat& radiance, uint64_t seed, bool noise) const {
  const double full_scale = std::ldexp(1.0, camera_.bit_depth) - 1;
  const double gain = full_scale * camera_.white_level * camera_.exposure;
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
