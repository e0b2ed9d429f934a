#pragma once
// The host clock every Frame::timestamp_s is on (seconds of std::chrono::steady_clock), in one
// place so frames from different backends can be compared.
#include <chrono>

namespace stria::devices {

inline double hostSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace stria::devices
