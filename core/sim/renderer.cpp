#include "core/sim/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/sim/render_parallel.h"
#include "core/sim/render_scene.h"

namespace stria::sim {

int renderThreads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, cv::getNumThreads());
}

namespace {

using render::Linear;
using render::PatternKind;
using render::PreparedSurface;
using render::RayHit;
using render::TileGrid;
using render::TileSurfaces;

constexpr double kBackgroundRadiance = 0.02;
// Samples per pixel side for the laser term on pixels inside one surface region.
constexpr int kLaserSamples = 4;
constexpr int kTile = TileGrid::kTile;
// Rows of the expose pass per chunk (its result does not depend on it).
constexpr int kExposeRows = 32;

// What a pixel corner's ray sees.
struct Corner {
  int surface = -1;  // -1: nothing
  int64_t region = -1;
  double albedo = 0;
  double d = 0;         // inverse depth
  double x = 0, y = 0;  // local coordinates (patterns other than uniform and chessboard)
};

// The scene as the passes see it.
struct Frame {
  const SimCamera* camera;
  const std::vector<Eigen::Vector2d>* rays;
  const TileGrid* grid;
  const std::vector<PreparedSurface>* surfaces;
  const TileSurfaces* tiles;
  int W, H, N;
  double ambient;
};

inline const Eigen::Vector2d& rayAt(const Frame& f, int i, int j) {
  return (*f.rays)[static_cast<size_t>(j) * (f.W + 1) + i];
}

inline Eigen::Vector3d pointOf(const Corner& c, const Eigen::Vector2d& r) {
  return Eigen::Vector3d(r.x(), r.y(), 1.0) / c.d;
}

// Ray through fractional position (a, b) of a pixel, bilinear between its corner rays (the
// distortion is smooth enough that this is exact to ~1e-6 px).
inline Eigen::Vector2d pixelRay(const Eigen::Vector2d& r00, const Eigen::Vector2d& r10,
                                const Eigen::Vector2d& r01, const Eigen::Vector2d& r11, double a,
                                double b) {
  return (1 - b) * ((1 - a) * r00 + a * r10) + b * ((1 - a) * r01 + a * r11);
}

// Light along the line of sight (a ring light at the lens), so shading is the view cosine.
inline double viewShade(const PreparedSurface& s, double x, double y, double ambient) {
  const double cos_view =
      std::abs(s.normal.x() * x + s.normal.y() * y + s.normal.z()) / std::sqrt(x * x + y * y + 1);
  return ambient + (1 - ambient) * cos_view;
}

double shadeHit(const Frame& f, const RayHit& hit, double x, double y) {
  if (hit.surface < 0) return kBackgroundRadiance;
  const PreparedSurface& s = (*f.surfaces)[static_cast<size_t>(hit.surface)];
  return render::regionOf(s, hit.x, hit.y).albedo * viewShade(s, x, y, f.ambient);
}

// The pixel's N x N samples one by one (the reference; used where the analytic path does not
// apply).
double sampledPixel(const Frame& f, const render::Candidates& cand, const Eigen::Vector2d& r00,
                    const Eigen::Vector2d& r10, const Eigen::Vector2d& r01,
                    const Eigen::Vector2d& r11) {
  const int N = f.N;
  double sum = 0;
  for (int b = 0; b < N; ++b)
    for (int a = 0; a < N; ++a) {
      const Eigen::Vector2d r = pixelRay(r00, r10, r01, r11, (a + 0.5) / N, (b + 0.5) / N);
      sum += shadeHit(f, render::nearestHit(*f.surfaces, cand, r.x(), r.y()), r.x(), r.y());
    }
  return sum / (N * N);
}

// The average of the N x N samples of an edge pixel, computed row by row. Everything that
// decides what a sample sees is the sign of a linear function of its ray (render_scene.h), and
// along a row of samples each changes sign at most once: so each row splits into a few runs of
// samples that see the same surface and print region, found without tracing the samples. Each
// run adds its albedo times the sum of the view shading over its samples (the shading bilinear
// between the pixel's corners: within ~1e-7 of tracing each sample). Surfaces printed with
// patterns other than chessboards (circles, ...) are traced sample by sample inside their runs.
class EdgeSampler {
 public:
  double pixel(const Frame& f, const render::Candidates& cand, const Eigen::Vector2d& r00,
               const Eigen::Vector2d& r10, const Eigen::Vector2d& r01, const Eigen::Vector2d& r11) {
    if (!setUp(f, cand, r00, r10, r01, r11)) return sampledPixel(f, cand, r00, r10, r01, r11);
    const int N = f.N;
    const double inv_n = 1.0 / N;
    const int m = static_cast<int>(fns_.size());
    for (int b = 0; b < N; ++b) {
      const double beta = (b + 0.5) * inv_n;
      // Each function's run of samples with value >= 0: [lo, hi).
      breaks_.clear();
      for (int j = 0; j < m; ++j) {
        const Fn& fn = fns_[static_cast<size_t>(j)];
        const double A = (1 - beta) * fn.v[0] + beta * fn.v[2];
        const double E = (1 - beta) * fn.v[1] + beta * fn.v[3];
        const double B = E - A;
        auto value = [&](int k) { return A + (k + 0.5) * inv_n * B; };
        int lo = 0, hi = N;
        if (B > 0) {
          int k = static_cast<int>(std::ceil(std::clamp(-A / B * N - 0.5, -1.0, N + 1.0)));
          k = std::clamp(k, 0, N);
          while (k > 0 && value(k - 1) >= 0) --k;
          while (k < N && value(k) < 0) ++k;
          lo = k;
        } else if (B < 0) {
          int k = static_cast<int>(std::floor(std::clamp(-A / B * N - 0.5, -2.0, N + 1.0))) + 1;
          k = std::clamp(k, 0, N);
          while (k < N && value(k) >= 0) ++k;
          while (k > 0 && value(k - 1) < 0) --k;
          hi = k;
        } else if (!(A >= 0)) {
          hi = 0;
        }
        run_lo_[static_cast<size_t>(j)] = lo;
        run_hi_[static_cast<size_t>(j)] = hi;
        if (lo > 0 && lo < N) breaks_.push_back(lo);
        if (hi > 0 && hi < N) breaks_.push_back(hi);
      }
      std::sort(breaks_.begin(), breaks_.end());
      int k0 = 0;
      for (size_t q = 0; q <= breaks_.size(); ++q) {
        const int k1 = q < breaks_.size() ? breaks_[q] : N;
        if (k1 <= k0) continue;
        uint32_t bits = 0;
        for (int j = 0; j < m; ++j)
          if (run_lo_[static_cast<size_t>(j)] <= k0 && k0 < run_hi_[static_cast<size_t>(j)])
            bits |= 1u << j;
        Label& label = labels_[static_cast<size_t>(labelFor(f, bits))];
        const double n = k1 - k0;
        if (label.kind == Label::Traced) {
          for (int k = k0; k < k1; ++k) {
            const Eigen::Vector2d r = pixelRay(r_[0], r_[1], r_[2], r_[3], (k + 0.5) * inv_n, beta);
            const PreparedSurface& s = (*f.surfaces)[static_cast<size_t>(label.surface)];
            const double d = s.inv_depth(r.x(), r.y());
            const double t = 1.0 / d;
            traced_ +=
                patternRegion(*s.surface, s.gx(r.x(), r.y()) * t, s.gy(r.x(), r.y()) * t).albedo *
                viewShade(s, r.x(), r.y(), f.ambient);
          }
        } else {
          const double sa = n * (k0 + k1) * 0.5 * inv_n;  // sum of the samples' alpha
          label.n += n;
          label.nb += n * beta;
          label.sa += sa;
          label.sab += sa * beta;
        }
        k0 = k1;
      }
    }
    double sum = traced_;
    for (const Label& l : labels_) {
      if (l.n == 0) continue;
      if (l.kind == Label::Background) {
        sum += kBackgroundRadiance * l.n;
        continue;
      }
      const PreparedSurface& s = (*f.surfaces)[static_cast<size_t>(l.surface)];
      double shade[4];
      for (int k = 0; k < 4; ++k) shade[k] = viewShade(s, r_[k].x(), r_[k].y(), f.ambient);
      sum += l.albedo * (shade[0] * (l.n - l.nb - l.sa + l.sab) + shade[1] * (l.sa - l.sab) +
                         shade[2] * (l.nb - l.sab) + shade[3] * l.sab);
    }
    return sum / (N * N);
  }

 private:
  static constexpr int kMaxFunctions = 16;
  enum class Role { Edge, Depth, GridX, GridY };
  struct Fn {
    Linear linear;
    double v[4];  // at the corners 00, 10, 01, 11
    Role role;
    int surface, other;  // owner; Depth: the pair (surface < other, surface wins when >= 0)
  };
  struct Present {
    int surface;
    int u0 = 0, v0 = 0;  // chessboard: the lowest cell index over the pixel
  };
  struct Label {
    enum Kind { Background, Flat, Traced } kind = Background;
    int surface = -1;
    double albedo = 0;
    uint32_t bits = 0;
    double n = 0, nb = 0, sa = 0, sab = 0;  // sums of 1, beta, alpha, alpha beta over samples
  };

  // Finds the functions whose sign changes over the pixel. False: not handled here.
  bool setUp(const Frame& f, const render::Candidates& cand, const Eigen::Vector2d& r00,
             const Eigen::Vector2d& r10, const Eigen::Vector2d& r01, const Eigen::Vector2d& r11) {
    r_[0] = r00;
    r_[1] = r10;
    r_[2] = r01;
    r_[3] = r11;
    fns_.clear();
    present_.clear();
    labels_.clear();
    traced_ = 0;
    auto at = [&](const Linear& l, double* v) {
      bool any_pos = false, any_neg = false;
      for (int k = 0; k < 4; ++k) {
        v[k] = l(r_[k].x(), r_[k].y());
        (v[k] >= 0 ? any_pos : any_neg) = true;
      }
      return any_pos && any_neg ? 0 : (any_pos ? 1 : -1);  // 0: changes sign
    };
    for (int c = 0; c < cand.count; ++c) {
      const int q = cand.ids[c];
      const PreparedSurface& s = (*f.surfaces)[static_cast<size_t>(q)];
      double v[4];
      const int front = at(s.inv_depth, v);
      if (front < 0) continue;       // behind the camera for every sample
      if (front == 0) return false;  // across the camera's plane: trace
      bool absent = false;
      const size_t first = fns_.size();
      for (const Linear& e : s.edges) {
        Fn fn{e, {}, Role::Edge, q, -1};
        const int side = at(e, fn.v);
        if (side < 0) {
          absent = true;
          break;
        }
        if (side == 0) fns_.push_back(fn);
      }
      if (absent) {
        fns_.resize(first);
        continue;
      }
      Present p{q};
      if (s.kind == PatternKind::Chessboard) {
        // Cell indices floor(local / spacing) at the corners; a line between cells U - 1 and U
        // is local >= U spacing, i.e. g(r) - U spacing inv_depth(r) >= 0.
        int lo[2] = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};
        int hi[2] = {std::numeric_limits<int>::min(), std::numeric_limits<int>::min()};
        for (int k = 0; k < 4; ++k) {
          const double t = 1.0 / v[k];
          const double lx = s.gx(r_[k].x(), r_[k].y()) * t, ly = s.gy(r_[k].x(), r_[k].y()) * t;
          const double cx = std::floor(lx / s.surface->spacing);
          const double cy = std::floor(ly / s.surface->spacing);
          if (!(std::abs(cx) < 1e6 && std::abs(cy) < 1e6)) return false;
          lo[0] = std::min(lo[0], static_cast<int>(cx));
          hi[0] = std::max(hi[0], static_cast<int>(cx));
          lo[1] = std::min(lo[1], static_cast<int>(cy));
          hi[1] = std::max(hi[1], static_cast<int>(cy));
        }
        if (hi[0] - lo[0] + hi[1] - lo[1] > 4) return false;
        p.u0 = lo[0];
        p.v0 = lo[1];
        for (int axis = 0; axis < 2; ++axis)
          for (int U = lo[axis] + 1; U <= hi[axis]; ++U) {
            const Linear& g = axis == 0 ? s.gx : s.gy;
            const double w = U * s.surface->spacing;
            Fn fn{{g.a - w * s.inv_depth.a, g.b - w * s.inv_depth.b, g.c - w * s.inv_depth.c},
                  {},
                  axis == 0 ? Role::GridX : Role::GridY,
                  q,
                  -1};
            at(fn.linear, fn.v);
            fns_.push_back(fn);
          }
      }
      // Depth against the surfaces already present: the lower index wins ties.
      for (const Present& o : present_) {
        const PreparedSurface& so = (*f.surfaces)[static_cast<size_t>(o.surface)];
        Fn fn{so.inv_depth - s.inv_depth, {}, Role::Depth, o.surface, q};
        const int side = at(fn.linear, fn.v);
        // Constant: the same surface wins wherever both are hit; kept as a constant function.
        if (side != 0) {
          fn.linear = {0, 0, side > 0 ? 1.0 : -1.0};
          for (double& x : fn.v) x = fn.linear.c;
        }
        fns_.push_back(fn);
      }
      present_.push_back(p);
      if (static_cast<int>(fns_.size()) > kMaxFunctions) return false;
    }
    run_lo_.resize(fns_.size());
    run_hi_.resize(fns_.size());
    return true;
  }

  int labelFor(const Frame& f, uint32_t bits) {
    for (size_t k = 0; k < labels_.size(); ++k)
      if (labels_[k].bits == bits) return static_cast<int>(k);
    Label label;
    label.bits = bits;
    // Inside: no active edge of the surface negative. Nearest: the depth functions.
    int best = -1;
    size_t best_slot = 0;
    for (size_t slot = 0; slot < present_.size(); ++slot) {
      const int q = present_[slot].surface;
      bool inside = true;
      for (size_t j = 0; j < fns_.size() && inside; ++j)
        if (fns_[j].role == Role::Edge && fns_[j].surface == q && !(bits >> j & 1)) inside = false;
      if (!inside) continue;
      if (best >= 0) {
        // The function (best's inverse depth - q's) >= 0: best is nearer or as near.
        bool best_wins = true;
        for (size_t j = 0; j < fns_.size(); ++j)
          if (fns_[j].role == Role::Depth && fns_[j].surface == best && fns_[j].other == q)
            best_wins = bits >> j & 1;
        if (best_wins) continue;
      }
      best = q;
      best_slot = slot;
    }
    if (best >= 0) {
      const PreparedSurface& s = (*f.surfaces)[static_cast<size_t>(best)];
      label.surface = best;
      if (s.kind == PatternKind::Uniform) {
        label.kind = Label::Flat;
        label.albedo = s.surface->albedo;
      } else if (s.kind == PatternKind::Chessboard) {
        int cell[2] = {present_[best_slot].u0, present_[best_slot].v0};
        for (size_t j = 0; j < fns_.size(); ++j)
          if (fns_[j].surface == best && (bits >> j & 1)) {
            if (fns_[j].role == Role::GridX) ++cell[0];
            if (fns_[j].role == Role::GridY) ++cell[1];
          }
        // The cell's print, from a point well inside it.
        const double sp = s.surface->spacing;
        label.kind = Label::Flat;
        label.albedo = render::regionOf(s, (cell[0] + 0.5) * sp, (cell[1] + 0.5) * sp).albedo;
      } else {
        label.kind = Label::Traced;
      }
    }
    labels_.push_back(label);
    return static_cast<int>(labels_.size()) - 1;
  }

  Eigen::Vector2d r_[4];
  std::vector<Fn> fns_;
  std::vector<Present> present_;
  std::vector<Label> labels_;
  std::vector<int> breaks_, run_lo_, run_hi_;
  double traced_ = 0;
};

// The corners of one tile's pixels: (w + 1) x (h + 1).
struct TileCorners {
  int i0, j0, w, h;
  std::vector<Corner> c;
  const Corner& at(int i, int j) const {
    return c[static_cast<size_t>(j - j0) * (w + 1) + (i - i0)];
  }
};

void traceTileCorners(const Frame& f, int tile, TileCorners* out) {
  const int tx = tile % f.grid->cols, ty = tile / f.grid->cols;
  out->i0 = tx * kTile;
  out->j0 = ty * kTile;
  out->w = std::min(f.W, out->i0 + kTile) - out->i0;
  out->h = std::min(f.H, out->j0 + kTile) - out->j0;
  out->c.resize(static_cast<size_t>(out->w + 1) * (out->h + 1));
  const render::Candidates cand = f.tiles->of(tile);
  const int cnt = cand.count;
  size_t k = 0;
  for (int j = out->j0; j <= out->j0 + out->h; ++j)
    for (int i = out->i0; i <= out->i0 + out->w; ++i, ++k) {
      if (cnt == 0) {
        out->c[k] = Corner{};
        continue;
      }
      // Corners on the tile's last row or column belong to the next tile's list too; this
      // tile's list holds every surface a ray through its pixels can hit, corners included.
      const Eigen::Vector2d& r = rayAt(f, i, j);
      Corner& c = out->c[k];
      double d = 0;
      c.surface = render::nearestSurface(*f.surfaces, cand, r.x(), r.y(), &d);
      if (c.surface < 0) {
        c = Corner{};
        continue;
      }
      c.d = d;
      const PreparedSurface& s = (*f.surfaces)[static_cast<size_t>(c.surface)];
      Region reg;
      if (s.kind == PatternKind::Uniform) {
        reg = {0, s.surface->albedo};
      } else if (s.kind == PatternKind::Chessboard) {
        const double inv = 1.0 / (d * s.surface->spacing);
        reg = render::chessboardCell(*s.surface, std::floor(s.gx(r.x(), r.y()) * inv),
                                     std::floor(s.gy(r.x(), r.y()) * inv));
      } else {
        const double t = 1.0 / d;
        c.x = s.gx(r.x(), r.y()) * t;
        c.y = s.gy(r.x(), r.y()) * t;
        reg = patternRegion(*s.surface, c.x, c.y);
      }
      c.region = reg.id;
      c.albedo = reg.albedo;
    }
}

// Whether a pixel is inside one print region (its corners agree and, on circle grids, no circle
// edge is near), and its footprint: how far its corners spread in 3D around its first corner.
struct PixelClass {
  bool uniform;
  double foot;
};
PixelClass classify(const Frame& f, const Corner* c[4], const Eigen::Vector2d* r[4],
                    bool need_foot) {
  bool uniform = true;
  for (int k = 1; k < 4 && uniform; ++k)
    uniform = c[k]->surface == c[0]->surface && c[k]->region == c[0]->region;
  const int s = c[0]->surface;
  const bool circles = uniform && s >= 0 && (*f.surfaces)[static_cast<size_t>(s)].circles;
  double foot = 0;
  if ((need_foot || circles) && s >= 0) {
    const Eigen::Vector3d p0 = pointOf(*c[0], *r[0]);
    for (int k = 1; k < 4; ++k)
      if (c[k]->surface >= 0) foot = std::max(foot, (pointOf(*c[k], *r[k]) - p0).norm());
  }
  if (circles && circleEdgeDistance(*(*f.surfaces)[static_cast<size_t>(s)].surface, c[0]->x,
                                    c[0]->y) < 2 * foot)
    uniform = false;
  return {uniform, foot};
}

void renderTile(const Frame& f, int tile, TileCorners* corners, EdgeSampler* edges, cv::Mat* base) {
  traceTileCorners(f, tile, corners);
  const TileCorners& tc = *corners;
  const render::Candidates cand = f.tiles->of(tile);
  const int cnt = cand.count;
  for (int j = tc.j0; j < tc.j0 + tc.h; ++j) {
    float* row = base->ptr<float>(j);
    for (int i = tc.i0; i < tc.i0 + tc.w; ++i) {
      if (cnt == 0) {
        row[i] = static_cast<float>(kBackgroundRadiance);
        continue;
      }
      const Corner* c[4] = {&tc.at(i, j), &tc.at(i + 1, j), &tc.at(i, j + 1), &tc.at(i + 1, j + 1)};
      const Eigen::Vector2d* r[4] = {&rayAt(f, i, j), &rayAt(f, i + 1, j), &rayAt(f, i, j + 1),
                                     &rayAt(f, i + 1, j + 1)};
      const PixelClass pc = classify(f, c, r, false);
      const int s = c[0]->surface;
      if (!pc.uniform) {
        row[i] = static_cast<float>(edges->pixel(f, cand, *r[0], *r[1], *r[2], *r[3]));
        continue;
      }
      const Eigen::Vector2d centre = pixelRay(*r[0], *r[1], *r[2], *r[3], 0.5, 0.5);
      if (s < 0) {
        row[i] = static_cast<float>(
            shadeHit(f, render::nearestHit(*f.surfaces, cand, centre.x(), centre.y()), centre.x(),
                     centre.y()));
        continue;
      }
      const PreparedSurface& ps = (*f.surfaces)[static_cast<size_t>(s)];
      double albedo = c[0]->albedo;
      if (!render::regionConvex(ps, c[0]->region)) {
        const double d = ps.inv_depth(centre.x(), centre.y());
        if (d > 0) {
          const double t = 1.0 / d;
          albedo = render::regionOf(ps, ps.gx(centre.x(), centre.y()) * t,
                                    ps.gy(centre.x(), centre.y()) * t)
                       .albedo;
        }
      }
      // The view cosine with the centre ray's precomputed 1 / norm.
      const double cos_view =
          std::abs(ps.normal.x() * centre.x() + ps.normal.y() * centre.y() + ps.normal.z()) *
          static_cast<double>(f.grid->centre_inv_norm[static_cast<size_t>(j) * f.W + i]);
      row[i] = static_cast<float>(albedo * (f.ambient + (1 - f.ambient) * cos_view));
    }
  }
}

// True when another surface lies between the hit point and the laser's (virtual) source.
bool shadowed(const std::vector<PreparedSurface>& surfaces, int hit_surface,
              const Eigen::Vector3d& point, const Eigen::Vector3d& source) {
  const Eigen::Vector3d dir = source - point;
  const double length = dir.norm();
  const Eigen::Vector3d u = dir / length;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    if (static_cast<int>(i) == hit_surface) continue;
    const PreparedSurface& s = surfaces[i];
    const double denom = s.normal.dot(u);
    if (std::abs(denom) < 1e-12) continue;
    const double t = (s.n_dot_o - s.normal.dot(point)) / denom;
    if (t <= 1e-6 || t >= length) continue;
    const Eigen::Vector2d l = s.to_local * (point + t * u - s.origin);
    bool inside = true;
    for (const auto& e : s.local_edges)
      inside = inside && e.x() * l.x() + e.y() * l.y() + e.z() >= 0;
    if (inside) return true;
  }
  return false;
}

double laserShade(const std::vector<PreparedSurface>& surfaces, const RayHit& hit,
                  const Eigen::Vector3d& point, const LaserSheet& laser) {
  if (hit.surface < 0) return 0;
  const double z = (laser.normal.dot(point) + laser.d) / laser.sigma_mm;
  if (z * z >= 60 || shadowed(surfaces, hit.surface, point, laser.source)) return 0;
  const PreparedSurface& s = surfaces[static_cast<size_t>(hit.surface)];
  const double albedo = render::regionOf(s, hit.x, hit.y).albedo;
  const double cos_in = std::abs(s.normal.dot((laser.source - point).normalized()));
  return laser.power * albedo * cos_in * std::exp(-0.5 * z * z);
}

}  // namespace

Renderer::Renderer(const SimCamera& camera, int threads) : camera_(camera), threads_(threads) {
  camera_.model.check();
  const int W = camera_.model.width, H = camera_.model.height;
  corner_rays_.resize(static_cast<size_t>(W + 1) * (H + 1));
  parallelChunks(H + 1, 16, renderThreads(threads_), [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i <= W; ++i)
        corner_rays_[static_cast<size_t>(j) * (W + 1) + i] =
            camera_.model.undistortToNormalized({i - 0.5, j - 0.5});
  });
  tiles_ = std::make_shared<const TileGrid>(render::makeTileGrid(W, H, corner_rays_));
}

int Renderer::threads() const { return renderThreads(threads_); }

struct StaticScene::Impl {
  const Renderer* renderer;
  Scene scene;
  std::vector<PreparedSurface> surfaces;
  TileSurfaces tiles;
  cv::Mat base;  // CV_32F radiance without laser
  int tiles_rendered = 0;
  // For laser sheets, made on the first radiance(): per pixel what its centre sees and how
  // large its footprint is; per tile the box of its one-region pixels' centres and their
  // largest footprint; the edge pixels with the box of every point their samples can hit.
  std::once_flag laser_once;
  std::vector<Eigen::Vector3f> centre_point;
  std::vector<int16_t> centre_surface;
  std::vector<float> footprint_mm;
  struct TileBox {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
    Eigen::Vector3f hi = -lo;
    float foot = 0;
  };
  struct EdgePixel {
    int pixel;
    bool bounded;
    Eigen::Vector3d lo, hi;
  };
  std::vector<TileBox> tile_box;
  std::vector<std::vector<EdgePixel>> tile_edges;

  Frame frame() const {
    const SimCamera& cam = renderer->camera();
    return Frame{&cam,       &renderer->cornerRays(), &renderer->tiles(), &surfaces,
                 &tiles,     cam.model.width,         cam.model.height,   cam.edge_samples,
                 cam.ambient};
  }
  void prepare(const Renderer& r, Scene s) {
    renderer = &r;
    scene = std::move(s);
    if (scene.surfaces.size() > 32000) throw std::invalid_argument("scene: too many surfaces");
    surfaces = render::prepareSurfaces(scene);
    tiles = render::tileSurfaces(r.tiles(), surfaces);
    base.create(r.camera().model.height, r.camera().model.width, CV_32F);
  }
  // Renders the tiles for which `render(tile)` is true; the others are left to the caller.
  template <class Pred>
  void renderTiles(Pred&& render) {
    const Frame f = frame();
    const int count = static_cast<int>(renderer->tiles().bounds.size());
    std::atomic<int> rendered{0};
    parallelChunks(count, 4, renderer->threads(), [&](int t0, int t1) {
      TileCorners corners;
      EdgeSampler edges;
      for (int t = t0; t < t1; ++t) {
        if (!render(t)) continue;
        renderTile(f, t, &corners, &edges, &base);
        ++rendered;
      }
    });
    tiles_rendered = rendered;
  }
  void prepareLaser();
};

StaticScene::StaticScene(const Renderer& renderer, Scene scene) : impl_(std::make_shared<Impl>()) {
  impl_->prepare(renderer, std::move(scene));
  impl_->renderTiles([](int) { return true; });
}

StaticScene::StaticScene(const Renderer& renderer, Scene scene, const StaticScene& previous)
    : impl_(std::make_shared<Impl>()) {
  Impl& m = *impl_;
  m.prepare(renderer, std::move(scene));
  const Impl& p = *previous.impl_;
  if (p.renderer != &renderer &&
      (p.renderer->cornerRays() != renderer.cornerRays() ||
       p.renderer->camera().edge_samples != renderer.camera().edge_samples ||
       p.renderer->camera().ambient != renderer.camera().ambient)) {
    m.renderTiles([](int) { return true; });
    return;
  }
  // Each new surface's index in the previous scene (-1: new or moved).
  std::vector<int> same(m.scene.surfaces.size(), -1);
  for (size_t k = 0; k < m.scene.surfaces.size(); ++k)
    for (size_t q = 0; q < p.scene.surfaces.size() && same[k] < 0; ++q)
      if (render::sameSurface(m.scene.surfaces[k], p.scene.surfaces[q]))
        same[k] = static_cast<int>(q);
  auto reusable = [&](int t) {
    const int n = m.tiles.count(t);
    if (n != p.tiles.count(t)) return false;
    const render::Candidates a = m.tiles.of(t), b = p.tiles.of(t);
    for (int k = 0; k < n; ++k)
      if (same[static_cast<size_t>(a.ids[k])] != b.ids[k] || a.covers[k] != b.covers[k])
        return false;
    return true;
  };
  m.renderTiles([&](int t) { return !reusable(t); });
  // Copy the others.
  const TileGrid& grid = renderer.tiles();
  for (int t = 0; t < static_cast<int>(grid.bounds.size()); ++t) {
    if (!reusable(t)) continue;
    const int tx = t % grid.cols, ty = t / grid.cols;
    const cv::Rect rect(tx * kTile, ty * kTile, std::min(kTile, grid.width - tx * kTile),
                        std::min(kTile, grid.height - ty * kTile));
    p.base(rect).copyTo(m.base(rect));
  }
}

int StaticScene::tilesRendered() const { return impl_->tiles_rendered; }
int StaticScene::tilesTotal() const {
  return static_cast<int>(impl_->renderer->tiles().bounds.size());
}

const cv::Mat& StaticScene::baseRadiance() const { return impl_->base; }

void StaticScene::Impl::prepareLaser() {
  const Frame f = frame();
  const int W = f.W, H = f.H;
  centre_point.resize(static_cast<size_t>(W) * H);
  centre_surface.resize(static_cast<size_t>(W) * H);
  footprint_mm.resize(static_cast<size_t>(W) * H);
  const int count = static_cast<int>(f.grid->bounds.size());
  tile_box.assign(static_cast<size_t>(count), TileBox{});
  tile_edges.assign(static_cast<size_t>(count), {});
  parallelChunks(count, 4, renderer->threads(), [&](int t0, int t1) {
    TileCorners tc;
    for (int tile = t0; tile < t1; ++tile) {
      traceTileCorners(f, tile, &tc);
      const render::Candidates cand = tiles.of(tile);
      const int cnt = cand.count;
      TileBox& box = tile_box[static_cast<size_t>(tile)];
      auto& edges = tile_edges[static_cast<size_t>(tile)];
      for (int j = tc.j0; j < tc.j0 + tc.h; ++j)
        for (int i = tc.i0; i < tc.i0 + tc.w; ++i) {
          const size_t pixel = static_cast<size_t>(j) * W + i;
          const Corner* c[4] = {&tc.at(i, j), &tc.at(i + 1, j), &tc.at(i, j + 1),
                                &tc.at(i + 1, j + 1)};
          const Eigen::Vector2d* r[4] = {&rayAt(f, i, j), &rayAt(f, i + 1, j), &rayAt(f, i, j + 1),
                                         &rayAt(f, i + 1, j + 1)};
          const PixelClass pc = classify(f, c, r, true);
          const int s = c[0]->surface;
          const Eigen::Vector2d centre = pixelRay(*r[0], *r[1], *r[2], *r[3], 0.5, 0.5);
          RayHit hit;
          if (s >= 0 && pc.uniform) {
            const PreparedSurface& ps = surfaces[static_cast<size_t>(s)];
            const double d = ps.inv_depth(centre.x(), centre.y());
            if (d > 0) {
              hit.surface = s;
              hit.t = 1.0 / d;
            }
          }
          if (hit.surface < 0) hit = render::nearestHit(surfaces, cand, centre.x(), centre.y());
          const Eigen::Vector3d point = hit.t * Eigen::Vector3d(centre.x(), centre.y(), 1.0);
          centre_point[pixel] =
              hit.surface >= 0 ? Eigen::Vector3f(point.cast<float>()) : Eigen::Vector3f::Zero();
          centre_surface[pixel] = static_cast<int16_t>(hit.surface);
          footprint_mm[pixel] = static_cast<float>(pc.uniform ? pc.foot : std::max(pc.foot, 1e3));
          if (pc.uniform) {
            if (hit.surface >= 0) {
              box.lo = box.lo.cwiseMin(centre_point[pixel]);
              box.hi = box.hi.cwiseMax(centre_point[pixel]);
              box.foot = std::max(box.foot, footprint_mm[pixel]);
            }
            continue;
          }
          // An edge pixel: the box of the hits of its corner rays on every plane it may show
          // (the hits of its samples on a plane lie between those).
          EdgePixel e{static_cast<int>(pixel), true,
                      Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
                      Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
          for (int k = 0; k < cnt && e.bounded; ++k) {
            const PreparedSurface& ps = surfaces[static_cast<size_t>(cand.ids[k])];
            for (int q = 0; q < 4; ++q) {
              const double d = ps.inv_depth(r[q]->x(), r[q]->y());
              if (!(d > 0)) {
                e.bounded = false;
                break;
              }
              const Eigen::Vector3d p = Eigen::Vector3d(r[q]->x(), r[q]->y(), 1.0) / d;
              e.lo = e.lo.cwiseMin(p);
              e.hi = e.hi.cwiseMax(p);
            }
          }
          if (cnt > 0) edges.push_back(e);
        }
    }
  });
}

cv::Mat StaticScene::radiance(const LaserSheet& laser) const {
  Impl& m = *impl_;
  std::call_once(m.laser_once, [&] { m.prepareLaser(); });
  const Frame f = m.frame();
  const int W = f.W, N = f.N;
  cv::Mat out = m.base.clone();
  const float reach = static_cast<float>(6 * laser.sigma_mm);
  const Eigen::Vector3f n = laser.normal.cast<float>();
  const float d = static_cast<float>(laser.d);
  // Where the sheet's Gaussian is cut (z^2 >= 60), with a margin for rounding.
  const double cutoff = std::sqrt(60.0) * laser.sigma_mm * (1 + 1e-6) + 1e-6;
  auto boxDistance = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double* dmin,
                         double* dmax) {
    // Range of normal . p + d over the box.
    const Eigen::Vector3d c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
    const double mid = laser.normal.dot(c) + laser.d;
    const double ext = laser.normal.cwiseAbs().dot(h);
    *dmin = mid - ext;
    *dmax = mid + ext;
  };
  const int count = static_cast<int>(f.grid->bounds.size());
  parallelChunks(count, 4, m.renderer->threads(), [&](int t0, int t1) {
    for (int tile = t0; tile < t1; ++tile) {
      const render::Candidates cand = m.tiles.of(tile);
      // One-region pixels: skipped as a whole tile when none can reach the sheet.
      const Impl::TileBox& box = m.tile_box[static_cast<size_t>(tile)];
      bool uniform_near = box.lo.x() <= box.hi.x();
      if (uniform_near) {
        double lo, hi;
        boxDistance(box.lo.cast<double>(), box.hi.cast<double>(), &lo, &hi);
        const double margin = (reach + 2.0 * box.foot) * (1 + 1e-5) + 1e-3;
        uniform_near = !(lo > margin || hi < -margin);
      }
      const int tx = tile % f.grid->cols, ty = tile / f.grid->cols;
      if (uniform_near) {
        for (int j = ty * kTile; j < std::min(f.H, (ty + 1) * kTile); ++j) {
          float* row = out.ptr<float>(j);
          const Eigen::Vector2d* ray_top = &rayAt(f, 0, j);
          const Eigen::Vector2d* ray_bottom = ray_top + (W + 1);
          for (int i = tx * kTile; i < std::min(W, (tx + 1) * kTile); ++i) {
            const size_t pixel = static_cast<size_t>(j) * W + i;
            const int surface = m.centre_surface[pixel];
            if (surface < 0 || m.footprint_mm[pixel] >= 1e3f) continue;
            if (std::abs(n.dot(m.centre_point[pixel]) + d) > reach + 2 * m.footprint_mm[pixel])
              continue;
            // One surface, one print region: the sheet's Gaussian is smooth across the pixel,
            // so kLaserSamples^2 samples on that surface suffice; shading and shadow from the
            // centre.
            const PreparedSurface& ps = m.surfaces[static_cast<size_t>(surface)];
            const Eigen::Vector3d centre = m.centre_point[pixel].cast<double>();
            const Eigen::Vector2d l = ps.to_local * (centre - ps.origin);
            if (shadowed(m.surfaces, surface, centre, laser.source)) continue;
            const double albedo = render::regionOf(ps, l.x(), l.y()).albedo;
            const double cos_in = std::abs(ps.normal.dot((laser.source - centre).normalized()));
            const double scale = laser.power * albedo * cos_in;
            double sum = 0;
            for (int b = 0; b < kLaserSamples; ++b)
              for (int a = 0; a < kLaserSamples; ++a) {
                const Eigen::Vector2d r =
                    pixelRay(ray_top[i], ray_top[i + 1], ray_bottom[i], ray_bottom[i + 1],
                             (a + 0.5) / kLaserSamples, (b + 0.5) / kLaserSamples);
                const double dd = ps.inv_depth(r.x(), r.y());
                if (!(dd > 0)) continue;
                const double t = 1.0 / dd;
                bool inside = true;
                for (const Linear& e : ps.edges) inside = inside && e(r.x(), r.y()) >= 0;
                if (!inside) continue;
                const double z =
                    (t * laser.normal.dot(Eigen::Vector3d(r.x(), r.y(), 1.0)) + laser.d) /
                    laser.sigma_mm;
                sum += scale * std::exp(-0.5 * z * z);
              }
            row[i] += static_cast<float>(sum / (kLaserSamples * kLaserSamples));
          }
        }
      }
      // Edge pixels: all N x N samples, unless no sample can come within the Gaussian's cut.
      for (const Impl::EdgePixel& e : m.tile_edges[static_cast<size_t>(tile)]) {
        if (e.bounded) {
          double lo, hi;
          boxDistance(e.lo, e.hi, &lo, &hi);
          if (lo > cutoff || hi < -cutoff) continue;
        }
        const int i = e.pixel % W, j = e.pixel / W;
        const Eigen::Vector2d& r00 = rayAt(f, i, j);
        const Eigen::Vector2d& r10 = rayAt(f, i + 1, j);
        const Eigen::Vector2d& r01 = rayAt(f, i, j + 1);
        const Eigen::Vector2d& r11 = rayAt(f, i + 1, j + 1);
        double sum = 0;
        for (int b = 0; b < N; ++b)
          for (int a = 0; a < N; ++a) {
            const Eigen::Vector2d r = pixelRay(r00, r10, r01, r11, (a + 0.5) / N, (b + 0.5) / N);
            const RayHit h = render::nearestHit(m.surfaces, cand, r.x(), r.y());
            if (h.surface < 0) continue;
            sum += laserShade(m.surfaces, h, h.t * Eigen::Vector3d(r.x(), r.y(), 1.0), laser);
          }
        out.ptr<float>(j)[i] += static_cast<float>(sum / (N * N));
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
  const int H = radiance.rows;
  cv::Mat signal(radiance.size(), CV_32F), normal;
  // The noise is drawn in one sequence (the same draws as ever), on one thread while the
  // others blur.
  std::function<void()> draw;
  if (noise) {
    normal.create(radiance.size(), CV_32F);
    draw = [&] {
      cv::RNG rng(seed ^ 0x9e3779b97f4a7c15ULL);
      rng.fill(normal, cv::RNG::NORMAL, 0.0, 1.0);
    };
  }
  parallelChunks(
      H, kExposeRows, threads(),
      [&](int j0, int j1) {
        // A band of rows: the blur reads the rows around it from the whole image.
        const cv::Mat src = radiance.rowRange(j0, j1);
        cv::Mat dst = signal.rowRange(j0, j1);
        if (camera_.blur_sigma_px > 0)
          cv::GaussianBlur(src, dst, cv::Size(0, 0), camera_.blur_sigma_px, 0, cv::BORDER_REFLECT);
        else
          src.copyTo(dst);
        dst = dst * gain + camera_.black_level_dn;
      },
      draw);
  const double dn_per_electron =
      camera_.full_well_electrons > 0 ? full_scale / camera_.full_well_electrons : 0.0;
  const double read_var = camera_.read_noise_dn * camera_.read_noise_dn;
  cv::Mat out(radiance.size(), camera_.bit_depth == 8 ? CV_8U : CV_16U);
  parallelChunks(H, kExposeRows, threads(), [&](int j0, int j1) {
    cv::Mat band = signal.rowRange(j0, j1);
    if (noise) {
      for (int j = j0; j < j1; ++j) {
        float* s = signal.ptr<float>(j);
        const float* nn = normal.ptr<float>(j);
        for (int i = 0; i < signal.cols; ++i) {
          const double shot_var = std::max(0.0, s[i] - camera_.black_level_dn) * dn_per_electron;
          s[i] += static_cast<float>(std::sqrt(shot_var + read_var) * nn[i]);
        }
      }
    }
    cv::Mat o = out.rowRange(j0, j1);
    band.convertTo(o, out.type());  // rounds and saturates
    if (camera_.bit_depth == 12) cv::min(o, 4095, o);
  });
  return out;
}

cv::Mat Renderer::render(const Scene& scene, uint64_t seed, const LaserSheet* laser,
                         bool noise) const {
  const StaticScene prepared(*this, scene);
  return expose(laser ? prepared.radiance(*laser) : prepared.baseRadiance(), seed, noise);
}

}  // namespace stria::sim
