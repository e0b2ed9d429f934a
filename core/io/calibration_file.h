#pragma once
// The one rig calibration file (YAML, written by cv::FileStorage at full precision):
//
//   format_version: 1
//   software_version: "0.1.0"
//   created_at: "2024-05-01T12:00:00Z"
//   camera:                      # optional section
//      image_width, image_height, fx, fy, cx, cy, dist: [k1, k2, p1, p2, k3],
//      camera_matrix, distortion_coefficients (opencv-matrix copies, must agree if present),
//      std_fx, std_fy, std_cx, std_cy, std_dist: [5], rms_px, views_used, board, flags, solved_at
//   every section may hold a `provenance` map: what it was computed from (provenance.h); a
//   section without one (older files) reads as "unknown provenance"
//   galvo:                       # optional section (galvo_section.h)
//      model (paper|mirror), T_cam_galvo (16, row-major), u0, phi_coeffs, mirror_offset_mm,
//      mirror_angle_rad, voltages, plane_rms_mm, phi_residuals_rad, rms_mm, holdout_rms_mm,
//      other_model, other_rms_mm, other_holdout_rms_mm, solved_at
//   handeye:                     # optional section (handeye_section.h)
//      setup, method, X, Y (16 each), residual RMS, standard deviations, poses_used, solved_at
//   tool:                        # optional section (handeye_section.h)
//      T_flange_tool, T_tool_board (16 each), source, solved_at
//
// Sections are optional top-level maps; readers ignore top-level keys they do not know, so a
// later section (handeye, tool) is one more std::optional member plus a read/write pair in
// calibration_file.cpp. Changing the meaning of an existing key needs a format_version bump.
#include "core/camera/camera_model.h"
#include "core/io/galvo_section.h"
#include "core/io/handeye_section.h"
#include "core/io/laser_section.h"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace stria {

inline constexpr int kCalibrationFormatVersion = 1;

struct CameraSection {
  CameraModel model;
  double rms_px = 0;                                      // RMS reprojection error, pixels
  double std_fx = 0, std_fy = 0, std_cx = 0, std_cy = 0;  // standard deviations, pixels
  std::array<double, 5> std_dist{};                       // of k1 k2 p1 p2 k3
  int views_used = 0;
  std::string board;      // board spec string, e.g. "chessboard:9x6:25"
  std::string flags;      // e.g. "fix_aspect_ratio zero_tangent k3"
  std::string solved_at;  // ISO 8601 UTC
  Provenance provenance;  // what it was computed from (provenance.h)
};

struct RigCalibration {
  int format_version = kCalibrationFormatVersion;  // as read; writing always writes the current one
  std::string software_version;                    // empty: written as stria::kVersion
  std::string created_at;                          // ISO 8601 UTC; empty: written as now
  std::optional<CameraSection> camera;
  std::optional<GalvoSection> galvo;
  std::optional<HandEyeSection> handeye;
  std::optional<ToolSection> tool;
  std::optional<LaserSection> laser;  // a fixed line laser (no galvo): one plane
};

// Atomic write. Throws std::invalid_argument naming the field when a section holds an unusable
// value (CameraModel::check(), non-finite or negative std_* / rms_px, negative views_used, text
// that cannot be stored), std::runtime_error when writing fails.
void writeCalibration(const std::filesystem::path& path, const RigCalibration& rig);

// Throws std::runtime_error naming the file (and the key) when the file is missing, empty, not
// YAML, not a Stria calibration file (no format_version), written by a newer Stria, or a key is
// missing / of the wrong type / not finite / out of range, or the camera model fails check().
// Optional: software_version, created_at, the camera section and its board, flags, solved_at,
// camera_matrix and distortion_coefficients.
RigCalibration readCalibration(const std::filesystem::path& path);

// What a calibration step writes its result into: the current content of `out` when it is
// another, existing file than the step's input `in` (so its other sections are kept), otherwise
// `in_calib`, the input as read.
RigCalibration calibrationToUpdate(const std::filesystem::path& out,
                                   const std::filesystem::path& in, const RigCalibration& in_calib);

// The sections a calibration file can hold, in chain order.
inline constexpr const char* kCalibrationSections[] = {"camera", "galvo", "laser", "handeye",
                                                       "tool"};

// A section's content hash (provenance.h): 64-bit FNV-1a of its YAML text exactly as
// writeCalibration writes it, without its provenance map; so any change of a value (or of its
// solved_at) changes it, and a write + read keeps it. sectionHash(rig, name) is "" when `rig` has
// no such section; it throws std::invalid_argument for a name not in kCalibrationSections.
std::string sectionHash(const CameraSection& section);
std::string sectionHash(const GalvoSection& section);
std::string sectionHash(const LaserSection& section);
std::string sectionHash(const HandEyeSection& section);
std::string sectionHash(const ToolSection& section);
std::string sectionHash(const RigCalibration& rig, std::string_view section);
// The section's provenance, nullptr when `rig` has no such section (same names as above).
const Provenance* sectionProvenance(const RigCalibration& rig, std::string_view section);

// The current time as "YYYY-MM-DDTHH:MM:SSZ".
std::string utcNowIso8601();

}  // namespace stria
