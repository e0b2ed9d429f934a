#include "widgets/plot_ticks.h"

#include <algorithm>
#include <cmath>

namespace stria::widgets {

double niceTickStep(double lo, double hi, int target_count) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return 0.0;
  const double span = std::abs(hi - lo);
  if (!(span > 0.0) || !std::isfinite(span)) return 0.0;
  const int count = std::clamp(target_count, 1, 100);
  const double raw = span / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalised = raw / magnitude;  // in [1, 10)
  double nice = 10.0;
  if (normalised < 1.5)
    nice = 1.0;
  else if (normalised < 3.0)
    nice = 2.0;
  else if (normalised < 7.0)
    nice = 5.0;
  return nice * magnitude;
}

std::vector<double> niceTicks(double lo, double hi, int target_count) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (lo > hi) std::swap(lo, hi);
  if (lo == hi) return {lo};
  const double step = niceTickStep(lo, hi, target_count);
  if (!(step > 0.0)) return {};
  const double tolerance = step * 1e-9;
  const double first = std::ceil((lo - tolerance) / step);
  const double last = std::floor((hi + tolerance) / step);
  std::vector<double> ticks;
  for (double k = first; k <= last && ticks.size() < 1000; k += 1.0) {
    double value = k * step;
    if (std::abs(value) < tolerance) value = 0.0;
    ticks.push_back(value);
  }
  return ticks;
}

QString formatTick(double value, double step) {
  if (!std::isfinite(value)) return QString::number(value);
  if (std::abs(value) < std::abs(step) * 1e-9) value = 0.0;
  const double magnitude = std::max(std::abs(value), std::abs(step));
  if (magnitude >= 1e6 || (step > 0.0 && step < 1e-4)) {
    QString text = QString::number(value, 'g', 4);
    return text == QLatin1String("-0") ? QStringLiteral("0") : text;
  }
  int decimals = 0;
  if (step > 0.0 && std::isfinite(step))
    decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  QString text = QString::number(value, 'f', decimals);
  // "-0.0" and friends: a negative value that rounds to zero.
  if (text.startsWith(QLatin1Char('-')) &&
      text.mid(1).count(QLatin1Char('0')) + text.mid(1).count(QLatin1Char('.')) == text.size() - 1)
    text.remove(0, 1);
  return text;
}

}  // namespace stria::widgets
