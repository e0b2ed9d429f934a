#pragma once
// Number formatting for target messages (classic locale, fixed decimals).
#include <Eigen/Core>
#include <locale>
#include <sstream>
#include <string>

namespace stria {

inline std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

// "(12.30, -4.00, 801.25)"
inline std::string fixed(const Eigen::Vector3d& p, int decimals) {
  return "(" + fixed(p.x(), decimals) + ", " + fixed(p.y(), decimals) + ", " +
         fixed(p.z(), decimals) + ")";
}

}  // namespace stria
