#include "core/camera/board.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace stria {

namespace {

const char* kExpectedForm =
    "expected TYPE:COLSxROWS:SPACING_MM with TYPE chessboard, circles or acircles, e.g. "
    "\"chessboard:9x6:25\", \"circles:7x7:37.5\", \"acircles:4x11:20\"";

[[noreturn]] void fail(const std::string& spec, const std::string& why) {
  throw std::invalid_argument("board spec \"" + spec + "\": " + why + "; " + kExpectedForm);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Parses a whole string as a positive int (digits only).
bool parsePositiveInt(const std::string& s, int* out) {
  if (s.empty() || s.size() > 6) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  *out = std::stoi(s);
  return *out > 0;
}

bool parsePositiveDouble(const std::string& s, double* out) {
  if (s.empty()) return false;
  std::istringstream in(s);
  in.imbue(std::locale::classic());
  double v = 0;
  in >> v;
  if (in.fail()) return false;
  in >> std::ws;
  if (!in.eof()) return false;
  if (!std::isfinite(v) || !(v > 0)) return false;
  *out = v;
  return true;
}

}  // namespace

const char* boardTypeName(BoardType type) {
  switch (type) {
    case BoardType::Chessboard:
      return "chessboard";
    case BoardType::Circles:
      return "circles";
    case BoardType::AsymmetricCircles:
      return "acircles";
  }
  return "unknown";
}

BoardSpec BoardSpec::parse(const std::string& spec) {
  const size_t c1 = spec.find(':');
  const size_t c2 = c1 == std::string::npos ? std::string::npos : spec.find(':', c1 + 1);
  if (c1 == std::string::npos || c2 == std::string::npos ||
      spec.find(':', c2 + 1) != std::string::npos)
    fail(spec, "needs exactly three ':'-separated fields");
  const std::string type = lower(spec.substr(0, c1));
  const std::string size = lower(spec.substr(c1 + 1, c2 - c1 - 1));
  const std::string spacing = spec.substr(c2 + 1);

  BoardSpec b;
  if (type == "chessboard")
    b.type = BoardType::Chessboard;
  else if (type == "circles")
    b.type = BoardType::Circles;
  else if (type == "acircles")
    b.type = BoardType::AsymmetricCircles;
  else
    fail(spec, "unknown board type \"" + spec.substr(0, c1) + "\"");

  const size_t x = size.find('x');
  if (x == std::string::npos || !parsePositiveInt(size.substr(0, x), &b.cols) ||
      !parsePositiveInt(size.substr(x + 1), &b.rows))
    fail(spec, "size \"" + spec.substr(c1 + 1, c2 - c1 - 1) +
                   "\" is not COLSxROWS with positive integers");
  if (!parsePositiveDouble(spacing, &b.spacing_mm))
    fail(spec, "spacing \"" + spacing + "\" is not a positive number of millimetres");
  try {
    b.check();
  } catch (const std::invalid_argument& e) {
    fail(spec, e.what());
  }
  return b;
}

void BoardSpec::check() const {
  const int min_count = type == BoardType::Chessboard ? 2 : (type == BoardType::Circles ? 2 : 1);
  if (cols < min_count || rows < 2)
    throw std::invalid_argument(std::string("board ") + boardTypeName(type) + ": " +
                                std::to_string(cols) + "x" + std::to_string(rows) +
                                " is too small (need at least " + std::to_string(min_count) +
                                " columns and 2 rows)");
  if (!std::isfinite(spacing_mm) || !(spacing_mm > 0))
    throw std::invalid_argument(std::string("board ") + boardTypeName(type) +
                                ": spacing_mm must be positive");
}

std::string BoardSpec::toString() const {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(std::numeric_limits<double>::max_digits10);
  out << boardTypeName(type) << ':' << cols << 'x' << rows << ':';
  // Shortest fixed-point representation that round-trips ("25", "37.5", "0.30000000000000004").
  auto roundTrips = [&](const std::string& text) {
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    double back = 0;
    in >> back;
    return !in.fail() && back == spacing_mm;
  };
  if (std::abs(spacing_mm) < 1e15) {
    for (int decimals = 0; decimals <= 20; ++decimals) {
      std::ostringstream s;
      s.imbue(std::locale::classic());
      s << std::fixed;
      s.precision(decimals);
      s << spacing_mm;
      if (roundTrips(s.str())) return out.str() + s.str();
    }
  }
  out << spacing_mm;  // general notation with max_digits10 always round-trips
  return out.str();
}

cv::Size BoardSpec::patternSize() const { return {cols, rows}; }

std::array<cv::Point2d, 4> BoardSpec::patternCorners() const {
  const auto object = objectPoints();
  double x0 = object[0].x, y0 = object[0].y, x1 = x0, y1 = y0;
  for (const auto& p : object) {
    x0 = std::min<double>(x0, p.x);
    y0 = std::min<double>(y0, p.y);
    x1 = std::max<double>(x1, p.x);
    y1 = std::max<double>(y1, p.y);
  }
  const double s = spacing_mm;
  return {cv::Point2d(x0 - s, y0 - s), cv::Point2d(x1 + s, y0 - s), cv::Point2d(x1 + s, y1 + s),
          cv::Point2d(x0 - s, y1 + s)};
}

std::vector<cv::Point3f> BoardSpec::objectPoints() const {
  check();
  std::vector<cv::Point3f> pts;
  pts.reserve(static_cast<size_t>(cols) * static_cast<size_t>(rows));
  const double s = spacing_mm;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double xj = type == BoardType::AsymmetricCircles ? (2 * j + i % 2) * s : j * s;
      pts.emplace_back(static_cast<float>(xj), static_cast<float>(i * s), 0.f);
    }
  return pts;
}

}  // namespace stria
