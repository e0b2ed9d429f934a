#include "core/io/session_trash.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <system_error>

namespace stria {
namespace fs = std::filesystem;

const std::vector<CaptureKindInfo>& captureKinds() {
  static const std::vector<CaptureKindInfo> table = {
      {CaptureKind::Camera, "camera", "camera", false},
      {CaptureKind::HandEye, "handeye", "handeye", false},
      {CaptureKind::Galvo, "galvo", "galvo", true},
      {CaptureKind::Laser, "laser", "laser", true},
      {CaptureKind::Scan, "scan", "scan", true},
  };
  return table;
}

const CaptureKindInfo& captureKind(CaptureKind kind) {
  for (const auto& k : captureKinds())
    if (k.value == kind) return k;
  throw std::logic_error("capture kind missing from its table");
}

bool isImageFile(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff" ||
         ext == ".bmp";
}

std::vector<fs::path> imagesIn(const fs::path& dir) {
  std::vector<fs::path> images;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return images;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && isImageFile(entry.path())) images.push_back(entry.path());
  std::sort(images.begin(), images.end());
  return images;
}

fs::path TrashedCapture::trashed() const {
  for (const auto& m : moves)
    if (fs::is_directory(m.to) || isImageFile(m.to)) return m.to;
  return moves.empty() ? fs::path() : moves.front().to;
}

namespace {

void move(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec)
    throw std::runtime_error("cannot move '" + from.string() + "' to '" + to.string() +
                             "': " + ec.message());
}

void createDirectories(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + dir.string() + "': " + ec.message());
}

// The first of stem, stem_1, stem_2, ... under which none of `extensions` is taken in `dir`.
std::string freeStem(const fs::path& dir, const std::string& stem,
                     const std::vector<std::string>& extensions) {
  std::string s = stem;
  for (int k = 1;; ++k) {
    bool taken = false;
    for (const auto& e : extensions) taken = taken || fs::exists(dir / (s + e));
    if (!taken) return s;
    s = stem + "_" + std::to_string(k);
  }
}

}  // namespace

TrashedCapture moveCaptureToTrash(const fs::path& session, CaptureKind kind,
                                  const std::string& name) {
  const CaptureKindInfo& info = captureKind(kind);
  const fs::path from_dir = session / info.folder;
  const fs::path to_dir = session / "trash" / info.folder;
  TrashedCapture t;
  if (info.folder_per_capture) {
    const fs::path from = from_dir / name;
    if (!fs::is_directory(from))
      throw std::runtime_error("'" + from.string() + "': no such " + info.name + " capture");
    createDirectories(to_dir);
    const fs::path to = to_dir / freeStem(to_dir, name, {""});
    move(from, to);
    t.moves.push_back({from, to});
    return t;
  }
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(from_dir, ec))
    for (const auto& entry : fs::directory_iterator(from_dir))
      if (entry.is_regular_file() && entry.path().stem() == name) files.push_back(entry.path());
  if (files.empty())
    throw std::runtime_error("'" + (from_dir / name).string() + ".*': no such " + info.name +
                             " capture");
  std::sort(files.begin(), files.end());
  createDirectories(to_dir);
  // One free stem for all of the capture's files, so its image and pose file stay a pair.
  std::vector<std::string> extensions;
  for (const auto& f : files) extensions.push_back(f.extension().string());
  const std::string stem = freeStem(to_dir, name, extensions);
  for (const auto& f : files) {
    const fs::path to = to_dir / (stem + f.extension().string());
    move(f, to);
    t.moves.push_back({f, to});
  }
  return t;
}

TrashedCapture moveFileToTrash(const fs::path& session, const fs::path& file) {
  if (!fs::is_regular_file(file)) throw std::runtime_error("'" + file.string() + "': no such file");
  const fs::path relative = fs::relative(file, session);
  if (relative.empty() || *relative.begin() == "..")
    throw std::runtime_error("'" + file.string() + "' is not in the session '" + session.string() +
                             "'");
  const fs::path to_dir = (session / "trash" / relative).parent_path();
  createDirectories(to_dir);
  const fs::path to =
      to_dir / (freeStem(to_dir, file.stem().string(), {file.extension().string()}) +
                file.extension().string());
  move(file, to);
  return {{{file, to}}};
}

void restoreFromTrash(const TrashedCapture& trashed) {
  for (const auto& m : trashed.moves)
    if (fs::exists(m.from))
      throw std::runtime_error("undo delete: '" + m.from.string() + "' exists already");
  for (const auto& m : trashed.moves) {
    createDirectories(m.from.parent_path());
    move(m.to, m.from);
  }
}

}  // namespace stria
