// Settled is part of the outcome: summary.json "settled", run's result line,
// and a sweep's settled_rate beside completed_rate.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cartpole/analysis/compare_report.h"
#include "cartpole/app/json_text.h"
#include "cli_runner.h"

namespace cartpole::analysis {
namespace {

using cartpole::testing::fresh_dir;
using cartpole::testing::run_cli;
using cartpole::testing::slurp;

const std::string& kPaper = cartpole::testing::kPaperScenario;

TEST(ReportOutcome, ARunThatNeverSettlesSaysSo) {
  const std::string out = fresh_dir("never_settles");
  // 0.4 s is too short to bring e1 from 0.3 rad into the 0.02 rad band.
  const auto r = run_cli({"run", kPaper, "--set", "sim.duration=0.4", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("never settled"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("settling never"), std::string::npos) << r.out;
  const auto s = parse_json(slurp(out + "/summary.json"));
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["settled"], false);
  EXPECT_TRUE(s["metrics"]["settling_time"].is_null());
}

TEST(ReportOutcome, AStoppedRunsMetricsAreNeverTabledBesideACompletedRun) {
  // On upright.toml (a 1 m track) smc leaves the track, lqr holds: smc's IAE
  // covers 2.25 s only, and the tables show where it stopped instead.
  const std::string out = fresh_dir("stopped_in_tables");
  const auto r = run_cli({"compare", std::string(CARTPOLE_ASSET_DIR) + "/scenarios/upright.toml", "--controllers",
                          "lqr,smc", "--plants", "exact", "--out", out});
  ASSERT_EQ(r.exit_code, 3) << r.err;  // a rollout stopped early
  const auto doc = parse_json(slurp(out + "/compare.json"));
  ASSERT_EQ(doc["runs"][1]["status"], "track_limit");
  const double t = doc["runs"][1]["stopped_at"].get<double>();
  char stopped[64];
  std::snprintf(stopped, sizeof stopped, "stopped at %.4g s (track_limit)", t);
  for (const char* file : {"/compare.md", "/report.md"}) {
    const std::string md = slurp(out + file);
    const auto iae_row = md.find("| iae");
    ASSERT_NE(iae_row, std::string::npos) << file;
    const std::string row = md.substr(iae_row, md.find('\n', iae_row) - iae_row);
    EXPECT_NE(row.find(stopped), std::string::npos) << file << ": " << row;
  }
}

TEST(ReportOutcome, ARunThatSettlesSaysWhen) {
  const std::string out = fresh_dir("settles");
  const auto r = run_cli({"run", kPaper, "--set", "sim.duration=3", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(": ok, settled at "), std::string::npos) << r.out;
  const auto s = parse_json(slurp(out + "/summary.json"));
  EXPECT_EQ(s["settled"], true);
  EXPECT_TRUE(s["metrics"]["settling_time"].is_number());
}

TEST(ReportOutcome, ASweepReportsSettledRateBesideCompletedRate) {
  const std::string out = fresh_dir("settled_rate");
  // passive applies no force: the pole falls and swings, the run completes, e1 never settles.
  const auto r = run_cli({"sweep", kPaper, "--controllers", "aftsmc-do,passive", "--plant", "paper", "--set",
                          "sim.duration=3", "--grid", "initial.theta=0.1:0.3:2", "--out", out, "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = parse_json(slurp(out + "/sweep.json"));
  const auto& a = j["controllers"]["aftsmc-do"];
  const auto& p = j["controllers"]["passive"];
  EXPECT_EQ(a["completed_rate"], 1.0);
  EXPECT_EQ(a["settled_rate"], 1.0);
  EXPECT_EQ(p["completed_rate"], 1.0) << p.dump();
  EXPECT_EQ(p["settled_rate"], 0.0) << p.dump();
  EXPECT_EQ(p["success_rate"], p["completed_rate"]);  // the old name, one more release
  EXPECT_NE(r.out.find("settled 0"), std::string::npos) << r.out;
}

TEST(ReportOutcome, AReportOverSeedsGivesEachRunsMeanAndHalfIntervalOverTheSeeds) {
  const std::string out = fresh_dir("report_over_seeds");
  const auto r = run_cli({"compare", kPaper, "--controllers", "aftsmc-do,lqr", "--plants", "paper", "--seeds", "3",
                          "--set", "sim.duration=2", "--out", out});
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.err;
  const std::string report = slurp(out + "/report.md");
  EXPECT_NE(report.find("Seed 0, 3 seeds per run;"), std::string::npos) << report;
  EXPECT_NE(report.find("over N = 3 seeds"), std::string::npos) << report;
  const auto doc = parse_json(slurp(out + "/compare.json"));
  ASSERT_EQ(doc["runs"].size(), 2u);
  // Each iae cell by hand: the mean of the three seeds' values ± t(0.975, 2) s / sqrt(3).
  constexpr double kT975With2Dof = 4.302652729911275;
  const auto iae_row = report.find("| iae [");
  ASSERT_NE(iae_row, std::string::npos) << report;
  std::string expected = "| iae [rad s] |";
  for (const auto& run : doc["runs"]) {
    ASSERT_EQ(run["seeds"].size(), 3u);
    double v[3];
    for (std::size_t k = 0; k < 3; ++k) v[k] = run["seeds"][k]["metrics"]["iae"].get<double>();
    EXPECT_NE(v[0], v[1]);  // the seeds differ
    const double mean = (v[0] + v[1] + v[2]) / 3.0;
    const double sd = std::sqrt(((v[0] - mean) * (v[0] - mean) + (v[1] - mean) * (v[1] - mean) +
                                 (v[2] - mean) * (v[2] - mean)) / 2.0);
    char cell[64];
    std::snprintf(cell, sizeof cell, " %.4g ± %.2g |", mean, kT975With2Dof * sd / std::sqrt(3.0));
    expected += cell;
  }
  EXPECT_EQ(report.substr(iae_row, report.find('\n', iae_row) - iae_row), expected);
  // The report of the folder read back from disk gives the same statistics.
  EXPECT_EQ(compare_report_markdown(out), report);
}

}  // namespace
}  // namespace cartpole::analysis
