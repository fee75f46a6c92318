#pragma once
// Starting a child program that cannot outlive this process: the one way
// cartpole starts ffmpeg (render/subprocess.h) and gnuplot (analysis/plot.h).
//
// posix_spawn cannot give a child a parent-death signal, so the child is
// started with fork and exec: before exec it asks the kernel for SIGKILL when
// its parent goes (prctl PR_SET_PDEATHSIG), then checks that the parent has
// not gone already (getppid against the pid that forked it; a parent killed
// before the prctl would otherwise be missed) and exits if it has. A
// SIGKILLed cartpole therefore leaves no ffmpeg encoding and no gnuplot
// drawing into a folder nobody will publish.
//
// Linux sends the signal when the *thread* that started the child ends, not
// only the process: start a child and wait for it on the same thread (every
// caller does: Subprocess waits in its destructor, plot.cpp before it returns).
//
// Everything the child needs (the program's path, argv, the files for fds
// 0-2) is prepared before the fork; between fork and exec the child calls
// only async-signal-safe functions (it is a copy of a multithreaded process).
// The child keeps the signal mask of the thread that started it, as with
// posix_spawn.

#include <array>
#include <string>
#include <vector>

#include <sys/types.h>

namespace cartpole {

// What one of the child's fds 0, 1, 2 is.
struct ChildFd {
  int fd = -1;          // >= 0: this fd of ours, duplicated onto it
  std::string path;     // else: this file, opened with `flags` (mode 0644)
  int flags = 0;

  [[nodiscard]] static ChildFd of(int fd) { return {fd, "", 0}; }
  [[nodiscard]] static ChildFd file(std::string path, int flags) { return {-1, std::move(path), flags}; }
};

struct ChildSpec {
  std::vector<std::string> argv;  // argv[0] looked up on PATH unless it holds a '/' (program_path.h)
  std::string cwd;                // empty: this process's working folder
  std::array<ChildFd, 3> stdio;   // fds 0, 1, 2 (default: /dev/null)
};

// Starts the child; its pid in `pid`. Returns 0, or the errno value of what
// failed (ENOENT: no such program; the program's exec, chdir or an fd's open
// in the child), like posix_spawnp; then nothing is left running.
[[nodiscard]] int start_child(const ChildSpec& spec, pid_t& pid);

}  // namespace cartpole
