// `cartpole render` as the program runs it: CLI11 parsing, one-line errors
// on stderr and exit code 2 for bad input.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "render_command.h"
#include "test_render_support.h"

namespace cartpole {
namespace {

struct CliResult {
  int exit_code = 0;
  std::string err;
};

// As main() does: parse, and turn CLI11's exceptions into an exit code.
CliResult run_cli(std::vector<std::string> args) {
  CLI::App app{"cartpole"};
  app.require_subcommand(1);
  cli::add_render_command(app);
  args.insert(args.begin(), "cartpole");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CliResult r;
  ::testing::internal::CaptureStderr();
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    r.exit_code = app.exit(e);
  }
  r.err = ::testing::internal::GetCapturedStderr();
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

}  // namespace
}  // namespace cartpole
