#include "core/camera/board.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <locale>
#include <opencv2/aruco/dictionary.hpp>
#include <sstream>
#include <stdexcept>

namespace stria {

namespace {

const char* kExpectedForm =
    "expected TYPE:COLSxROWS:SPACING_MM with TYPE chessboard, circles or acircles, e.g. "
    "\"chessboard:9x6:25\", \"circles:7x7:37.5\", \"acircles:4x11:20\", or "
    "charuco:COLSxROWS:SQUARE_MM:MARKER_MM:DICT (squares counted), e.g. "
    "\"charuco:12x9:60:45:DICT_5X5_100\"";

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

// Shortest fixed-point text of v that reads back exactly ("25", "37.5", "0.30000000000000004").
std::string numberText(double v) {
  auto roundTrips = [&](const std::string& text) {
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    double back = 0;
    in >> back;
    return !in.fail() && back == v;
  };
  if (std::abs(v) < 1e15) {
    for (int decimals = 0; decimals <= 20; ++decimals) {
      std::ostringstream s;
      s.imbue(std::locale::classic());
      s << std::fixed;
      s.precision(decimals);
      s << v;
      if (roundTrips(s.str())) return s.str();
    }
  }
  std::ostringstream out;  // general notation with max_digits10 always round-trips
  out.imbue(std::locale::classic());
  out.precision(std::numeric_limits<double>::max_digits10);
  out << v;
  return out.str();
}

std::vector<std::string> splitFields(const std::string& spec) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (;;) {
    const size_t colon = spec.find(':', start);
    fields.push_back(spec.substr(start, colon == std::string::npos ? colon : colon - start));
    if (colon == std::string::npos) return fields;
    start = colon + 1;
  }
}

}  // namespace

const std::vector<CharucoDictionary>& charucoDictionaries() {
  namespace a = cv::aruco;
  static const std::vector<CharucoDictionary> table = {
      {"DICT_4X4_50", a::DICT_4X4_50, 50},
      {"DICT_4X4_100", a::DICT_4X4_100, 100},
      {"DICT_4X4_250", a::DICT_4X4_250, 250},
      {"DICT_4X4_1000", a::DICT_4X4_1000, 1000},
      {"DICT_5X5_50", a::DICT_5X5_50, 50},
      {"DICT_5X5_100", a::DICT_5X5_100, 100},
      {"DICT_5X5_250", a::DICT_5X5_250, 250},
      {"DICT_5X5_1000", a::DICT_5X5_1000, 1000},
      {"DICT_6X6_50", a::DICT_6X6_50, 50},
      {"DICT_6X6_100", a::DICT_6X6_100, 100},
      {"DICT_6X6_250", a::DICT_6X6_250, 250},
      {"DICT_6X6_1000", a::DICT_6X6_1000, 1000},
      {"DICT_7X7_50", a::DICT_7X7_50, 50},
      {"DICT_7X7_100", a::DICT_7X7_100, 100},
      {"DICT_7X7_250", a::DICT_7X7_250, 250},
      {"DICT_7X7_1000", a::DICT_7X7_1000, 1000},
      {"DICT_ARUCO_ORIGINAL", a::DICT_ARUCO_ORIGINAL, 1024},
      {"DICT_APRILTAG_16h5", a::DICT_APRILTAG_16h5, 30},
      {"DICT_APRILTAG_25h9", a::DICT_APRILTAG_25h9, 35},
      {"DICT_APRILTAG_36h10", a::DICT_APRILTAG_36h10, 2320},
      {"DICT_APRILTAG_36h11", a::DICT_APRILTAG_36h11, 587},
  };
  return table;
}

const CharucoDictionary* findCharucoDictionary(const std::string& name) {
  for (const auto& d : charucoDictionaries())
    if (lower(d.name) == lower(name)) return &d;
  return nullptr;
}

const char* boardTypeName(BoardType type) {
  switch (type) {
    case BoardType::Chessboard:
      return "chessboard";
    case BoardType::Circles:
      return "circles";
    case BoardType::AsymmetricCircles:
      return "acircles";
    case BoardType::Charuco:
      return "charuco";
  }
  return "unknown";
}

BoardSpec BoardSpec::parse(const std::string& spec) {
  const std::vector<std::string> f = splitFields(spec);
  const std::string type = lower(f[0]);
  BoardSpec b;
  if (type == "chessboard")
    b.type = BoardType::Chessboard;
  else if (type == "circles")
    b.type = BoardType::Circles;
  else if (type == "acircles")
    b.type = BoardType::AsymmetricCircles;
  else if (type == "charuco")
    b.type = BoardType::Charuco;
  else if (f.size() == 3 || f.size() == 5)
    fail(spec, "unknown board type \"" + f[0] + "\"");
  if (b.type == BoardType::Charuco) {
    if (f.size() != 5) fail(spec, "a charuco board needs exactly five ':'-separated fields");
  } else if (f.size() != 3) {
    fail(spec, "needs exactly three ':'-separated fields");
  }

  const std::string size = lower(f[1]);
  const size_t x = size.find('x');
  if (x == std::string::npos || !parsePositiveInt(size.substr(0, x), &b.cols) ||
      !parsePositiveInt(size.substr(x + 1), &b.rows))
    fail(spec, "size \"" + f[1] + "\" is not COLSxROWS with positive integers");
  if (!parsePositiveDouble(f[2], &b.spacing_mm))
    fail(spec, (b.type == BoardType::Charuco ? "square size \"" : "spacing \"") + f[2] +
                   "\" is not a positive number of millimetres");
  if (b.type == BoardType::Charuco) {
    if (!parsePositiveDouble(f[3], &b.marker_mm))
      fail(spec, "marker size \"" + f[3] + "\" is not a positive number of millimetres");
    const CharucoDictionary* dict = findCharucoDictionary(f[4]);
    if (!dict) {
      std::string names;
      for (const auto& d : charucoDictionaries())
        names += (names.empty() ? "" : ", ") + std::string(d.name);
      fail(spec, "unknown ArUco dictionary \"" + f[4] + "\" (known: " + names + ")");
    }
    b.dictionary = dict->name;
  }
  try {
    b.check();
  } catch (const std::invalid_argument& e) {
    fail(spec, e.what());
  }
  return b;
}

void BoardSpec::check() const {
  if (type == BoardType::Charuco) {
    if (cols < 3 || rows < 3 || pointCount() < 6)
      throw std::invalid_argument("board charuco: " + std::to_string(cols) + "x" +
                                  std::to_string(rows) +
                                  " squares is too small (need at least 3 in each direction and "
                                  "6 inner corners)");
    if (!std::isfinite(spacing_mm) || !(spacing_mm > 0))
      throw std::invalid_argument("board charuco: the square size must be positive");
    if (!std::isfinite(marker_mm) || !(marker_mm > 0) || !(marker_mm < spacing_mm))
      throw std::invalid_argument("board charuco: the marker size (" + numberText(marker_mm) +
                                  " mm) must be positive and smaller than the square (" +
                                  numberText(spacing_mm) + " mm)");
    const CharucoDictionary* dict = findCharucoDictionary(dictionary);
    if (!dict)
      throw std::invalid_argument("board charuco: unknown ArUco dictionary \"" + dictionary + "\"");
    const int markers = cols * rows / 2;
    if (dict->markers < markers)
      throw std::invalid_argument("board charuco: " + std::to_string(cols) + "x" +
                                  std::to_string(rows) + " squares need " +
                                  std::to_string(markers) + " markers but " + dict->name + " has " +
                                  std::to_string(dict->markers));
    return;
  }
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
  std::string out = std::string(boardTypeName(type)) + ':' + std::to_string(cols) + 'x' +
                    std::to_string(rows) + ':' + numberText(spacing_mm);
  if (type == BoardType::Charuco) out += ':' + numberText(marker_mm) + ':' + dictionary;
  return out;
}

cv::Size BoardSpec::patternSize() const { return {pointCols(), pointRows()}; }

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
  pts.reserve(static_cast<size_t>(pointCount()));
  const double s = spacing_mm;
  for (int i = 0; i < pointRows(); ++i)
    for (int j = 0; j < pointCols(); ++j) {
      const double xj = type == BoardType::AsymmetricCircles ? (2 * j + i % 2) * s : j * s;
      pts.emplace_back(static_cast<float>(xj), static_cast<float>(i * s), 0.f);
    }
  return pts;
}

}  // namespace stria
