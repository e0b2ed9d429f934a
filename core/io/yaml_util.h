#pragma once
// Checked access to YAML read with cv::FileStorage, and exact text for doubles.
// Every error is a std::runtime_error that names the file and the key, e.g.
//   'rig.yml': key 'camera.fx' must be a finite number, got .nan
#include <filesystem>

#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>
#include "core/geometry/transform.h"

namespace stria {

// A YAML map node plus the file it came from and its key path, for messages.
class YamlMap {
 public:
  // Throws std::runtime_error unless `node` is a map. `where` is the key path of the node
  // ("" for the top level, "camera" for a section).
  YamlMap(const cv::FileNode& node, std::filesystem::path file, std::string where = {});

  const std::filesystem::path& file() const { return file_; }
  const cv::FileNode& node() const { return node_; }
  std::string keyPath(std::string_view key) const;  // "camera.fx"
  bool has(std::string_view key) const;
  cv::FileNode raw(std::string_view key) const;  // may be a none node

  // Required values: throw when missing or of the wrong type.
  int getInt(std::string_view key) const;      // an integer (an integral real is accepted)
  double getReal(std::string_view key) const;  // a finite number (integer or real)
  std::string getString(std::string_view key) const;
  std::vector<double> getReals(std::string_view key) const;  // sequence of finite numbers
  std::vector<double> getReals(std::string_view key, std::size_t count) const;
  // An OpenCV "!!opencv-matrix" (rows, cols, dt, data) as CV_64F with finite entries; rows/cols
  // of -1 accept any size.
  cv::Mat getMatrix(std::string_view key, int rows, int cols) const;
  YamlMap getMap(std::string_view key) const;

  // Optional string: `fallback` when absent; throws when present but not a string.
  std::string getString(std::string_view key, const std::string& fallback) const;

  // Throws std::runtime_error("'<file>': key '<path>' <problem>").
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;

 private:
  cv::FileNode node_;
  std::filesystem::path file_;
  std::string where_;
};

// A pose stored as 16 numbers, row-major 4x4 (mm); the error names the key when it is not a
// rigid transform.
Pose getRowMajorPose(const YamlMap& map, std::string_view key);

// Writes `T` under `key` as 16 numbers, row-major 4x4 (the form getRowMajorPose reads).
void writeRowMajorPose(cv::FileStorage& fs, const char* key, const Pose& T);

// A pose given either as 16 numbers (row-major 4x4, mm) or as {xyz_mm: [x, y, z], abc_deg: [a, b,
// c]} with KUKA A B C angles (ZYX intrinsic, degrees), the form rig files use.
Pose getPose(const YamlMap& map, std::string_view key);

// Short description of a node's value for messages: 12, 3.5, .nan, "text", a sequence, a map.
std::string describeYamlNode(const cv::FileNode& node);

// Writes a string so that cv::FileStorage reads back exactly the same text (cv::write, not the
// `fs << str` operator which treats "[" / "{" as structure markers). Throws
// std::invalid_argument for text OpenCV's YAML cannot round-trip (trailing whitespace, or a
// value wrapped in quotes).
void writeYamlString(cv::FileStorage& fs, const std::string& key, const std::string& value);

// Shortest decimal text (classic locale, at most 17 significant digits) that reads back to exactly
// `v`; finite values always contain '.' or an exponent so YAML readers see a real, not an integer.
// Non-finite values give the YAML spellings .nan, .inf, -.inf.
std::string formatReal(double v);

}  // namespace stria
