#include "core/io/atomic_write.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#ifndef _WIN32
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace fs = std::filesystem;

namespace stria {
namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

[[noreturn]] void failWrite(const fs::path& path, const std::string& what) {
  throw std::runtime_error("cannot write " + quoted(path) + ": " + what);
}

// A name for the temp file next to `target` that no other writer (thread or process) uses.
fs::path tempNameFor(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  static const unsigned long long salt = std::random_device{}();
  std::string name = "." + target.filename().string() + ".tmp-";
#ifndef _WIN32
  name += std::to_string(static_cast<long long>(::getpid())) + "-";
#endif
  name += std::to_string(salt % 1000000007ULL) + "-" + std::to_string(counter++);
  return target.parent_path() / name;
}

#ifndef _WIN32
void writeAll(int fd, std::string_view content, const fs::path& path) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      failWrite(path, std::strerror(errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}
#endif

}  // namespace

void writeFileAtomic(const fs::path& path_in, std::string_view content) {
  if (path_in.empty() || !path_in.has_filename())
    throw std::invalid_argument("writeFileAtomic: " + quoted(path_in) + " is not a file path");
  fs::path path = path_in;
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    const fs::path target = fs::read_symlink(path, ec);
    if (!ec) path = target.is_absolute() ? target : path.parent_path() / target;
  }
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  fs::create_directories(dir, ec);
  if (ec) failWrite(path_in, "cannot create folder " + quoted(dir) + ": " + ec.message());
  if (fs::is_directory(path, ec)) failWrite(path_in, "it is a folder");

  const fs::path tmp = tempNameFor(dir / path.filename());
#ifndef _WIN32
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0)
    failWrite(path_in, "cannot create temp file " + quoted(tmp) + ": " + std::strerror(errno));
  try {
    // Keep the permissions of the file being replaced.
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) (void)::fchmod(fd, st.st_mode & 07777);
    writeAll(fd, content, path_in);
    if (::fsync(fd) != 0) failWrite(path_in, std::string("fsync: ") + std::strerror(errno));
  } catch (...) {
    ::close(fd);
    fs::remove(tmp, ec);
    throw;
  }
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    fs::remove(tmp, ec);
    failWrite(path_in, "close: " + why);
  }
#else
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      failWrite(path_in, "cannot write temp file " + quoted(tmp));
    }
  }
#endif
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    failWrite(path_in, "rename from temp file failed: " + why);
  }
#ifndef _WIN32
  // Make the rename itself durable.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
#endif
}

void writeImageAtomic(const fs::path& path, const cv::Mat& image) {
  if (image.empty())
    throw std::invalid_argument("cannot write " + quoted(path) + ": image is empty");
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext.empty())
    throw std::invalid_argument("cannot write " + quoted(path) +
                                ": no file extension to choose the image format (use .png)");
  if (image.depth() == CV_16U && ext != ".png" && ext != ".tif" && ext != ".tiff")
    throw std::invalid_argument("cannot write " + quoted(path) +
                                ": a 16-bit image needs .png or .tif");
  std::vector<uchar> buf;
  bool ok = false;
  try {
    ok = cv::imencode(ext, image, buf);
  } catch (const cv::Exception& e) {
    failWrite(path, "cannot encode image as " + ext + ": " + e.what());
  }
  if (!ok) failWrite(path, "cannot encode image as " + ext);
  writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

void writeYamlAtomic(const fs::path& path, const std::function<void(cv::FileStorage&)>& fill) {
  std::string text;
  try {
    cv::FileStorage fs(
        ".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    fill(fs);
    text = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    failWrite(path, std::string("YAML output failed: ") + e.what());
  }
  writeFileAtomic(path, text);
}

cv::FileStorage openYamlForRead(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw std::runtime_error(quoted(path) + ": file not found");
  if (fs::is_directory(st)) throw std::runtime_error(quoted(path) + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(quoted(path) + ": cannot open for reading: " + std::strerror(errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(quoted(path) + ": read error");
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte order mark
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw std::runtime_error(quoted(path) + ": file is empty");
  if (text.find('\0') != std::string::npos)
    throw std::runtime_error(quoted(path) + ": not a text file (contains NUL bytes)");
  // JSON (cv::FileStorage's JSON subset) is recognised by its opening brace.
  const bool json = text[text.find_first_not_of(" \t\r\n")] == '{';
  const char* format = json ? "JSON" : "YAML";
  int added_lines = 0;
  if (!json && text.rfind("%YAML", 0) != 0) {
    text.insert(0, "%YAML:1.0\n");
    added_lines = 1;
  }
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY |
                      (json ? cv::FileStorage::FORMAT_JSON : cv::FileStorage::FORMAT_YAML));
  } catch (const cv::Exception& e) {
    // OpenCV's parser puts "(line): message" into e.func.
    std::string detail = !e.func.empty() ? e.func : e.err;
    if (detail.size() > 2 && detail[0] == '(') {
      const std::size_t close = detail.find("):");
      if (close != std::string::npos) {
        try {
          const int line = std::stoi(detail.substr(1, close - 1)) - added_lines;
          detail = "line " + std::to_string(line) + ":" + detail.substr(close + 2);
        } catch (const std::exception&) {
        }
      }
    }
    throw std::runtime_error(quoted(path) + ": not valid " + format + ": " + detail);
  }
  if (!fs.isOpened())
    throw std::runtime_error(quoted(path) + ": cannot be parsed as " + std::string(format));
  const cv::FileNode root = fs.root();
  if (root.isNone()) throw std::runtime_error(quoted(path) + ": file has no content");
  if (!root.isMap())
    throw std::runtime_error(quoted(path) + ": expected a map of keys at the top level");
  return fs;
}

}  // namespace stria
