#pragma once
// What a calibration section was computed from, stored as a `provenance` map inside the section:
//
//   provenance:
//     inputs:                    # the sections it used, with their content hashes
//       - { section: camera, hash: "9f2c4e01a7b3d865" }
//     session: "/data/cell1/session"              # "" when none
//     captures:                  # the capture files it read, relative to the session
//       - { file: "galvo/pose_000/laser_off.png", hash: "..." }
//     software_version: "0.1.0"
//     method: "paper"
//     options: "inlier_threshold_mm=0.5 ..."
//     computed_at: "2026-12-21T18:00:00Z"
//
// A section without the map (files written before Stria recorded provenance) reads with
// Provenance::known() false: "unknown provenance", not an error. Hashes are 64-bit FNV-1a over
// the bytes, 16 lower-case hex digits; a section's content hash (calibration_file.h) is taken over
// its YAML text without the provenance map.
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/yaml_util.h"

namespace stria {

struct ProvenanceInput {
  std::string section;  // camera, galvo, laser, handeye, tool
  std::string hash;     // its content hash when this section was computed
};

struct ProvenanceCapture {
  std::string file;  // relative to the session when inside it, else as given
  std::string hash;
};

struct Provenance {
  std::vector<ProvenanceInput> inputs;
  std::string session;
  std::vector<ProvenanceCapture> captures;
  std::string software_version;
  std::string method;
  std::string options;
  std::string computed_at;  // ISO 8601 UTC

  bool known() const { return !computed_at.empty(); }
  // The recorded hash of input `section`, "" when it was not an input.
  std::string inputHash(std::string_view section) const;
  void setInput(const std::string& section, const std::string& hash);
};

// 64-bit FNV-1a; `seed` continues a running hash.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed = 0xcbf29ce484222325ULL);
std::string hashHex(std::uint64_t h);             // 16 lower-case hex digits
std::string contentHash(std::string_view bytes);  // hashHex(fnv1a64(bytes))
// The content hash of a file's bytes; throws std::runtime_error naming the file when it cannot
// be read.
std::string fileHash(const std::filesystem::path& file);

// Writes the `provenance` map into the open section when `p.known()`; nothing otherwise.
// Throws std::invalid_argument naming the field for text that cannot be stored.
void writeProvenance(cv::FileStorage& fs, const Provenance& p);
// The section's `provenance` map, or an unknown Provenance when the key is absent. Throws
// std::runtime_error naming the file and key when it is present but malformed.
Provenance readProvenance(const YamlMap& section);

}  // namespace stria
