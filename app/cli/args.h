#pragma once
// A small command-line parser: --name value, --name=value, boolean --flag, and list options that
// take every following word up to the next --option.
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace stria::cli {

// Bad usage: the CLI prints the message and exits with code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  Args(std::string command, std::vector<std::string> words);

  bool helpRequested() const;
  bool flag(const std::string& name);
  std::optional<std::string> value(const std::string& name);
  std::string required(const std::string& name);
  std::vector<std::string> list(const std::string& name);
  double number(const std::string& name, double fallback);
  long long integer(const std::string& name, long long fallback);
  // Throws UsageError naming anything left that no option consumed.
  void finish() const;
  const std::string& command() const { return command_; }

 private:
  std::optional<size_t> find(const std::string& name) const;
  std::string command_;
  std::vector<std::string> words_;
  std::vector<bool> used_;
};

// Expands words containing * ? [ as file globs (sorted); other words pass through.
std::vector<std::string> expandGlobs(const std::vector<std::string>& words);

}  // namespace stria::cli
