#include "cartpole/base/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <optional>

#include "cartpole/base/program_path.h"

extern char** environ;

namespace cartpole {

namespace {

// In the child, before exec: reports `err` to the parent and exits.
[[noreturn]] void fail_in_child(int report_fd, int err) {
  while (::write(report_fd, &err, sizeof err) < 0 && errno == EINTR) {
  }
  ::_exit(127);
}

// In the child: makes fd `target` what `want` says.
int set_child_fd(int target, const ChildFd& want) {
  if (want.fd >= 0) {
    if (want.fd == target) {  // dup2 onto itself would keep close-on-exec
      const int flags = ::fcntl(target, F_GETFD);
      return flags < 0 || ::fcntl(target, F_SETFD, flags & ~FD_CLOEXEC) < 0 ? errno : 0;
    }
    return ::dup2(want.fd, target) < 0 ? errno : 0;
  }
  const char* path = want.path.empty() ? "/dev/null" : want.path.c_str();
  const int flags = want.path.empty() ? (target == STDIN_FILENO ? O_RDONLY : O_WRONLY) : want.flags;
  const int fd = ::open(path, flags | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  if (fd == target) return set_child_fd(target, ChildFd::of(fd));
  const int err = ::dup2(fd, target) < 0 ? errno : 0;
  ::close(fd);
  return err;
}

}  // namespace

int start_child(const ChildSpec& spec, pid_t& pid) {
  if (spec.argv.empty()) return EINVAL;
  const std::optional<std::string> program = find_program(spec.argv.front());
  if (!program) {
    return spec.argv.front().find('/') != std::string::npos && ::access(spec.argv.front().c_str(), F_OK) == 0
               ? EACCES
               : ENOENT;
  }
  std::vector<char*> argv;
  for (const std::string& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int report[2];  // the child's errno before exec; closed by a successful exec
  if (::pipe2(report, O_CLOEXEC) != 0) return errno;
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) {
    const int err = errno;
    ::close(report[0]);
    ::close(report[1]);
    return err;
  }
  if (child == 0) {
    ::close(report[0]);
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) fail_in_child(report[1], errno);
    if (::getppid() != parent) ::_exit(127);  // the parent died before the prctl
    if (!spec.cwd.empty() && ::chdir(spec.cwd.c_str()) != 0) fail_in_child(report[1], errno);
    // Targets in order 0, 1, 2: a source fd of ours above 2 is never overwritten first.
    for (int target = 0; target < 3; ++target) {
      if (const int err = set_child_fd(target, spec.stdio[static_cast<std::size_t>(target)]); err != 0) {
        fail_in_child(report[1], err);
      }
    }
    ::execve(program->c_str(), argv.data(), environ);
    fail_in_child(report[1], errno);
  }
  ::close(report[1]);
  int child_error = 0;
  ssize_t n = 0;
  while ((n = ::read(report[0], &child_error, sizeof child_error)) < 0 && errno == EINTR) {
  }
  ::close(report[0]);
  if (n == static_cast<ssize_t>(sizeof child_error)) {
    while (::waitpid(child, nullptr, 0) < 0 && errno == EINTR) {
    }
    return child_error;
  }
  pid = child;
  return 0;
}

}  // namespace cartpole
