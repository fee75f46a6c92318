// start_child (base/child_process.h): errors reported as posix_spawnp
// reports them, with nothing left running; fds set up as asked.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/base/child_process.h"

namespace cartpole {
namespace {

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// No child of this process is left (waitpid has none to report).
bool no_children_left() { return waitpid(-1, nullptr, WNOHANG) < 0 && errno == ECHILD; }

TEST(ChildProcess, AMissingProgramOrFolderIsTheErrnoOfWhatFailedAndLeavesNoChild) {
  pid_t pid = -1;
  EXPECT_EQ(start_child({{"cartpole-no-such-program"}, "", {}}, pid), ENOENT);
  EXPECT_EQ(start_child({{"/nonexistent/ffmpeg"}, "", {}}, pid), ENOENT);
  const std::string plain = ::testing::TempDir() + "child_process_not_executable";
  std::ofstream(plain) << "not a program\n";
  std::filesystem::permissions(plain, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  EXPECT_EQ(start_child({{plain}, "", {}}, pid), EACCES);  // there, not executable
  // The chdir fails in the child, which reports it before exec.
  EXPECT_EQ(start_child({{"true"}, "/nonexistent-folder", {}}, pid), ENOENT);
  ChildSpec bad_file{{"true"}, "", {}};
  bad_file.stdio[1] = ChildFd::file("/nonexistent-folder/out", O_WRONLY | O_CREAT);
  EXPECT_EQ(start_child(bad_file, pid), ENOENT);
  EXPECT_EQ(start_child({{}, "", {}}, pid), EINVAL);
  EXPECT_TRUE(no_children_left());
}

TEST(ChildProcess, RunsInItsFolderWithItsOutputOnTheGivenFd) {
  int fds[2];
  ASSERT_EQ(pipe2(fds, O_CLOEXEC), 0);
  ChildSpec spec{{"pwd"}, "/usr", {}};
  spec.stdio[1] = ChildFd::of(fds[1]);
  pid_t pid = -1;
  ASSERT_EQ(start_child(spec, pid), 0);
  close(fds[1]);
  std::string out;
  char buffer[256];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) out.append(buffer, static_cast<std::size_t>(n));
  close(fds[0]);
  EXPECT_EQ(wait_for(pid), 0);
  EXPECT_EQ(out, "/usr\n");
}

}  // namespace
}  // namespace cartpole
