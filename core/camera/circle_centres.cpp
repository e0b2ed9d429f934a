#include "core/camera/circle_centres.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>

namespace stria {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Bilinear grey value at (u, v) (pixel centres at integers); NaN outside the image.
double sample(const cv::Mat& gray, double u, double v) {
  if (!(u >= 0 && v >= 0 && u <= gray.cols - 1.001 && v <= gray.rows - 1.001)) return kNaN;
  const int x = static_cast<int>(u), y = static_cast<int>(v);
  const double fx = u - x, fy = v - y;
  const uchar* r0 = gray.ptr<uchar>(y) + x;
  const uchar* r1 = gray.ptr<uchar>(y + 1) + x;
  return (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
}

cv::Point2d apply(const cv::Matx33d& H, const cv::Point2d& p) {
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Smallest distance between two grid points (board units).
double minPointDistance(const std::vector<cv::Point3f>& obj) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < obj.size(); ++a)
    for (size_t b = a + 1; b < obj.size(); ++b)
      best = std::min<double>(best, std::hypot(obj[a].x - obj[b].x, obj[a].y - obj[b].y));
  return best;
}

// Algebraic (Kasa) circle fit; returns false for fewer than 3 points or a degenerate set.
bool fitCircle(const std::vector<cv::Point2d>& pts, cv::Point2d* c, double* r) {
  if (pts.size() < 3) return false;
  cv::Mat A(static_cast<int>(pts.size()), 3, CV_64F), b(static_cast<int>(pts.size()), 1, CV_64F);
  for (int i = 0; i < A.rows; ++i) {
    const cv::Point2d& p = pts[static_cast<size_t>(i)];
    A.at<double>(i, 0) = p.x;
    A.at<double>(i, 1) = p.y;
    A.at<double>(i, 2) = 1;
    b.at<double>(i) = -(p.x * p.x + p.y * p.y);
  }
  cv::Mat x;
  if (!cv::solve(A, b, x, cv::DECOMP_SVD)) return false;
  c->x = -x.at<double>(0) / 2;
  c->y = -x.at<double>(1) / 2;
  const double r2 = c->x * c->x + c->y * c->y - x.at<double>(2);
  if (!(r2 > 0)) return false;
  *r = std::sqrt(r2);
  return true;
}

struct Fit {
  bool ok = false;
  cv::Point2d centre;  // board units, relative to the circle's nominal centre
  double radius = 0;   // board units
};

// One circle: edge points along rays in the board plane around `origin` (board units), mapped
// to the image by H. `radius` <= 0: unknown (first round), estimated from the first edge
// crossing of each ray. `d_min`: distance to the nearest other circle centre.
Fit fitEdge(const cv::Mat& gray, const cv::Matx33d& H, const cv::Point2d& origin, double radius,
            double d_min) {
  Fit fit;
  const cv::Point2d o_img = apply(H, origin);
  const double px_per_unit = 0.5 * (cv::norm(apply(H, origin + cv::Point2d(1, 0)) - o_img) +
                                    cv::norm(apply(H, origin + cv::Point2d(0, 1)) - o_img));
  if (!(px_per_unit > 0)) return fit;
  const double unit_per_px = 1 / px_per_unit;
  const double dt = 0.3 * unit_per_px;  // sampling step along a ray
  const double b = 2.0 * unit_per_px;   // half width of a blurred edge
  const bool known = radius > 0;
  // Rays end before the nearest neighbour's edge can be reached.
  const double t_max = known ? std::min(radius + 4 * b, d_min - radius - b) : 0.5 * d_min;
  if (known && t_max < radius + b) return fit;  // circles (nearly) touch: no background
  const double r_px = (known ? radius : 0.25 * d_min) * px_per_unit;
  const int rays = std::clamp(static_cast<int>(std::lround(M_PI * r_px)), 24, 128);
  const int steps = static_cast<int>(t_max / dt) + 1;

  std::vector<std::vector<double>> prof(static_cast<size_t>(rays));
  std::vector<double> inner;
  const double t_inner = known ? std::max(0.3 * radius, radius - 2 * b) : 0.25 * t_max;
  for (int a = 0; a < rays; ++a) {
    const double th = 2 * M_PI * a / rays, ca = std::cos(th), sa = std::sin(th);
    auto& p = prof[static_cast<size_t>(a)];
    p.resize(static_cast<size_t>(steps));
    for (int s = 0; s < steps; ++s) {
      const double t = s * dt;
      const cv::Point2d q = apply(H, origin + cv::Point2d(t * ca, t * sa));
      p[static_cast<size_t>(s)] = sample(gray, q.x, q.y);
      if (t < t_inner && !std::isnan(p[static_cast<size_t>(s)]))
        inner.push_back(p[static_cast<size_t>(s)]);
    }
  }
  const double dark = median(inner);
  if (std::isnan(dark)) return fit;

  std::vector<cv::Point2d> edge;
  for (int a = 0; a < rays; ++a) {
    const auto& p = prof[static_cast<size_t>(a)];
    // The background level of this ray: beyond the edge when the radius is known, else the
    // brightest (lightly smoothed) sample.
    double bright = kNaN;
    if (known) {
      std::vector<double> out;
      for (int s = 0; s < steps; ++s)
        if (s * dt >= radius + 2 * b && !std::isnan(p[static_cast<size_t>(s)]))
          out.push_back(p[static_cast<size_t>(s)]);
      if (out.size() < 2) {
        out.clear();
        for (int s = 0; s < steps; ++s)
          if (s * dt >= radius + b && !std::isnan(p[static_cast<size_t>(s)]))
            out.push_back(p[static_cast<size_t>(s)]);
      }
      bright = median(out);
    } else {
      for (int s = 1; s + 1 < steps; ++s) {
        const double m = (p[static_cast<size_t>(s - 1)] + p[static_cast<size_t>(s)] +
                          p[static_cast<size_t>(s + 1)]) /
                         3;
        if (!std::isnan(m) && !(m <= bright)) bright = m;
      }
    }
    if (std::isnan(bright) || bright - dark < 8) continue;  // too little contrast on this ray
    const double mid = 0.5 * (dark + bright);
    // Upward crossings of the mid level; the one nearest the expected radius (the first one
    // when the radius is unknown) is the circle's edge.
    double best_t = kNaN;
    for (int s = 0; s + 1 < steps; ++s) {
      const double p0 = p[static_cast<size_t>(s)], p1 = p[static_cast<size_t>(s + 1)];
      if (std::isnan(p0) || std::isnan(p1) || !(p0 < mid && p1 >= mid)) continue;
      const double t = (s + (mid - p0) / (p1 - p0)) * dt;
      if (!known) {
        best_t = t;
        break;
      }
      if (std::isnan(best_t) || std::abs(t - radius) < std::abs(best_t - radius)) best_t = t;
    }
    if (std::isnan(best_t)) continue;
    const double th = 2 * M_PI * a / rays;
    edge.emplace_back(best_t * std::cos(th), best_t * std::sin(th));
  }
  if (static_cast<int>(edge.size()) < rays / 2) return fit;

  // Robust circle fit: drop edge points far from the fitted circle (a laser line, a glint).
  cv::Point2d c;
  double r = 0;
  std::vector<cv::Point2d> in = edge;
  for (int round = 0; round < 3; ++round) {
    if (!fitCircle(in, &c, &r)) return fit;
    std::vector<double> res;
    for (const auto& e : edge) res.push_back(std::abs(cv::norm(e - c) - r));
    const double thr = std::max(3 * 1.4826 * median(res), 0.3 * unit_per_px);
    in.clear();
    for (size_t k = 0; k < edge.size(); ++k)
      if (res[k] <= thr) in.push_back(edge[k]);
    if (static_cast<int>(in.size()) < rays / 2) return fit;
  }
  if (!fitCircle(in, &c, &r)) return fit;
  if (cv::norm(c) > 0.5 * r || (known && std::abs(r - radius) > 0.5 * radius)) return fit;
  fit.ok = true;
  fit.centre = c;
  fit.radius = r;
  return fit;
}

}  // namespace

CircleRefinement refineCircleCentres(const cv::Mat& gray, const BoardSpec& board,
                                     std::vector<cv::Point2f>* centres) {
  CircleRefinement out;
  const auto obj3 = board.objectPoints();
  const size_t n = obj3.size();
  if (gray.type() != CV_8UC1 || centres->size() != n || n < 4) return out;
  std::vector<cv::Point2d> obj;
  for (const auto& p : obj3) obj.emplace_back(p.x, p.y);
  const double d_min = minPointDistance(obj3);
  // Each circle's homography comes from the centres within this board distance of it: local
  // enough to follow lens distortion, wide enough to average the centres' noise.
  std::vector<std::vector<size_t>> near(n);
  for (size_t k = 0; k < n; ++k) {
    for (size_t m = 0; m < n; ++m)
      if (cv::norm(obj[m] - obj[k]) <= 2.01 * d_min) near[k].push_back(m);
    if (near[k].size() < 8) {
      near[k].resize(n);
      for (size_t m = 0; m < n; ++m) near[k][m] = m;
    }
  }
  std::vector<cv::Point2d> img(n);
  for (size_t k = 0; k < n; ++k) img[k] = (*centres)[k];
  std::vector<double> radius(n, 0.0);
  std::vector<bool> ok(n, false);
  for (int it = 0; it < 6; ++it) {
    out.iterations = it + 1;
    std::vector<cv::Point2d> next = img;
    double shift = 0;
    for (size_t k = 0; k < n; ++k) {
      std::vector<cv::Point2d> src, dst;
      for (size_t m : near[k]) {
        src.push_back(obj[m]);
        dst.push_back(img[m]);
      }
      const cv::Mat Hm = cv::findHomography(src, dst, 0);
      if (Hm.empty()) continue;
      const cv::Matx33d H(Hm);
      Fit f = fitEdge(gray, H, obj[k], radius[k], d_min);
      if (!f.ok && radius[k] > 0) f = fitEdge(gray, H, obj[k], 0, d_min);
      ok[k] = f.ok;
      if (!f.ok) continue;
      radius[k] = f.radius;
      next[k] = apply(H, obj[k] + f.centre);
      shift = std::max(shift, cv::norm(next[k] - img[k]));
    }
    img = next;
    if (shift < 1e-3) break;
  }
  for (size_t k = 0; k < n; ++k) {
    (*centres)[k] = cv::Point2f(static_cast<float>(img[k].x), static_cast<float>(img[k].y));
    out.refined += ok[k] ? 1 : 0;
  }
  return out;
}

}  // namespace stria
