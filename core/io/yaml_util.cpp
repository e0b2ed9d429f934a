#include "core/io/yaml_util.h"
#include <array>

#include "core/geometry/rotation.h"

#include <charconv>
#include <cmath>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace stria {

std::string formatReal(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::string text;
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact, locale-free
  text.assign(buf, res.ptr);
#else
  for (int precision = 15; precision <= 17; ++precision) {
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out.precision(precision);
    out << v;
    text = out.str();
    std::istringstream in(text);
    in.imbue(std::locale::classic());
    double back = 0;
    if (in >> back && back == v) break;
  }
#endif
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  return text;
}

std::string describeYamlNode(const cv::FileNode& node) {
  if (node.isNone()) return "nothing";
  if (node.isInt()) return std::to_string(static_cast<int>(node));
  if (node.isReal()) return formatReal(static_cast<double>(node));
  if (node.isString()) {
    std::string s = static_cast<std::string>(node);
    if (s.size() > 40) s = s.substr(0, 40) + "...";
    return "\"" + s + "\"";
  }
  if (node.isSeq()) return "a sequence";
  if (node.isMap()) return "a map";
  return "an unsupported value";
}

void writeYamlString(cv::FileStorage& fs, const std::string& key, const std::string& value) {
  const bool trailing_space =
      !value.empty() && std::isspace(static_cast<unsigned char>(value.back()));
  const bool quoted = !value.empty() && (value.front() == '"' || value.front() == '\'');
  if (trailing_space || quoted)
    throw std::invalid_argument("'" + key + "': the text \"" + value +
                                "\" cannot be stored (trailing whitespace or leading quote)");
  cv::write(fs, key, value);
}

YamlMap::YamlMap(const cv::FileNode& node, std::filesystem::path file, std::string where)
    : node_(node), file_(std::move(file)), where_(std::move(where)) {
  if (!node_.isMap()) {
    if (where_.empty())
      throw std::runtime_error("'" + file_.string() + "': expected a map of keys at the top level");
    throw std::runtime_error("'" + file_.string() + "': key '" + where_ +
                             "' must be a map of keys, got " + describeYamlNode(node_));
  }
}

std::string YamlMap::keyPath(std::string_view key) const {
  return where_.empty() ? std::string(key) : where_ + "." + std::string(key);
}

void YamlMap::fail(std::string_view key, const std::string& problem) const {
  throw std::runtime_error("'" + file_.string() + "': key '" + keyPath(key) + "' " + problem);
}

cv::FileNode YamlMap::raw(std::string_view key) const { return node_[std::string(key)]; }

bool YamlMap::has(std::string_view key) const { return !raw(key).isNone(); }

namespace {

bool isNumber(const cv::FileNode& n) { return n.isInt() || n.isReal(); }

}  // namespace

int YamlMap::getInt(std::string_view key) const {
  const cv::FileNode n = raw(key);
  if (n.isNone()) fail(key, "is missing");
  if (n.isInt()) return static_cast<int>(n);
  if (n.isReal()) {
    const double v = static_cast<double>(n);
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) <= 2147483647.0)
      return static_cast<int>(v);
  }
  fail(key, "must be an integer, got " + describeYamlNode(n));
}

double YamlMap::getReal(std::string_view key) const {
  const cv::FileNode n = raw(key);
  if (n.isNone()) fail(key, "is missing");
  if (!isNumber(n)) fail(key, "must be a number, got " + describeYamlNode(n));
  const double v = static_cast<double>(n);
  if (!std::isfinite(v)) fail(key, "must be a finite number, got " + describeYamlNode(n));
  return v;
}

std::string YamlMap::getString(std::string_view key) const {
  const cv::FileNode n = raw(key);
  if (n.isNone()) fail(key, "is missing");
  if (!n.isString()) fail(key, "must be text, got " + describeYamlNode(n));
  return static_cast<std::string>(n);
}

std::string YamlMap::getString(std::string_view key, const std::string& fallback) const {
  return has(key) ? getString(key) : fallback;
}

std::vector<double> YamlMap::getReals(std::string_view key) const {
  const cv::FileNode n = raw(key);
  if (n.isNone()) fail(key, "is missing");
  if (!n.isSeq()) fail(key, "must be a sequence of numbers, got " + describeYamlNode(n));
  std::vector<double> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const cv::FileNode e = n[static_cast<int>(i)];
    const std::string at = std::string(key) + "[" + std::to_string(i) + "]";
    if (!isNumber(e)) fail(at, "must be a number, got " + describeYamlNode(e));
    const double v = static_cast<double>(e);
    if (!std::isfinite(v)) fail(at, "must be a finite number, got " + describeYamlNode(e));
    out.push_back(v);
  }
  return out;
}

std::vector<double> YamlMap::getReals(std::string_view key, std::size_t count) const {
  std::vector<double> out = getReals(key);
  if (out.size() != count)
    fail(key, "must have " + std::to_string(count) + " numbers, got " + std::to_string(out.size()));
  return out;
}

YamlMap YamlMap::getMap(std::string_view key) const {
  const cv::FileNode n = raw(key);
  if (n.isNone()) fail(key, "is missing");
  return YamlMap(n, file_, keyPath(key));
}

cv::Mat YamlMap::getMatrix(std::string_view key, int rows, int cols) const {
  const cv::FileNode n = raw(key);
  if (n.isNone()) fail(key, "is missing");
  if (!n.isMap() || !n["rows"].isInt() || !n["cols"].isInt() || !n["dt"].isString() ||
      !n["data"].isSeq())
    fail(key, "must be an opencv-matrix (rows, cols, dt, data), got " + describeYamlNode(n));
  cv::Mat m;
  try {
    cv::read(n, m);
  } catch (const cv::Exception& e) {
    fail(key, std::string("is not a valid opencv-matrix: ") + e.what());
  }
  if (m.empty() || m.channels() != 1) fail(key, "is not a valid single-channel opencv-matrix");
  if ((rows >= 0 && m.rows != rows) || (cols >= 0 && m.cols != cols))
    fail(key, "must be " + (rows >= 0 ? std::to_string(rows) : std::string("N")) + "x" +
                  (cols >= 0 ? std::to_string(cols) : std::string("N")) + ", got " +
                  std::to_string(m.rows) + "x" + std::to_string(m.cols));
  cv::Mat m64;
  m.convertTo(m64, CV_64F);
  for (int r = 0; r < m64.rows; ++r)
    for (int c = 0; c < m64.cols; ++c)
      if (!std::isfinite(m64.at<double>(r, c)))
        fail(key,
             "has a non-finite entry at (" + std::to_string(r) + ", " + std::to_string(c) + ")");
  return m64;
}

Pose getRowMajorPose(const YamlMap& map, std::string_view key) {
  const auto v = map.getReals(key, 16);
  std::array<double, 16> a;
  std::copy(v.begin(), v.end(), a.begin());
  try {
    return fromRowMajor(a);
  } catch (const std::invalid_argument& e) {
    map.fail(key, e.what());
  }
}

void writeRowMajorPose(cv::FileStorage& fs, const char* key, const Pose& T) {
  const auto m = toRowMajor(T);
  fs << key << std::vector<double>(m.begin(), m.end());
}

Pose getPose(const YamlMap& map, std::string_view key) {
  const cv::FileNode node = map.raw(key);
  if (node.isSeq()) return getRowMajorPose(map, key);
  if (!node.isMap())
    map.fail(key, "must be 16 numbers (row-major 4x4) or a map {xyz_mm: [3], abc_deg: [3]}, got " +
                      describeYamlNode(node));
  const YamlMap p = map.getMap(key);
  const auto xyz = p.getReals("xyz_mm", 3);
  const auto abc = p.getReals("abc_deg", 3);
  constexpr double kDeg = M_PI / 180.0;
  return poseFromXYZValues(RotationConvention::KukaABC, xyz[0], xyz[1], xyz[2],
                           {abc[0] * kDeg, abc[1] * kDeg, abc[2] * kDeg});
}

}  // namespace stria
