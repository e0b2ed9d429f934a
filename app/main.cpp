// The `stria` executable: subcommands (see `stria --help`). Exit codes: 0 success, 1 failure
// (message on stderr), 2 bad usage.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "core/geometry/progress.h"
#include "stria/version.h"

namespace {

void printUsage() {
  std::printf("stria %s - line-structured-light robot guidance workbench\n\n", stria::kVersion);
  std::printf("usage: stria COMMAND [options]   (stria COMMAND --help for details)\n\ncommands:\n");
  for (const auto& c : stria::cli::commands()) std::printf("  %-18s %s\n", c.name, c.summary);
  std::printf("\nUnits: millimetres; angles in degrees on the command line.\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  // No arguments on a desktop: the workbench. Without a display: the command list.
  if (words.empty() && (std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY")))
    words.push_back("gui");
  if (words.empty() || words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
    printUsage();
    return 0;
  }
  if (words[0] == "--version") {
    std::printf("stria %s\n", stria::kVersion);
    return 0;
  }
  // Longest match first: "calibrate camera" before a possible "calibrate".
  const stria::cli::Command* command = nullptr;
  size_t consumed = 0;
  for (const auto& c : stria::cli::commands()) {
    std::vector<std::string> parts;
    for (const char *p = c.name, *q; *p; p = *q ? q + 1 : q) {
      q = std::strchr(p, ' ');
      if (!q) q = p + std::strlen(p);
      parts.emplace_back(p, q);
    }
    if (parts.size() > words.size() || parts.size() <= consumed) continue;
    if (std::equal(parts.begin(), parts.end(), words.begin())) {
      command = &c;
      consumed = parts.size();
    }
  }
  if (!command) {
    std::fprintf(stderr, "stria: unknown command '%s'", words[0].c_str());
    if (words[0] == "calibrate" && words.size() > 1) std::fprintf(stderr, " %s", words[1].c_str());
    std::fprintf(stderr, " (see stria --help)\n");
    return 2;
  }
  stria::cli::Args args(command->name,
                        std::vector<std::string>(words.begin() + consumed, words.end()));
  if (args.helpRequested()) {
    std::printf("%s", command->help);
    return 0;
  }
  try {
    return command->run(args);
  } catch (const stria::cli::UsageError& e) {
    std::fprintf(stderr, "stria %s\n(see stria %s --help)\n", e.what(), command->name);
    return 2;
  } catch (const stria::Cancelled& e) {
    std::fprintf(stderr, "stria %s: %s\n", command->name, e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stria %s: error: %s\n", command->name, e.what());
    return 1;
  }
}
