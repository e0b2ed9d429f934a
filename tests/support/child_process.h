#pragma once
// A program started by a test and stopped by its PID (arv-fake-gv-camera-0.8, stria
// virtual-cell): its output goes to a file the test can wait on and read.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace stria::test {

class ChildProcess {
 public:
  // Starts `argv` (argv[0] looked up in PATH) with stdout and stderr to `log`, stdin a pipe.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log);
  ~ChildProcess();  // stop()
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  // SIGTERM (then SIGKILL after `grace_s`), waits; returns the exit status (-signal if killed).
  int stop(int signal = 15, double grace_s = 5);
  // Writes a line to the child's stdin.
  void writeLine(const std::string& line);
  std::string output() const;
  // Polls the log until it contains `needle`; false after `timeout_s` or when the child exits.
  bool waitForOutput(const std::string& needle, double timeout_s);

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int status_ = 0;
  std::filesystem::path log_;
};

}  // namespace stria::test
