#pragma once
// Axis ticks for the plot widgets: "nice" values (1, 2 or 5 times a power of ten) and their labels.
#include <QString>
#include <vector>

namespace stria::widgets {

// The 1-2-5 step closest to (hi - lo) / target_count; 0 when the span is empty or not finite.
double niceTickStep(double lo, double hi, int target_count);

// The multiples of niceTickStep(lo, hi, target_count) inside [lo, hi] (ends included up to
// rounding), ascending. lo > hi is swapped; lo == hi gives {lo}; non-finite input gives {}.
// Values near zero are exactly 0. Example: niceTicks(0, 10, 5) = {0, 2, 4, 6, 8, 10}.
std::vector<double> niceTicks(double lo, double hi, int target_count);

// Tick label for `value` on an axis with tick spacing `step`: as many decimals as the step needs
// (0.2 -> "0.6", 5 -> "15"), exponent notation for very large or small magnitudes, never "-0".
QString formatTick(double value, double step);

}  // namespace stria::widgets
