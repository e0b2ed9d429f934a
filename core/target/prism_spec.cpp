// PrismSpec / PrismLocateOptions validation and the "W,H,L" spec parser.
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/target/prism.h"

namespace stria {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << v;
  return s.str();
}

void requirePositive(double v, const char* field) {
  if (!(v > 0) || !std::isfinite(v))
    throw std::invalid_argument(std::string(field) + " must be finite and > 0 (got " + number(v) +
                                ")");
}

bool isBlank(char c) { return c == ' ' || c == '\t'; }

// Parses one number filling all of [begin, end) apart from surrounding blanks.
bool parseNumber(const char* begin, const char* end, double* out) {
  while (begin < end && isBlank(*begin)) ++begin;
  while (end > begin && isBlank(end[-1])) --end;
  if (begin == end) return false;
  if (*begin == '+') ++begin;  // from_chars rejects a leading '+'
  const auto [ptr, ec] = std::from_chars(begin, end, *out);
  return ec == std::errc() && ptr == end;
}

}  // namespace

void PrismSpec::check() const {
  requirePositive(width_mm, "PrismSpec.width_mm");
  requirePositive(height_mm, "PrismSpec.height_mm");
  requirePositive(length_mm, "PrismSpec.length_mm");
}

PrismSpec parsePrismSpec(const std::string& text) {
  const std::string expected = "\": expected W,H,L or WxHxL in mm, e.g. 60x40x80";
  const bool commas = text.find(',') != std::string::npos;
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (commas ? c == ',' : (c == 'x' || c == 'X'))
      parts.emplace_back();
    else
      parts.back() += c;
  }
  if (parts.size() != 3)
    throw std::invalid_argument("prism spec \"" + text + expected + " (found " +
                                std::to_string(parts.size()) + " values)");
  double v[3];
  for (int i = 0; i < 3; ++i) {
    const std::string& p = parts[i];
    if (!parseNumber(p.data(), p.data() + p.size(), &v[i]))
      throw std::invalid_argument("prism spec \"" + text + expected + " (\"" + p +
                                  "\" is not a number)");
  }
  PrismSpec spec{v[0], v[1], v[2]};
  try {
    spec.check();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("prism spec \"" + text + "\": " + e.what());
  }
  return spec;
}

std::string toString(const PrismSpec& spec) {
  return number(spec.width_mm) + " x " + number(spec.height_mm) + " x " + number(spec.length_mm) +
         " mm";
}

double prismSlantWidth(const PrismSpec& spec) {
  return std::hypot(spec.width_mm / 2, spec.height_mm);
}

double prismSlantNormalAngle(const PrismSpec& spec) {
  constexpr double kPi = 3.14159265358979323846;
  return kPi - 2 * std::atan2(spec.width_mm / 2, spec.height_mm);
}

void PrismLocateOptions::check() const {
  try {
    prism.check();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("PrismLocateOptions.prism: ") + e.what());
  }
  requirePositive(inlier_mm, "PrismLocateOptions.inlier_mm");
  if (!(angle_tol_deg > 0 && angle_tol_deg < 45))
    throw std::invalid_argument("PrismLocateOptions.angle_tol_deg must be in (0, 45) (got " +
                                number(angle_tol_deg) + ")");
  requirePositive(size_tol_mm, "PrismLocateOptions.size_tol_mm");
  if (max_planes < 3 || max_planes > 100)
    throw std::invalid_argument("PrismLocateOptions.max_planes must be in [3, 100] (got " +
                                std::to_string(max_planes) + ")");
  if (!(voxel_mm >= 0) || !std::isfinite(voxel_mm))
    throw std::invalid_argument("PrismLocateOptions.voxel_mm must be finite and >= 0 (got " +
                                number(voxel_mm) + ")");
  if (!(edge_trim_mm >= 0) || !std::isfinite(edge_trim_mm))
    throw std::invalid_argument("PrismLocateOptions.edge_trim_mm must be finite and >= 0 (got " +
                                number(edge_trim_mm) + ")");
}

}  // namespace stria
