#pragma once
// The progress callback every long operation takes: fraction in [0, 1] and what is being done.
// Returning false asks the operation to stop; it then throws stria::Cancelled.
#include <functional>
#include <stdexcept>
#include <string_view>

namespace stria {

using Progress = std::function<bool(double fraction, std::string_view what)>;

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled by the user") {}
};

// Calls `progress` if set; throws Cancelled when it returns false.
inline void reportProgress(const Progress& progress, double fraction, std::string_view what) {
  if (progress && !progress(fraction, what)) throw Cancelled();
}

// `progress` seen by a sub-step that covers [from, to] of the whole.
inline Progress scaledProgress(const Progress& progress, double from, double to) {
  if (!progress) return {};
  return [=](double f, std::string_view what) { return progress(from + (to - from) * f, what); };
}

}  // namespace stria
