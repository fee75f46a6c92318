#include "cartpole/render/subprocess.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cartpole/base/child_process.h"

namespace cartpole {

namespace {

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// Starts the child (base/child_process.h: it dies with this process).
pid_t spawn(const ChildSpec& spec) {
  if (spec.argv.empty()) throw SpawnError("cannot start a program from an empty argument vector", EINVAL);
  pid_t pid = -1;
  if (const int rc = start_child(spec, pid); rc != 0) {
    throw SpawnError("cannot start " + spec.argv.front() + ": " + std::strerror(rc), rc);
  }
  return pid;
}

}  // namespace

Subprocess::Subprocess(const std::vector<std::string>& argv, const SpawnOptions& options) {
  ChildSpec spec;
  spec.argv = argv;
  int child_end = -1;
  if (options.pipe_stdin) {
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
      throw SpawnError(std::string("socketpair failed: ") + std::strerror(errno), errno);
    }
    stdin_fd_ = sv[0];
    child_end = sv[1];
    shutdown(stdin_fd_, SHUT_RD);
    shutdown(child_end, SHUT_WR);
    spec.stdio[STDIN_FILENO] = ChildFd::of(child_end);  // the child's copy loses close-on-exec
  }
  spec.stdio[STDOUT_FILENO] = ChildFd::file(options.stdout_path, O_WRONLY | O_CREAT | O_TRUNC);
  spec.stdio[STDERR_FILENO] = options.stderr_fd >= 0
                                  ? ChildFd::of(options.stderr_fd)
                                  : ChildFd::file(options.stderr_path, O_WRONLY | O_CREAT | O_TRUNC);
  try {
    pid_ = spawn(spec);
  } catch (...) {
    if (child_end >= 0) close(child_end);
    if (stdin_fd_ >= 0) close(stdin_fd_);
    stdin_fd_ = -1;
    throw;
  }
  if (child_end >= 0) close(child_end);
}

Subprocess::~Subprocess() {
  if (!waited_) wait();
}

bool Subprocess::write_stdin(const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    if (stdin_fd_ < 0) return false;
    const ssize_t n = send(stdin_fd_, p, size, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;  // EPIPE / ECONNRESET: the child is gone
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void Subprocess::close_stdin() {
  if (stdin_fd_ >= 0) close(stdin_fd_);
  stdin_fd_ = -1;
}

void Subprocess::kill() {
  if (!waited_) ::kill(pid_, SIGKILL);  // not yet reaped: pid_ is still this child
}

int Subprocess::wait() {
  close_stdin();
  if (waited_) return exit_code_of(status_);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) {
      status = -1;
      break;
    }
  }
  status_ = status;
  waited_ = true;
  return status < 0 ? -1 : exit_code_of(status);
}

CaptureResult run_and_capture(const std::vector<std::string>& argv) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw SpawnError(std::string("pipe failed: ") + std::strerror(errno), errno);
  ChildSpec spec;
  spec.argv = argv;
  spec.stdio[STDOUT_FILENO] = ChildFd::of(fds[1]);
  pid_t pid = -1;
  try {
    pid = spawn(spec);
  } catch (...) {
    close(fds[0]);
    close(fds[1]);
    throw;
  }
  close(fds[1]);
  CaptureResult result;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    result.out.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_code = exit_code_of(status);
  return result;
}

}  // namespace cartpole
