// The programs cartpole starts (ffmpeg, gnuplot) die with it: a SIGKILLed
// cartpole leaves no child encoding or drawing (base/child_process.h). Each
// test puts a fake program in the real one's place that writes its pid and
// sleeps, kills cartpole once the fake runs, and waits for the fake to go.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "cli_runner.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::run_cli;
using testing::slurp;

// An executable shell script at `path` that writes its pid to `pid_file` and
// then sleeps ten minutes; `preamble` runs first (a fake ffmpeg answers -version).
void write_fake_program(const std::string& path, const std::string& pid_file, const std::string& preamble = "") {
  std::ofstream(path) << "#!/bin/sh\n" << preamble << "echo $$ > " << pid_file << ".tmp\nmv " << pid_file
                      << ".tmp " << pid_file << "\nexec sleep 600\n";
  fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
}

// Running: it exists and is not a zombie (a zombie has ended).
bool running(pid_t pid) {
  if (::kill(pid, 0) != 0) return false;
  const std::string stat = slurp("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t paren = stat.rfind(')');
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z';
}

// Waits for the fake to start, SIGKILLs cartpole, and expects the fake gone
// within 10 s (the kernel ends it at once; the bound is for a loaded machine).
void expect_child_dies_with(const testing::RunningCli& cli, const std::string& pid_file) {
  ASSERT_GT(cli.pid, 0);
  ASSERT_TRUE(testing::wait_until([&] { return fs::exists(pid_file); })) << "the fake program never started";
  const pid_t child = std::stoi(slurp(pid_file));
  ASSERT_GT(child, 0);
  ::kill(cli.pid, SIGKILL);
  const testing::CliResult r = testing::wait_cli(cli);
  EXPECT_EQ(r.exit_code, 128 + SIGKILL) << r.err;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (running(child) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const bool outlived = running(child);
  if (outlived) ::kill(child, SIGKILL);  // leave nothing behind either way
  EXPECT_FALSE(outlived) << "pid " << child << " outlived its SIGKILLed parent";
}

TEST(ChildPrograms, FfmpegDiesWithAKilledRender) {
  const std::string root = fresh_dir("child_ffmpeg");
  const std::string run = root + "/run";
  ASSERT_EQ(run_cli({"run", testing::kPaperScenario, "--plant", "paper", "--set", "sim.duration=2", "--out", run})
                .exit_code, 0);
  const std::string ffmpeg = root + "/ffmpeg";
  const std::string pid_file = root + "/ffmpeg.pid";
  write_fake_program(ffmpeg, pid_file, "if [ \"$1\" = -version ]; then echo 'ffmpeg version fake'; exit 0; fi\n");
  expect_child_dies_with(
      testing::start_cli({"render", run, "--video", "--ffmpeg", ffmpeg, "--out", root + "/render"}, "child_ffmpeg"),
      pid_file);
}

TEST(ChildPrograms, GnuplotDiesWithAKilledPlot) {
  const std::string root = fresh_dir("child_gnuplot");
  const std::string run = root + "/run";
  ASSERT_EQ(run_cli({"run", testing::kPaperScenario, "--plant", "paper", "--set", "sim.duration=1", "--out", run})
                .exit_code, 0);
  const std::string bin = root + "/bin";
  fs::create_directories(bin);
  const std::string pid_file = root + "/gnuplot.pid";
  write_fake_program(bin + "/gnuplot", pid_file);
  // The fake gnuplot first on PATH for this one start (start_cli passes this environment on).
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path != nullptr ? old_path : "/usr/bin:/bin";
  ::setenv("PATH", (bin + ":" + saved).c_str(), 1);
  const testing::RunningCli cli = testing::start_cli({"plot", run, "--out", root + "/plot"}, "child_gnuplot");
  ::setenv("PATH", saved.c_str(), 1);
  expect_child_dies_with(cli, pid_file);
}

}  // namespace
}  // namespace cartpole
