#include "support/test_support.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace stria::test {

std::filesystem::path sharedDataDir() { return STRIA_SHARED_DATA_DIR; }
std::filesystem::path sourceDir() { return STRIA_SOURCE_DIR; }

TempDir::TempDir(const std::string& tag) {
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    auto candidate = std::filesystem::temp_directory_path() /
                     (tag + "-" + std::to_string(rd()) + std::to_string(attempt));
    if (std::filesystem::create_directories(candidate)) {
      path_ = candidate;
      return;
    }
  }
  throw std::runtime_error("TempDir: could not create a temporary folder");
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

static std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CliResult runStria(const std::string& args) {
  TempDir tmp("stria-cli");
  const auto out = tmp / "out.txt";
  const auto err = tmp / "err.txt";
  const std::string cmd = std::string("'") + STRIA_BINARY + "' " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readAll(out);
  r.err = readAll(err);
  return r;
}

}  // namespace stria::test
