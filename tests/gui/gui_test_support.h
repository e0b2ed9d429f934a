#pragma once
// Helpers for the GUI tests: waiting on the event loop, and widget images for pixel checks.
#include <QImage>
#include <QWidget>
#include <functional>

namespace stria::test {

// Processes events until `done()` or `timeout_ms`; returns done().
bool waitUntil(const std::function<bool()>& done, int timeout_ms = 10000);

// Number of pixels of `image` that differ from its top-left pixel's colour (a blank widget has 0).
int nonBackgroundPixels(const QImage& image);

}  // namespace stria::test
