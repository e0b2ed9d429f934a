#include "core/io/calibration_file.h"

#include "core/io/galvo_section.h"

#include "core/io/atomic_write.h"
#include "core/io/yaml_util.h"
#include "stria/version.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

namespace stria {
namespace {

// ---- camera section ----------------------------------------------------------------------------

void checkNonNegative(const char* field, double v) {
  if (!std::isfinite(v) || v < 0)
    throw std::invalid_argument(std::string("calibration camera section: ") + field +
                                " must be finite and >= 0, got " + formatReal(v));
}

void checkCameraSection(const CameraSection& c) {
  c.model.check();
  checkNonNegative("rms_px", c.rms_px);
  checkNonNegative("std_fx", c.std_fx);
  checkNonNegative("std_fy", c.std_fy);
  checkNonNegative("std_cx", c.std_cx);
  checkNonNegative("std_cy", c.std_cy);
  for (double s : c.std_dist) checkNonNegative("std_dist", s);
  if (c.views_used < 0)
    throw std::invalid_argument("calibration camera section: views_used must be >= 0");
}

void writeRealSeq(cv::FileStorage& fs, const char* key, const double* v, int n) {
  fs.startWriteStruct(key, cv::FileNode::SEQ | cv::FileNode::FLOW);
  for (int i = 0; i < n; ++i) fs << v[i];
  fs.endWriteStruct();
}

void writeCameraSection(cv::FileStorage& fs, const CameraSection& c) {
  const CameraModel& m = c.model;
  fs.startWriteStruct("camera", cv::FileNode::MAP);
  fs << "image_width" << m.width << "image_height" << m.height;
  fs << "fx" << m.fx << "fy" << m.fy << "cx" << m.cx << "cy" << m.cy;
  const double dist[5] = {m.dist.k1, m.dist.k2, m.dist.p1, m.dist.p2, m.dist.k3};
  writeRealSeq(fs, "dist", dist, 5);
  fs << "camera_matrix" << m.cameraMatrix();
  fs << "distortion_coefficients" << m.distCoeffs();
  fs << "std_fx" << c.std_fx << "std_fy" << c.std_fy << "std_cx" << c.std_cx << "std_cy"
     << c.std_cy;
  writeRealSeq(fs, "std_dist", c.std_dist.data(), 5);
  fs << "rms_px" << c.rms_px << "views_used" << c.views_used;
  writeYamlString(fs, "board", c.board);
  writeYamlString(fs, "flags", c.flags);
  writeYamlString(fs, "solved_at", c.solved_at);
  writeProvenance(fs, c.provenance);
  fs.endWriteStruct();
}

double getNonNegative(const YamlMap& map, const char* key) {
  const double v = map.getReal(key);
  if (v < 0) map.fail(key, "must be >= 0, got " + formatReal(v));
  return v;
}

CameraSection readCameraSection(const YamlMap& map) {
  CameraSection c;
  CameraModel& m = c.model;
  m.width = map.getInt("image_width");
  m.height = map.getInt("image_height");
  m.fx = map.getReal("fx");
  m.fy = map.getReal("fy");
  m.cx = map.getReal("cx");
  m.cy = map.getReal("cy");
  const std::vector<double> d = map.getReals("dist", 5);
  m.dist = {d[0], d[1], d[2], d[3], d[4]};
  try {
    m.check();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("'" + map.file().string() + "': section 'camera': " + e.what());
  }
  // The opencv-matrix copies are for other tools; when present they must agree.
  if (map.has("camera_matrix")) {
    const cv::Mat K = map.getMatrix("camera_matrix", 3, 3);
    if (cv::norm(K, m.cameraMatrix(), cv::NORM_INF) != 0)
      map.fail("camera_matrix", "disagrees with fx, fy, cx, cy (edit both or delete the matrix)");
  }
  if (map.has("distortion_coefficients")) {
    const cv::Mat D = map.getMatrix("distortion_coefficients", 5, 1);
    if (cv::norm(D, m.distCoeffs(), cv::NORM_INF) != 0)
      map.fail("distortion_coefficients", "disagrees with dist (edit both or delete the matrix)");
  }
  c.std_fx = getNonNegative(map, "std_fx");
  c.std_fy = getNonNegative(map, "std_fy");
  c.std_cx = getNonNegative(map, "std_cx");
  c.std_cy = getNonNegative(map, "std_cy");
  const std::vector<double> sd = map.getReals("std_dist", 5);
  for (std::size_t i = 0; i < 5; ++i) {
    if (sd[i] < 0) map.fail("std_dist", "entries must be >= 0");
    c.std_dist[i] = sd[i];
  }
  c.rms_px = getNonNegative(map, "rms_px");
  c.views_used = map.getInt("views_used");
  if (c.views_used < 0) map.fail("views_used", "must be >= 0");
  c.board = map.getString("board", "");
  c.flags = map.getString("flags", "");
  c.solved_at = map.getString("solved_at", "");
  c.provenance = readProvenance(map);
  return c;
}

}  // namespace

void writeCalibration(const std::filesystem::path& path, const RigCalibration& rig) {
  if (rig.camera) checkCameraSection(*rig.camera);
  const std::string software = rig.software_version.empty() ? kVersion : rig.software_version;
  const std::string created = rig.created_at.empty() ? utcNowIso8601() : rig.created_at;
  writeYamlAtomic(path, [&](cv::FileStorage& fs) {
    fs.writeComment(
        "Stria rig calibration. Pixels for the camera; millimetres and radians "
        "elsewhere.");
    fs << "format_version" << kCalibrationFormatVersion;
    writeYamlString(fs, "software_version", software);
    writeYamlString(fs, "created_at", created);
    if (rig.camera) writeCameraSection(fs, *rig.camera);
    if (rig.galvo) writeGalvoSection(fs, *rig.galvo);
    if (rig.laser) writeLaserSection(fs, *rig.laser);
    if (rig.handeye) writeHandEyeSection(fs, *rig.handeye);
    if (rig.tool) writeToolSection(fs, *rig.tool);
  });
}

RigCalibration readCalibration(const std::filesystem::path& path) {
  cv::FileStorage fs = openYamlForRead(path);
  const YamlMap top(fs.root(), path);
  if (!top.has("format_version"))
    throw std::runtime_error("'" + path.string() +
                             "': not a Stria calibration file (no 'format_version' key)");
  RigCalibration rig;
  rig.format_version = top.getInt("format_version");
  if (rig.format_version > kCalibrationFormatVersion)
    throw std::runtime_error("'" + path.string() + "': written by a newer Stria (format_version " +
                             std::to_string(rig.format_version) + " > " +
                             std::to_string(kCalibrationFormatVersion) +
                             "); update Stria to read it");
  if (rig.format_version < 1)
    top.fail("format_version", "must be >= 1, got " + std::to_string(rig.format_version));
  rig.software_version = top.getString("software_version", "");
  rig.created_at = top.getString("created_at", "");
  if (top.has("camera")) rig.camera = readCameraSection(top.getMap("camera"));
  if (top.has("galvo")) rig.galvo = readGalvoSection(top.getMap("galvo"));
  if (top.has("laser")) rig.laser = readLaserSection(top.getMap("laser"));
  if (top.has("handeye")) rig.handeye = readHandEyeSection(top.getMap("handeye"));
  if (top.has("tool")) rig.tool = readToolSection(top.getMap("tool"));
  return rig;
}

namespace {

template <typename Section, typename Writer>
std::string hashOf(Section copy, Writer write) {
  copy.provenance = Provenance{};
  cv::FileStorage fs(
      ".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  write(fs, copy);
  return contentHash(fs.releaseAndGetString());
}

}  // namespace

std::string sectionHash(const CameraSection& s) { return hashOf(s, writeCameraSection); }
std::string sectionHash(const GalvoSection& s) { return hashOf(s, writeGalvoSection); }
std::string sectionHash(const LaserSection& s) { return hashOf(s, writeLaserSection); }
std::string sectionHash(const HandEyeSection& s) { return hashOf(s, writeHandEyeSection); }
std::string sectionHash(const ToolSection& s) { return hashOf(s, writeToolSection); }

std::string sectionHash(const RigCalibration& rig, std::string_view name) {
  if (name == "camera") return rig.camera ? sectionHash(*rig.camera) : "";
  if (name == "galvo") return rig.galvo ? sectionHash(*rig.galvo) : "";
  if (name == "laser") return rig.laser ? sectionHash(*rig.laser) : "";
  if (name == "handeye") return rig.handeye ? sectionHash(*rig.handeye) : "";
  if (name == "tool") return rig.tool ? sectionHash(*rig.tool) : "";
  throw std::invalid_argument("calibration: no section named '" + std::string(name) + "'");
}

const Provenance* sectionProvenance(const RigCalibration& rig, std::string_view name) {
  if (name == "camera") return rig.camera ? &rig.camera->provenance : nullptr;
  if (name == "galvo") return rig.galvo ? &rig.galvo->provenance : nullptr;
  if (name == "laser") return rig.laser ? &rig.laser->provenance : nullptr;
  if (name == "handeye") return rig.handeye ? &rig.handeye->provenance : nullptr;
  if (name == "tool") return rig.tool ? &rig.tool->provenance : nullptr;
  throw std::invalid_argument("calibration: no section named '" + std::string(name) + "'");
}

RigCalibration calibrationToUpdate(const std::filesystem::path& out,
                                   const std::filesystem::path& in,
                                   const RigCalibration& in_calib) {
  return out != in && std::filesystem::exists(out) ? readCalibration(out) : in_calib;
}

std::string utcNowIso8601() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
#ifdef _WIN32
  gmtime_s(&tm, &t);
#else
  gmtime_r(&t, &tm);
#endif
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace stria
