#include "core/ops/provenance.h"

#include <algorithm>
#include <optional>
#include <system_error>

#include "stria/version.h"

namespace stria::ops {

namespace {

std::string relativeTo(const std::filesystem::path& file, const std::filesystem::path& session) {
  if (session.empty()) return file.generic_string();
  std::error_code ec;
  const auto base = std::filesystem::weakly_canonical(session, ec);
  const auto f = std::filesystem::weakly_canonical(file, ec);
  if (!ec) {
    const auto rel = f.lexically_relative(base);
    if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  }
  return file.generic_string();
}

std::string absoluteText(const std::filesystem::path& dir) {
  std::error_code ec;
  const auto abs = std::filesystem::absolute(dir, ec);
  return (ec ? dir : abs.lexically_normal()).generic_string();
}

}  // namespace

Provenance newProvenance(std::string method, std::string options) {
  Provenance p;
  p.software_version = kVersion;
  p.method = std::move(method);
  p.options = std::move(options);
  p.computed_at = utcNowIso8601();
  return p;
}

void recordSessionCaptures(Provenance& p, const std::filesystem::path& session,
                           const std::string& subfolder) {
  if (session.empty()) return;
  p.session = absoluteText(session);
  const auto dir = session / subfolder;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  recordCaptureFiles(p, session, files);
}

void recordCaptureFiles(Provenance& p, const std::filesystem::path& session,
                        const std::vector<std::filesystem::path>& files) {
  if (!session.empty() && p.session.empty()) p.session = absoluteText(session);
  for (const auto& f : files) p.captures.push_back({relativeTo(f, session), fileHash(f)});
}

void recordInputSection(Provenance& p, const RigCalibration& calib, const std::string& section) {
  const std::string h = sectionHash(calib, section);
  if (!h.empty()) p.setInput(section, h);
}

Provenance cameraProvenance(const CalibrateCameraOptions& o,
                            const std::vector<std::string>& used_files) {
  Provenance p = newProvenance(
      "zhang", "board=" + o.board.toString() + " flags=" + flagsText(o.flags) +
                   (o.exclude_outliers ? " exclude_outliers=" + formatReal(o.outlier_factor) : ""));
  // Images in a session's camera/ folder: the session is recorded, the files relative to it.
  std::vector<std::filesystem::path> files(used_files.begin(), used_files.end());
  std::filesystem::path session;
  if (!files.empty() && files.front().parent_path().filename() == "camera")
    session = files.front().parent_path().parent_path();
  recordCaptureFiles(p, session, files);
  return p;
}

void stampHandEyeProvenance(RigCalibration& out, const CameraSection* camera,
                            const std::filesystem::path& session,
                            const std::filesystem::path& pairs_file, const std::string& options,
                            bool with_tool) {
  if (!out.handeye) return;
  Provenance p = newProvenance(
      out.handeye->method, "setup=" + out.handeye->setup + (options.empty() ? "" : " " + options));
  if (camera) p.setInput("camera", sectionHash(*camera));
  if (!session.empty()) recordSessionCaptures(p, session, "handeye");
  if (!pairs_file.empty()) recordCaptureFiles(p, {}, {pairs_file});
  out.handeye->provenance = p;
  if (with_tool && out.tool) {
    Provenance t =
        newProvenance("T_flange_board * inverse(T_tool_board)", "tool_board=" + out.tool->source);
    t.session = p.session;
    t.setInput("handeye", sectionHash(*out.handeye));
    out.tool->provenance = t;
  }
}

CalibrateHandEyeResult calibrateHandEyeWithProvenance(const CalibrateHandEyeOptions& o,
                                                      const Progress& progress) {
  std::optional<CameraSection> camera;
  if (!o.session.empty() && !o.calib.empty() && std::filesystem::exists(o.calib))
    camera = readCalibration(o.calib).camera;
  CalibrateHandEyeResult r = calibrateHandEye(o, progress);
  RigCalibration out = readCalibration(o.out);
  stampHandEyeProvenance(out, camera ? &*camera : nullptr, o.session, o.pairs_file,
                         std::string("robust=") + (o.robust ? "1" : "0") +
                             (o.tool_board.empty() ? "" : " tool_board=" + o.tool_board.string()),
                         r.tool_section.has_value());
  out.software_version.clear();
  writeCalibration(o.out, out);
  return r;
}

}  // namespace stria::ops
