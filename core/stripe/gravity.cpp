#include "core/stripe/gravity.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace stria::stripe_internal {

template <typename T>
bool gravityCentre(const T* line, int n, const Profile& p, double window_fwhm,
                   double threshold_fraction, double& centre) {
  const int half = std::max(1, static_cast<int>(std::ceil(window_fwhm * p.width())));
  const int a = std::max(0, p.peak_pos - half), b = std::min(n - 1, p.peak_pos + half);
  const double level = p.background + threshold_fraction * p.contrast;
  double sw = 0, swx = 0;
  for (int i = a; i <= b; ++i) {
    const double w = line[i] - level;
    if (w <= 0) continue;
    sw += w;
    swx += w * (i - p.peak_pos);
  }
  if (!(sw > 0)) return false;
  centre = p.peak_pos + swx / sw;
  return true;
}

template bool gravityCentre<std::uint8_t>(const std::uint8_t*, int, const Profile&, double, double,
                                          double&);
template bool gravityCentre<std::uint16_t>(const std::uint16_t*, int, const Profile&, double,
                                           double, double&);

}  // namespace stria::stripe_internal
