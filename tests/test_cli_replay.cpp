// replay: a saved run re-run from its scenario.toml, byte for byte.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cartpole/app/json_text.h"
#include "cli_runner.h"

namespace cartpole {
namespace {

using testing::fresh_dir;
using testing::run_cli;
using testing::slurp;

TEST(Replay, AnUntouchedRunReplaysAndAnEditedCellIsFound) {
  const std::string out = fresh_dir("replay");
  ASSERT_EQ(run_cli({"run", testing::kPaperScenario, "--plant", "bullet", "--set", "sim.duration=1", "--out", out})
                .exit_code, 0);
  const auto summary = parse_json(slurp(out + "/summary.json"));
  for (const char* key : {"version", "scenario_hash", "bullet", "compiler", "platform"}) {
    EXPECT_TRUE(summary["provenance"].contains(key)) << key;
  }
  EXPECT_EQ(summary["provenance"]["bullet"], 324);
  EXPECT_EQ(summary["provenance"]["scenario_hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);

  const auto same = run_cli({"replay", out});
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_NE(same.out.find("identical"), std::string::npos);

  // Line 5, cell 4 (theta): change its last digit.
  std::string csv = slurp(out + "/trajectory.csv");
  std::size_t line_start = 0;
  for (int i = 1; i < 5; ++i) line_start = csv.find('\n', line_start) + 1;
  std::size_t cell = line_start;
  for (int i = 1; i < 4; ++i) cell = csv.find(',', cell) + 1;
  const std::size_t cell_end = csv.find(',', cell);
  char& last = csv[cell_end - 1];
  last = last == '1' ? '2' : '1';
  std::ofstream(out + "/trajectory.csv", std::ios::binary) << csv;
  const auto edited = run_cli({"replay", out});
  EXPECT_EQ(edited.exit_code, 4) << edited.err;
  const std::string where = "trajectory.csv differs at line 5, column " + std::to_string(cell_end - line_start);
  EXPECT_NE(edited.err.find(where), std::string::npos) << edited.err;
}

// A run stopped by a signal replays to where it stopped: its last row's
// lumped Delta stays empty (no next row), and its summary says interrupted.
TEST(Replay, AnInterruptedRunReplaysToItsSavedLength) {
  const std::string root = fresh_dir("replay_interrupted");
  const std::string out = root + "/run";
  const auto running = testing::start_cli(
      {"run", testing::kPaperScenario, "--plant", "bullet", "--set", "sim.duration=2000", "--out", out}, "replay_int");
  ASSERT_TRUE(testing::wait_until([&] { return std::filesystem::exists(root + "/.run.lock") && !slurp(root + "/.run.lock").empty(); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(running.pid, SIGINT);
  ASSERT_EQ(testing::wait_cli(running).exit_code, 128 + SIGINT);
  ASSERT_EQ(parse_json(slurp(out + "/summary.json"))["status"], "interrupted");
  const auto replayed = run_cli({"replay", out});
  EXPECT_EQ(replayed.exit_code, 0) << replayed.err;
  EXPECT_NE(replayed.out.find("identical"), std::string::npos) << replayed.out;
}

// The rows are compared as the replay makes them, and the replay stops at
// the first difference: a folder whose scenario asks for 1e5 s but whose
// trajectory holds 1 s is found to differ where the saved rows end, without
// simulating (or holding: ~19 GB) the other 99,999 s.
TEST(Replay, StopsAtTheFirstDifferenceInsteadOfReplayingTheWholeDuration) {
  const std::string out = fresh_dir("replay_short");
  ASSERT_EQ(run_cli({"run", testing::kPaperScenario, "--plant", "exact", "--set", "sim.duration=1", "--out", out})
                .exit_code, 0);
  std::string scenario = slurp(out + "/scenario.toml");
  const std::string from = "\nduration = 1.0  # s\n";
  const std::size_t at = scenario.find(from);
  ASSERT_NE(at, std::string::npos) << scenario;
  scenario.replace(at, from.size(), "\nduration = 1e+05  # s\n");  // as the scenario writer spells 1e5
  std::ofstream(out + "/scenario.toml", std::ios::binary) << scenario;
  const auto r = run_cli({"replay", out});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  // 1001 rows and the header: the saved file ends before line 1002.
  EXPECT_NE(r.err.find("trajectory.csv differs at line 1002"), std::string::npos) << r.err;
}

// Replay reads one published run even while `run --out` replaces the
// folder again and again (with runs of two lengths): never a false
// difference from files of two runs.
TEST(Replay, ARewriteOfTheFolderDuringTheReplayGivesNoFalseDifference) {
  const std::string root = fresh_dir("replay_rewrite");
  const std::string out = root + "/run";
  const auto run = [&](int i) {
    return run_cli({"run", testing::kPaperScenario, "--plant", "exact", "--set",
                    "sim.duration=" + std::to_string(1 + i % 2), "--out", out});
  };
  ASSERT_EQ(run(0).exit_code, 0);
  std::atomic<bool> writing{true};
  std::thread writer([&] {
    for (int i = 1; i <= 6; ++i) EXPECT_EQ(run(i).exit_code, 0);
    writing = false;
  });
  int replays = 0;
  while (writing || replays < 3) {
    const auto r = testing::wait_cli(testing::start_cli({"replay", out}, "replay_rw"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    ++replays;
  }
  writer.join();
}

}  // namespace
}  // namespace cartpole
