// Sweeps are append-only and resumable: a sweep killed at any point and
// resumed ends with the bytes of an uninterrupted sweep.
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_runner.h"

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
  const std::string text = slurp(dir + "/rollouts.csv");
  return std::max(0, line_count(text) - 1);
}

void expect_same_as_reference(const std::string& dir) {
  EXPECT_EQ(slurp(dir + "/sweep.csv"), slurp(reference_dir() + "/sweep.csv"));
  EXPECT_EQ(slurp(dir + "/sweep.json"), slurp(reference_dir() + "/sweep.json"));
  EXPECT_FALSE(fs::exists(dir + "/rollouts.csv"));
  EXPECT_FALSE(fs::exists(dir + "/sweep.pending.json"));
}

// Starts the sweep, SIGKILLs it once the journal holds `rows` rollouts.
void kill_after(const std::string& out, int rows) {
  const testing::RunningCli running = testing::start_cli(sweep_args(out), "kill");
  const bool reached = testing::wait_until([&] { return journal_rows(out) >= rows; });
  kill(running.pid, SIGKILL);
  const auto r = testing::wait_cli(running);
  ASSERT_TRUE(reached) << "the journal never held " << rows << " rollouts";
  ASSERT_EQ(r.exit_code, 128 + SIGKILL) << "the sweep ended before it was killed";
  EXPECT_FALSE(fs::exists(out + "/sweep.csv"));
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
  std::ofstream(out + "/rollouts.csv", std::ios::app) << "399,afotvsmc,0.5,o";  // a crash mid-append
  const auto r = run_cli(with_resume(sweep_args(out)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("dropped a torn last line"), std::string::npos) << r.err;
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
