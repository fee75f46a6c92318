#pragma once
// A pid no process has any more: a child that has exited and been reaped
// (what a killed writer's debris names, base/output_debris.h).
#include <sys/wait.h>
#include <unistd.h>

namespace cartpole::testing {

inline pid_t dead_pid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

}  // namespace cartpole::testing
