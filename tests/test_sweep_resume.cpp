// Sweeps are append-only and resumable: a sweep killed at any point and
// resumed ends with the files and bytes of an uninterrupted sweep. Until it
// is finished a sweep works in its pending folder beside its folder, which
// keeps an earlier sweep whole and loses all of it at once.
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "cli_runner.h"
#include "dead_pid.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::line_count;
using testing::run_cli;
using testing::slurp;

constexpr int kRollouts = 400;

std::vector<std::string> sweep_args(const std::string& out, const std::string& jobs = "1") {
  return {"sweep", testing::kPaperScenario, "--plant", "paper", "--controllers", "aftsmc-do,afotvsmc",
          "--grid", "initial.theta=-0.5:0.5:200", "--set", "sim.duration=5", "--no-plots", "--jobs", jobs,
          "--out", out};
}

std::vector<std::string> with_resume(std::vector<std::string> args) {
  args.push_back("--resume");
  return args;
}

// The uninterrupted sweep, once for all tests.
const std::string& reference_dir() {
  static const std::string dir = [] {
    const std::string d = fresh_dir("resume_reference");
    const auto r = run_cli(sweep_args(d, "2"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

// Rollout lines in the journal so far (the header excluded).
int journal_rows(const std::string& dir) {
  const std::string text = slurp(testing::pending_sweep_of(dir) + "/rollouts.csv");
  return std::max(0, line_count(text) - 1);
}

// Every file under `dir` (relative path -> bytes).
std::map<std::string, std::string> files_of(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path().string());
  }
  return files;
}

// The same files with the same bytes as the uninterrupted sweep (no journal,
// no temporaries), and no pending folder left.
void expect_same_as_reference(const std::string& dir) {
  EXPECT_EQ(files_of(dir), files_of(reference_dir()));
  EXPECT_FALSE(fs::exists(testing::pending_sweep_of(dir)));
}

// Starts the sweep, SIGKILLs it once the journal holds `rows` rollouts.
void kill_after(const std::string& out, int rows) {
  const testing::RunningCli running = testing::start_cli(sweep_args(out), "kill");
  const bool reached = testing::wait_until([&] { return journal_rows(out) >= rows; });
  kill(running.pid, SIGKILL);
  const auto r = testing::wait_cli(running);
  ASSERT_TRUE(reached) << "the journal never held " << rows << " rollouts";
  ASSERT_EQ(r.exit_code, 128 + SIGKILL) << "the sweep ended before it was killed";
  EXPECT_FALSE(fs::exists(out + "/" + "rollouts.csv"));  // the journal is in the pending folder
}

class KillAndResume : public ::testing::TestWithParam<int> {};

TEST_P(KillAndResume, ResumedSweepIsByteIdentical) {
  (void)reference_dir();
  const std::string out = fresh_dir("killed_" + std::to_string(GetParam()));
  kill_after(out, GetParam());
  const int kept = journal_rows(out);
  EXPECT_GE(kept, GetParam());
  const auto r = run_cli(with_resume(sweep_args(out, "2")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("resuming: " + std::to_string(kept) + " rollouts done"), std::string::npos) << r.out;
  expect_same_as_reference(out);
}

INSTANTIATE_TEST_SUITE_P(EarlyMidLate, KillAndResume, ::testing::Values(5, kRollouts / 2, kRollouts * 9 / 10));

TEST(SweepResume, ATornLastLineIsDroppedAndRerun) {
  (void)reference_dir();
  const std::string out = fresh_dir("torn");
  kill_after(out, 40);
  std::ofstream(testing::pending_sweep_of(out) + "/rollouts.csv", std::ios::app) << "399,afotvsmc,0.5,o";  // a crash mid-append
  const auto r = run_cli(with_resume(sweep_args(out)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("dropped a torn last line"), std::string::npos) << r.err;
  expect_same_as_reference(out);
}

// What a sweep killed while writing its tables leaves (atomic_file.h
// temporaries) is removed by the resume: the folder equals an uninterrupted one.
TEST(SweepResume, AResumedSweepLeavesNoTemporaries) {
  (void)reference_dir();
  const std::string out = fresh_dir("resume_temporaries");
  kill_after(out, 20);
  const std::string tag = ".tmp." + std::to_string(testing::dead_pid()) + ".0";
  for (const char* name : {"sweep.json", "sweep.csv"}) {
    std::ofstream(testing::pending_sweep_of(out) + "/" + name + tag) << "half a file";
  }
  const auto r = run_cli(with_resume(sweep_args(out, "2")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_as_reference(out);
}

// A sweep over an earlier one: killed, it leaves the earlier sweep whole
// (plots and all); finished, nothing of the earlier one stays (no plots, as
// this one draws none).
TEST(SweepResume, ASweepOverAnEarlierOneReplacesItWhole) {
  (void)reference_dir();
  const std::string out = fresh_dir("resume_over_earlier");
  std::vector<std::string> earlier = {"sweep", testing::kPaperScenario, "--plant", "paper", "--controllers", "lqr",
                                      "--grid", "initial.theta=0.1:0.3:3", "--set", "sim.duration=0.5", "--out", out};
  const auto first = run_cli(earlier);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::map<std::string, std::string> before = files_of(out);
  kill_after(out, 30);
  EXPECT_EQ(files_of(out), before);  // the earlier sweep, whole
  const auto fresh = run_cli(sweep_args(out));
  EXPECT_EQ(fresh.exit_code, 2);  // the interrupted sweep is not thrown away
  EXPECT_EQ(files_of(out), before);
  const auto r = run_cli(with_resume(sweep_args(out, "2")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_as_reference(out);
}

TEST(SweepResume, DifferentArgumentsAreRefused) {
  const std::string out = fresh_dir("resume_other");
  kill_after(out, 10);
  std::vector<std::string> other = sweep_args(out);
  other[7] = "initial.theta=-0.5:0.5:201";
  const auto r = run_cli(with_resume(other));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--resume: the arguments differ"), std::string::npos) << r.err;
  // Without --resume the interrupted sweep is not thrown away either.
  const auto fresh = run_cli(sweep_args(out));
  EXPECT_EQ(fresh.exit_code, 2);
  EXPECT_NE(fresh.err.find("holds an interrupted sweep"), std::string::npos) << fresh.err;
  EXPECT_GE(journal_rows(out), 10);
}

TEST(SweepResume, AnUnwritableFolderFailsBeforeTheFirstRollout) {
  const std::string out = "/proc/cartpole-no-such/sweep";
  const auto r = run_cli(sweep_args(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("rollouts"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace cartpole
