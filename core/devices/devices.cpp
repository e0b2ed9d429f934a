#include <chrono>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/devices/galvo_laser.h"
#include "core/devices/robot.h"

namespace stria::devices {

void checkVoltage(double volts, const std::pair<double, double>& range) {
  if (volts >= range.first && volts <= range.second) return;
  std::ostringstream m;
  m << "galvo: " << volts << " V is outside the range [" << range.first << ", " << range.second
    << "] V; nothing was sent";
  throw std::out_of_range(m.str());
}

bool waitUntilStopped(Robot& robot, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (robot.status().moving) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace stria::devices
