#include "cartpole/render/subprocess.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace cartpole {

namespace {

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// Owns a posix_spawn_file_actions_t for one spawn.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

pid_t spawn(const std::vector<std::string>& argv, FileActions& actions) {
  if (argv.empty()) throw SpawnError("cannot start a program from an empty argument vector", EINVAL);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], actions.get(), nullptr, args.data(), environ);
  if (rc != 0) {
    throw SpawnError("cannot start " + argv[0] + ": " + std::strerror(rc), rc);
  }
  return pid;
}

}  // namespace

Subprocess::Subprocess(const std::vector<std::string>& argv, const SpawnOptions& options) {
  FileActions actions;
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
    // dup2 onto fd 0 clears close-on-exec for the child's copy only.
    posix_spawn_file_actions_adddup2(actions.get(), child_end, STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, options.stdout_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, options.stderr_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  try {
    pid_ = spawn(argv, actions);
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
  FileActions actions;
  posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(actions.get(), fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  try {
    pid = spawn(argv, actions);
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
