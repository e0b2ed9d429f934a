#pragma once
// Internal: Steger's centre from derivatives of the Gaussian-smoothed image, evaluated only in a
// small window around a candidate (never over the whole frame).
#include <opencv2/core.hpp>

#include <vector>

namespace stria::stripe_internal {

// Sampled Gaussian and its 1st/2nd derivative kernels, radius R = ceil(3 sigma), for kPhases + 1
// sub-pixel phases f = k / kPhases - 0.5 (evaluation at x = i + f). Each kernel is stored padded
// with zeros to `width()` (a multiple of 8) so the column loops vectorise.
class StegerKernels {
 public:
  static constexpr int kPhases = 32;
  explicit StegerKernels(double sigma);
  double sigma() const { return sigma_; }
  int radius() const { return radius_; }
  int width() const { return width_; }
  // order 0, 1 or 2; phase in [0, kPhases].
  const float* kernel(int order, int phase) const {
    return &w_[(static_cast<size_t>(phase) * 3 + order) * width_];
  }

 private:
  double sigma_;
  int radius_, width_;
  std::vector<float> w_;
};

// Cached per thread (the kernels depend only on sigma).
const StegerKernels& stegerKernels(double sigma);

// Smoothed value and derivatives at a point (u right, v down).
struct Derivatives {
  double f = 0, fu = 0, fv = 0, fuu = 0, fuv = 0, fvv = 0;
};

// At (i + fu, j + fv) with fu/fv the phases ku/kv; the image is border-replicated.
template <typename T>
Derivatives derivativesAt(const cv::Mat& image, int i, int j, int ku, int kv,
                          const StegerKernels& k);

// Ridge normal (unit, eigenvector of the most negative Hessian eigenvalue) and that eigenvalue.
struct Ridge {
  double nu = 1, nv = 0, lambda = 0;
};
Ridge ridgeOf(const Derivatives& d);

// Newton iteration of Steger's Taylor step from (u0, v0). False when the point is not on a
// bright ridge (lambda >= 0) or the centre runs away (> 2.5 px).
struct StegerCentre {
  double u = 0, v = 0;
  Ridge ridge;
};
template <typename T>
bool stegerCentre(const cv::Mat& image, double u0, double v0, const StegerKernels& k,
                  StegerCentre& out);

}  // namespace stria::stripe_internal
