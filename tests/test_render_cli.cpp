// `cartpole render` as the program runs it: CLI11 parsing, one-line errors
// on stderr and exit code 2 for bad input.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cartpole/base/number_format.h"
#include "command_line.h"
#include "test_render_support.h"

namespace cartpole {
namespace {

struct CliResult {
  int exit_code = 0;
  std::string out;
  std::string err;
};

// As main() runs it: the program's whole command line, with its error lines
// on stderr and its exit code.
CliResult run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "cartpole");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CliResult r;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  r.exit_code = cli::run_command_line(static_cast<int>(argv.size()), argv.data(), nullptr);
  r.err = ::testing::internal::GetCapturedStderr();
  r.out = ::testing::internal::GetCapturedStdout();
  return r;
}

TEST(RenderCli, BadOptionIsOneErrorLineAndExitCode2) {
  test::TempDir tmp;
  const std::string dir = tmp.path() + "/run";
  test::write_run_dir(dir, test::constant_trajectory({}));
  const CliResult r = run_cli({"render", dir, "--frames", "--width", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --width must be an integer in [16, 8192] px, got 0\n");

  const CliResult layout = run_cli({"render", dir, "--layout", "grid"});
  EXPECT_EQ(layout.exit_code, 2);
  EXPECT_EQ(layout.err, "error: --layout must be overlay or tiles, got 'grid'\n");
}

TEST(RenderCli, RunFolderWithoutTrajectoryIsExitCode2) {
  test::TempDir tmp;
  const CliResult r = run_cli({"render", tmp.path(), "--frames"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error: RUN_DIR"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no trajectory.csv"), std::string::npos) << r.err;
}

TEST(RenderCli, RendersFramesIntoTheOutFolder) {
  test::TempDir tmp;
  const std::string dir = tmp.path() + "/run";
  test::write_run_dir(dir, test::constant_trajectory({}, 0.1));
  const std::string out = tmp.path() + "/out";
  const CliResult r = run_cli({"render", dir, "--frames", "--width", "96", "--height", "64",
                               "--camera", "fixed", "--out", out});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/frames/frame_000007.png"));
  EXPECT_FALSE(std::filesystem::exists(out + "/video.mp4"));
}

// A cart 1e16 m down the rail (a valid run) made the posts' loop step a
// double by 1 past 2^53 for ever; it cannot be drawn (a double places it to
// 2 m there), so render says so before the first frame.
TEST(RenderCli, ACartWhereADoubleCannotPlaceItIsExitTwoNamingTheValue) {
  test::TempDir tmp;
  for (const double x : {1e16, -1e308}) {
    const std::string dir = tmp.path() + "/run";
    test::StateSpec state;
    state.x = x;
    test::write_run_dir(dir, test::constant_trajectory(state, 0.1));
    const std::string out = tmp.path() + "/out";
    const CliResult r = run_cli({"render", dir, "--frames", "--width", "96", "--height", "64", "--out", out});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, "error: " + dir + "/trajectory.csv: x = " + format_number(x) +
                         " m at data row 1 cannot be drawn; allowed: |x| <= 1e+09 m\n");
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

// --t0 and --t1 are optional: given, they bound the window; absent, the
// window is the whole trajectory.
TEST(RenderCli, T0AndT1BoundTheWindowOnlyWhenGiven) {
  test::TempDir tmp;
  const std::string dir = tmp.path() + "/run";
  test::write_run_dir(dir, test::constant_trajectory({}, 0.1));
  const std::vector<std::string> common{"render", dir, "--frames", "--width", "96", "--height", "64"};
  auto with = [&](std::vector<std::string> extra, const std::string& out) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"--out", tmp.path() + "/" + out});
    return run_cli(args);
  };
  const CliResult whole = with({}, "whole");
  EXPECT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_NE(whole.out.find("t = [0.000, 0.100] s"), std::string::npos) << whole.out;
  const CliResult window = with({"--t0", "0.05"}, "late");
  EXPECT_EQ(window.exit_code, 0) << window.err;
  EXPECT_NE(window.out.find("t = [0.050, 0.100] s"), std::string::npos) << window.out;
  const CliResult early = with({"--t1", "0.05"}, "early");
  EXPECT_EQ(early.exit_code, 0) << early.err;
  EXPECT_NE(early.out.find("t = [0.000, 0.050] s"), std::string::npos) << early.out;
}

}  // namespace
}  // namespace cartpole
