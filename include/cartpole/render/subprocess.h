#pragma once
// Subprocess: a program started from an argument vector (PATH lookup, never
// a shell; base/child_process.h: it is killed when this process dies),
// optionally fed through its stdin.
// In: argv; out: a running child, its exit status from wait().
//
// stdin is a socketpair rather than a pipe so that writes can use
// MSG_NOSIGNAL: a child that dies early makes write_stdin() return false
// instead of killing this process with SIGPIPE, without touching the
// process-wide signal disposition.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/types.h>

namespace cartpole {

// The program could not be started; code() is the errno (ENOENT: not found).
class SpawnError : public std::runtime_error {
 public:
  SpawnError(const std::string& message, int code) : std::runtime_error(message), code_(code) {}
  [[nodiscard]] int code() const { return code_; }

 private:
  int code_;
};

struct SpawnOptions {
  bool pipe_stdin = false;                // false: stdin is /dev/null
  std::string stdout_path = "/dev/null";  // file the child's stdout goes to (truncated)
  std::string stderr_path = "/dev/null";  // file the child's stderr goes to (truncated)
  int stderr_fd = -1;                     // >= 0: this fd instead of stderr_path
};

class Subprocess {
 public:
  // Throws SpawnError if argv[0] cannot be started.
  Subprocess(const std::vector<std::string>& argv, const SpawnOptions& options);
  // Closes stdin and waits for the child if wait() was not called.
  ~Subprocess();
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  // Writes all bytes to the child's stdin; false if the child closed it.
  [[nodiscard]] bool write_stdin(const void* data, std::size_t size);
  void close_stdin();
  // Closes stdin, waits; returns the exit code, or 128 + signal number.
  int wait();
  // Ends the child at once (SIGKILL), for output that is thrown away;
  // wait() then reaps it (128 + 9). No-op once it was waited for.
  void kill();

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int status_ = -1;
  bool waited_ = false;
};

struct CaptureResult {
  int exit_code = -1;  // exit code, or 128 + signal number
  std::string out;     // everything the program wrote to stdout
};

// Runs argv to completion with stdout captured and stderr discarded.
// Throws SpawnError if it cannot be started.
[[nodiscard]] CaptureResult run_and_capture(const std::vector<std::string>& argv);

}  // namespace cartpole
