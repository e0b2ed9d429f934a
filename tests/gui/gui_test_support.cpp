#include "gui/gui_test_support.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

namespace stria::test {

bool waitUntil(const std::function<bool()>& done, int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  while (!done()) {
    if (timer.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
  return true;
}

int nonBackgroundPixels(const QImage& image) {
  if (image.isNull()) return 0;
  const QRgb background = image.pixel(0, 0);
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.pixel(x, y) != background) ++count;
  return count;
}

}  // namespace stria::test
