// Output folders: one writer at a time, a run folder replaced whole, default
// folders never overwritten, kinds not mixed, bad --out paths refused.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cartpole/app/json_text.h"
#include "cli_runner.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::line_count;
using testing::run_cli;
using testing::slurp;

const std::string& kPaper = testing::kPaperScenario;

std::set<std::string> names_in(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// Staging folders and temporaries of `dir`: inside it, or beside it under its name.
std::vector<std::string> leftovers(const std::string& dir) {
  std::vector<std::string> found;
  const auto stray = [](const std::string& name) {
    return name.find(".staging.") != std::string::npos || name.find(".tmp.") != std::string::npos;
  };
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (stray(e.path().filename().string())) found.push_back(e.path().string());
    }
  }
  std::string mine = ".";  // appended: GCC 12 warns falsely (-Wrestrict) on "." + name
  mine += fs::path(dir).filename().string() + ".";
  for (const auto& e : fs::directory_iterator(fs::path(dir).parent_path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(mine, 0) == 0 && stray(name)) found.push_back(e.path().string());
  }
  return found;
}

void expect_one_error_line(const testing::CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(OutputFolders, TwoRunsIntoOneFolderOneWinsTheOtherExitsTwoNamingThePid) {
  const std::string root = fresh_dir("race");
  const std::string out = root + "/run";
  // Long enough (Bullet, 300 s: seconds of work) that the second starts while the
  // first holds the lock, however slowly either starts on a loaded machine.
  const std::vector<std::string> args = {"run", kPaper, "--plant", "bullet", "--set", "sim.duration=300", "--out", out};
  const testing::RunningCli first = testing::start_cli(args, "race1");
  const std::string lock = root + "/.run.lock";
  ASSERT_TRUE(testing::wait_until([&] { return fs::exists(lock) && !slurp(lock).empty(); }));
  const testing::CliResult second = run_cli(args);
  const testing::CliResult first_result = testing::wait_cli(first);
  EXPECT_EQ(first_result.exit_code, 0) << first_result.err;
  expect_one_error_line(second, "(pid " + std::to_string(first.pid) + ")");
  EXPECT_EQ(names_in(out), (std::set<std::string>{".cartpole-output", "scenario.toml", "summary.json", "trajectory.csv"}));
  EXPECT_EQ(parse_json(slurp(out + "/summary.json"))["status"], "ok");
  EXPECT_TRUE(leftovers(out).empty()) << leftovers(out).front();
}

TEST(OutputFolders, ARerunReplacesTheWholeFolder) {
  const std::string out = fresh_dir("rerun");
  ASSERT_EQ(run_cli({"run", kPaper, "--set", "sim.duration=1", "--out", out}).exit_code, 0);
  // Files an earlier render left (a video, frames) are not part of the new run.
  std::ofstream(out + "/video.mp4") << "old";
  fs::create_directories(out + "/frames");
  std::ofstream(out + "/frames/frame_000001.png") << "old";
  ASSERT_EQ(run_cli({"run", kPaper, "--set", "sim.duration=2", "--out", out}).exit_code, 0);
  EXPECT_EQ(names_in(out), (std::set<std::string>{".cartpole-output", "scenario.toml", "summary.json", "trajectory.csv"}));
  EXPECT_NE(slurp(out + "/scenario.toml").find("duration = 2.0"), std::string::npos);
  EXPECT_TRUE(leftovers(out).empty());
}

// --out LINK (a symbolic link to a run folder) stands for the folder it
// points to: that folder is locked and replaced, the link stays a link to it.
TEST(OutputFolders, ARunThroughALinkReplacesTheFolderItPointsTo) {
  const std::string root = fresh_dir("through_link");
  const std::string real = root + "/real";
  const std::string link = root + "/link";
  ASSERT_EQ(run_cli({"run", kPaper, "--plant", "paper", "--set", "sim.duration=1", "--out", real}).exit_code, 0);
  fs::create_symlink("real", link);
  const auto r = run_cli({"run", kPaper, "--plant", "paper", "--set", "sim.duration=2", "--out", link});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(fs::read_symlink(link), fs::path("real"));
  EXPECT_NE(slurp(real + "/scenario.toml").find("duration = 2.0"), std::string::npos);
  EXPECT_NE(r.out.find("-> " + fs::canonical(real).string() + "\n"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(root + "/.link.lock"));  // the target's lock, not one of the link's name
  EXPECT_TRUE(leftovers(real).empty());
  // A writer of the target holds it for the link too.
  const testing::RunningCli holder = testing::start_cli(
      {"run", kPaper, "--plant", "bullet", "--set", "sim.duration=300", "--out", real}, "link_holder");
  const std::string lock = root + "/.real.lock";
  ASSERT_TRUE(testing::wait_until([&] { return fs::exists(lock) && slurp(lock) == std::to_string(holder.pid) + "\n"; }));
  const auto second = run_cli({"run", kPaper, "--plant", "paper", "--set", "sim.duration=1", "--out", link});
  kill(holder.pid, SIGKILL);
  (void)testing::wait_cli(holder);
  expect_one_error_line(second, "(pid " + std::to_string(holder.pid) + ")");
}

TEST(OutputFolders, DefaultFoldersNeverOverwrite) {
  const std::string cwd = fresh_dir("defaults");
  fs::create_directories(cwd);
  const auto a = testing::run_cli_in(cwd, {"run", kPaper, "--set", "sim.duration=1"});
  const auto b = testing::run_cli_in(cwd, {"run", kPaper, "--set", "sim.duration=1"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(a.out.find("-> renders/paper/aftsmc-do-bullet\n"), std::string::npos) << a.out;
  EXPECT_NE(b.out.find("-> renders/paper/aftsmc-do-bullet-2\n"), std::string::npos) << b.out;
  EXPECT_TRUE(fs::exists(cwd + "/renders/paper/aftsmc-do-bullet/trajectory.csv"));
  EXPECT_TRUE(fs::exists(cwd + "/renders/paper/aftsmc-do-bullet-2/trajectory.csv"));
}

TEST(OutputFolders, AFolderOfAnotherKindIsRefused) {
  const std::string sweep = fresh_dir("kind_sweep");
  ASSERT_EQ(run_cli({"sweep", kPaper, "--plant", "paper", "--controllers", "aftsmc-do", "--set", "sim.duration=1",
                     "--no-plots", "--out", sweep}).exit_code, 0);
  expect_one_error_line(run_cli({"run", kPaper, "--out", sweep}), "--out " + sweep + ": is the output of `sweep`, not of `run`");
  EXPECT_TRUE(fs::exists(sweep + "/sweep.csv"));
  // An unmarked folder that is not a run's is never replaced by a run.
  const std::string other = fresh_dir("kind_other");
  fs::create_directories(other);
  std::ofstream(other + "/notes.txt") << "mine";
  expect_one_error_line(run_cli({"run", kPaper, "--out", other}), "exists and is not a run folder");
  EXPECT_EQ(slurp(other + "/notes.txt"), "mine");
}

TEST(OutputFolders, MergeOntoAShardFolderIsRefused) {
  const std::string root = fresh_dir("merge_shard");
  const std::vector<std::string> common = {"sweep", kPaper, "--plant", "paper", "--controllers", "aftsmc-do",
                                           "--set", "sim.duration=1", "--grid", "initial.theta=0.1:0.3:3"};
  for (int k = 1; k <= 2; ++k) {
    std::vector<std::string> args = common;
    args.insert(args.end(), {"--shard", std::to_string(k) + "/2", "--out", root + "/s" + std::to_string(k)});
    ASSERT_EQ(run_cli(args).exit_code, 0);
  }
  const std::string before = slurp(root + "/s1/sweep.csv");
  expect_one_error_line(run_cli({"merge", root + "/s1", root + "/s2", "--out", root + "/s1"}), "--out " + root + "/s1");
  expect_one_error_line(run_cli({"merge", root + "/s2", "--out", root + "/s1"}), "is a shard folder");
  // Nor inside one: a sweep in a shard's folder.
  expect_one_error_line(run_cli({"merge", root + "/s1", root + "/s2", "--out", root + "/s1/sub"}),
                        "--out " + root + "/s1/sub: is inside " + root + "/s1, one of the shard folders being merged");
  expect_one_error_line(run_cli({"merge", root + "/s2", "--out", root + "/s1/a/b"}),
                        "--out " + root + "/s1/a/b: is inside the shard folder " + fs::canonical(root + "/s1").string());
  EXPECT_EQ(names_in(root + "/s1"), (std::set<std::string>{".cartpole-output", "sweep.csv", "sweep.json"}));
  EXPECT_EQ(slurp(root + "/s1/sweep.csv"), before);
  EXPECT_EQ(run_cli({"merge", root + "/s1", root + "/s2", "--out", root + "/all"}).exit_code, 0);
}

TEST(OutputFolders, BadOutPathsExitTwoNamingThePath) {
  const std::string root = fresh_dir("bad_out");
  fs::create_directories(root);
  std::ofstream(root + "/file") << "x";
  fs::create_symlink(root + "/missing-target", root + "/dangling");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {root + "/file/run", root + "/file is a file, not a folder"},
      {root + "/dangling", root + "/dangling: is a dangling symbolic link"},
      {root + "/file", root + "/file: exists and is not a directory"},
      {"/proc/cartpole-no-such/run", "/proc/cartpole-no-such/run"},
  };
  for (const auto& [out, needle] : cases) {
    for (const std::string command : {"run", "sweep"}) {
      std::vector<std::string> args = {command, kPaper, "--set", "sim.duration=1", "--out", out};
      if (command == "sweep") args.insert(args.end(), {"--plant", "paper", "--controllers", "aftsmc-do"});
      const auto r = run_cli(args);
      SCOPED_TRACE(command + " --out " + out);
      expect_one_error_line(r, needle);
    }
  }
}

TEST(OutputFolders, AReadOnlyFolderExitsTwo) {
  if (geteuid() == 0) GTEST_SKIP() << "running as root: permissions do not stop writes (the /proc case covers it)";
  const std::string root = fresh_dir("read_only");
  fs::create_directories(root);
  chmod(root.c_str(), 0555);
  const auto r = run_cli({"run", kPaper, "--set", "sim.duration=1", "--out", root + "/run"});
  chmod(root.c_str(), 0755);
  expect_one_error_line(r, root);
}

}  // namespace
}  // namespace cartpole
