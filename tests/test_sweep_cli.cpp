// The sweep, merge and fixed-time commands: --jobs and --shard give the same
// bytes, bad specs give exit 2 and one line, outputs land where asked.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cartpole/app/json_text.h"
#include "cli_runner.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;
using testing::fresh_dir;
using testing::line_count;
using testing::slurp;

const std::string& kPaper = testing::kPaperScenario;

std::vector<std::string> sweep_args(const std::string& out) {
  return {"sweep", kPaper, "--set", "sim.duration=1", "--grid", "controller.aftsmc-do.k1=2:6:3", "--random",
          "initial.theta=uniform(0.1,0.5)", "--samples", "2", "--seed", "3", "--out", out, "--no-plots"};
}

// The sweep's results are on disk before its plots: a gnuplot that fails
// costs the plots (one warning line), not the sweep.
TEST(SweepCli, AFailingGnuplotIsAWarningAndTheResultsStay) {
  const std::string out = fresh_dir("gnuplot_fails");
  const fs::path bin = fs::path(fresh_dir("gnuplot_fails_bin"));
  fs::create_directories(bin);
  {
    std::ofstream script(bin / "gnuplot");
    script << "#!/bin/sh\necho 'gnuplot: cannot open display' >&2\nexit 1\n";
  }
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path != nullptr ? old_path : "";
  setenv("PATH", (bin.string() + ":" + saved).c_str(), 1);
  const auto r = run_cli({"sweep", kPaper, "--controllers", "aftsmc-do", "--set", "sim.duration=0.5", "--grid",
                          "initial.theta=0.1:0.3:2", "--grid", "initial.theta_dot=0:1:2", "--out", out});
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: plots not drawn"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out + "/sweep.csv"));
  EXPECT_TRUE(fs::exists(out + "/sweep.json"));
}

TEST(SweepCli, JobsAndShardsGiveTheSameBytes) {
  const std::string one = fresh_dir("j1"), two = fresh_dir("j2");
  auto a = sweep_args(one);
  a.insert(a.end(), {"--jobs", "1"});
  auto b = sweep_args(two);
  b.insert(b.end(), {"--jobs", "2"});
  const auto r1 = run_cli(a);
  const auto r2 = run_cli(b);
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  std::printf("%s%s", r1.out.c_str(), r2.out.c_str());
  EXPECT_EQ(slurp(one + "/sweep.csv"), slurp(two + "/sweep.csv"));
  EXPECT_EQ(slurp(one + "/sweep.json"), slurp(two + "/sweep.json"));
  EXPECT_EQ(r1.err, "");  // no progress line when stderr is not a terminal

  std::vector<std::string> merge = {"merge"};
  for (const char* k : {"1/2", "2/2"}) {
    const std::string dir = fresh_dir(std::string("shard") + k[0]);
    auto args = sweep_args(dir);
    args.insert(args.end(), {"--shard", k});
    const auto r = run_cli(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    merge.push_back(dir);
  }
  const std::string merged = fresh_dir("merged");
  merge.insert(merge.end(), {"--out", merged, "--no-plots"});
  const auto m = run_cli(merge);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(slurp(merged + "/sweep.csv"), slurp(one + "/sweep.csv"));
  EXPECT_EQ(slurp(merged + "/sweep.json"), slurp(one + "/sweep.json"));
  const auto j = parse_json(slurp(one + "/sweep.json"));
  EXPECT_EQ(j["sweep"]["rollouts"], 12);
  EXPECT_TRUE(j["shard"].is_null());
  EXPECT_EQ(j["controllers"]["aftsmc-do"]["count"], 6);
}

TEST(SweepCli, BadInputGivesExitTwoAndOneLine) {
  const std::string out = fresh_dir("bad");
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {{"sweep", kPaper, "--grid", "sim.durration=1:2:2", "--out", out}, "unknown key 'sim.durration'"},
      {{"sweep", kPaper, "--grid", "sim.duration=2:1:2", "--out", out}, "LO = 2 must not exceed HI = 1"},
      {{"sweep", kPaper, "--grid", "sim.duration=1:2:0", "--out", out}, "N = 0 must be an integer >= 1"},
      {{"sweep", kPaper, "--random", "initial.theta=beta(1,2)", "--out", out}, "unknown distribution 'beta'"},
      {{"sweep", kPaper, "--samples", "5", "--out", out}, "needs at least one --random"},
      {{"sweep", kPaper, "--shard", "3/2", "--out", out}, "--shard 3/2: expected K/N"},
      {{"sweep", kPaper, "--controllers", "aftsmc-do,mpc", "--out", out}, "--controllers mpc: must be one of"},
      {{"sweep", kPaper, "--metric", "speed", "--out", out}, "unknown metric 'speed'"},
      {{"sweep", kPaper, "--samples", "-1", "--out", out}, "--samples -1: must be an integer >= 1"},
      {{"sweep", kPaper, "--seed", "-1", "--out", out}, "--seed -1: must be an integer in [0, 18446744073709551615]"},
      {{"sweep", kPaper, "--grid", "initial.theta=0:1:100000000000", "--out", out},
       "N = 100000000000 is too large; at most 10000000 rollouts are allowed"},
      {{"sweep", kPaper, "--grid", "initial.theta=0:1:4000", "--grid", "initial.theta_dot=0:1:4000", "--out", out},
       "the sweep has 16000000 points per controller; at most 10000000 rollouts are allowed"},
      {{"sweep", kPaper, "--random", "disturbance.seed=uniform(0,10)", "--out", out},
       "disturbance.seed is an integer key: use --grid"},
      {{"sweep", kPaper, "--grid", "disturbance.seed=0:10:4", "--out", out},
       "disturbance.seed is an integer key, but point 2 is 3.33333333333333"},
      {{"merge", "/nonexistent/shard", "--out", out, "--metric", "nope"}, "unknown metric 'nope'"},
      {{"merge", "/nonexistent/shard", "--out", out}, "/nonexistent/shard/sweep.json: cannot open file"},
      {{"fixed-time", kPaper, "--box", "1", "--out", out}, "--box 1: expected THETA,THETA_DOT"},
      {{"fixed-time", kPaper, "--points", "1", "--out", out}, "--points 1: must be an integer >= 2"},
      {{"fixed-time", kPaper, "--points", "-1", "--out", out}, "--points -1: must be an integer >= 2"},
      {{"fixed-time", kPaper, "--points", "100000", "--out", out}, "must be at most 10000000 rollouts"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    std::printf("%s", r.err.c_str());
    EXPECT_EQ(r.exit_code, 2) << c.expected << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(SweepCli, AnOutThatIsAFileIsRefusedBeforeAnyWork) {
  const std::string dir = fresh_dir("out_file");
  fs::create_directories(dir);
  const std::string file = dir + "/not-a-folder";
  { std::ofstream(file) << "keep me\n"; }
  const std::string shard = dir + "/shard";
  const std::vector<std::vector<std::string>> commands = {
      {"sweep", kPaper, "--set", "sim.duration=1", "--out", file},
      {"merge", shard, "--out", file},
      {"fixed-time", kPaper, "--points", "2", "--out", file},
  };
  for (const auto& args : commands) {
    const auto r = run_cli(args);
    std::printf("%s", r.err.c_str());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, "error: --out " + file + ": exists and is not a directory\n");
    EXPECT_EQ(r.out, "");  // nothing ran
  }
  EXPECT_EQ(slurp(file), "keep me\n");
  fs::remove_all(dir);
}

// lab.toml holds truth.cart_static = 1.3 N, and a stiction below the sliding
// friction is refused (cart_static 0 or >= cart_coulomb): the points 1.5 and
// 2 N of this grid break that rule although each value is in its key's
// range. Every point is checked before the first rollout, so the sweep
// stops with one line naming the values and the key to set with them, and
// writes nothing (no rollouts.csv, no sweep.pending.json, no folder).
TEST(SweepCli, ARuleBetweenKeysIsCheckedAtEveryPointBeforeAnyRollout) {
  const std::string lab = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/lab.toml";
  const std::string out = fresh_dir("cross_key");
  const std::vector<std::vector<std::string>> sweeps = {
      {"sweep", lab, "--grid", "truth.cart_coulomb=1:2:3", "--out", out},
      {"sweep", lab, "--controllers", "lqr", "--random", "truth.cart_coulomb=uniform(0.5,2)", "--samples", "20",
       "--out", out},
  };
  const std::vector<std::string> expected = {
      "error: sweep point truth.cart_coulomb = 1.5 (rollout 1, aftsmc-do): truth.cart_static = 1.3 N must be 0 or "
      ">= truth.cart_coulomb = 1.5 N; truth.cart_static is not swept: set it with truth.cart_coulomb",
      "; truth.cart_static is not swept: set it with truth.cart_coulomb",
  };
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const auto r = run_cli(sweeps[i]);
    std::printf("%s", r.err.c_str());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(line_count(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(expected[i]), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");  // no rollout ran
    EXPECT_FALSE(fs::exists(out));
  }
  // Swept with it, the same points run.
  const auto r = run_cli({"sweep", lab, "--controllers", "lqr", "--set", "sim.duration=0.05", "--grid",
                          "truth.cart_coulomb=1:2:3", "--grid", "truth.cart_static=2:2:1", "--no-plots", "--out", out});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(line_count(slurp(out + "/sweep.csv")), 4);
}

// The paper reference drives the cart of the exact plant off a 2 m track at
// about 0.6 s: every rollout stops with status track_limit. Such rows must be
// counted, merge must read them back, and the shards must merge to the bytes
// of the whole sweep.
TEST(SweepCli, TrackLimitRowsAreCountedAndMergeByteIdentically) {
  const auto args = [](const std::string& out) {
    return std::vector<std::string>{"sweep", kPaper, "--set", "sim.duration=1", "--set", "track.half_length=2",
                                    "--plant", "exact", "--grid", "initial.theta=0.1:0.3:3", "--out", out,
                                    "--no-plots"};
  };
  const std::string whole = fresh_dir("track_whole");
  const auto r = run_cli(args(whole));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  EXPECT_NE(r.out.find("aftsmc-do  3 rollouts, 0 ok, 0 diverged, 3 track_limit, 0 invalid"), std::string::npos)
      << r.out;
  std::vector<std::string> merge = {"merge"};
  for (const char* k : {"1/2", "2/2"}) {
    const std::string dir = fresh_dir(std::string("track_shard") + k[0]);
    auto a = args(dir);
    a.insert(a.end(), {"--shard", k});
    const auto s = run_cli(a);
    ASSERT_EQ(s.exit_code, 0) << s.err;
    merge.push_back(dir);
  }
  const std::string merged = fresh_dir("track_merged");
  merge.insert(merge.end(), {"--out", merged, "--no-plots"});
  const auto m = run_cli(merge);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(slurp(merged + "/sweep.csv"), slurp(whole + "/sweep.csv"));
  EXPECT_EQ(slurp(merged + "/sweep.json"), slurp(whole + "/sweep.json"));

  const std::string csv = slurp(whole + "/sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7) << csv;
  const auto j = parse_json(slurp(whole + "/sweep.json"));
  for (const char* c : {"aftsmc-do", "afotvsmc"}) {
    const auto& s = j["controllers"][c];
    EXPECT_EQ(s["count"], 3);
    EXPECT_EQ(s["ok"], 0);
    EXPECT_EQ(s["diverged"], 0);
    EXPECT_EQ(s["track_limit"], 3);
    EXPECT_EQ(s["invalid"], 0);
    EXPECT_EQ(s["success_rate"], 0.0);
    // A run that stops never settles: its settling time is the duration.
    EXPECT_EQ(s["metrics"]["settling_time"]["n"], 3);
    EXPECT_EQ(s["metrics"]["settling_time"]["worst"], 1.0);
    EXPECT_EQ(s["metrics"]["settling_time"]["median"], 1.0);
  }
  // base_scenario records the plant that ran (--plant), not the file's.
  EXPECT_EQ(j["sweep"]["plant"], "exact");
  EXPECT_NE(j["sweep"]["base_scenario"].get<std::string>().find("plant = \"exact\""), std::string::npos);
  EXPECT_NE(j["definitions"]["status"].get<std::string>().find("track_limit"), std::string::npos);
}

TEST(SweepCli, FixedTimeWritesItsFiles) {
  const std::string out = fresh_dir("fixed_time");
  const auto r = run_cli({"fixed-time", kPaper, "--set", "reference.kind=constant", "--set", "reference.constant.value=0",
                          "--set", "sim.duration=2", "--box", "0.2,0.2", "--box", "0.6,1", "--points", "2",
                          "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  for (const char* f : {"fixed_time.csv", "fixed_time.json", "fixed_time.md"}) EXPECT_TRUE(fs::exists(out + "/" + f));
  const auto j = parse_json(slurp(out + "/fixed_time.json"));
  EXPECT_EQ(j["boxes"].size(), 2u);
  EXPECT_NEAR(j["bound"]["reach_standard"].get<double>(), 1.0 + 1.0 / 1.2, 1e-12);
}

}  // namespace
}  // namespace cartpole
