#pragma once
// Helpers shared by the tests: where the sample data is, temporary folders, running the CLI.
#include <filesystem>
#include <string>

namespace stria::test {

// The shared sample data folder (CMake cache variable STRIA_SHARED_DATA_DIR).
std::filesystem::path sharedDataDir();

// Skips the current test with a message when `path` does not exist. Use as
// `STRIA_REQUIRE_DATA(path);` at the top of a test.
#define STRIA_REQUIRE_DATA(path)                                             \
  do {                                                                       \
    if (!std::filesystem::exists(path))                                      \
      GTEST_SKIP() << "sample data not found at " << (path)                  \
                   << " (set STRIA_SHARED_DATA_DIR); this test did not run"; \
  } while (0)

// A fresh, empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  explicit TempDir(const std::string& tag = "stria");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// Runs the built `stria` binary with `args` (a shell-quoted string); returns its exit code and
// captures stdout and stderr.
struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
CliResult runStria(const std::string& args);

// The source tree root (for resources/).
std::filesystem::path sourceDir();

}  // namespace stria::test
