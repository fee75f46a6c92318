// Sweeps end to end in the library: results independent of sharding
// (bytes; of the number of threads: test_threads.cpp), rows that survive a CSV round trip, the
// statistics of sweep.json against hand-computed values.
#include <nlohmann/json.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/analysis/sweep.h"
#include "cartpole/analysis/sweep_io.h"
#include "cartpole/analysis/sweep_summary.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/sim/metric_table.h"
#include "small_sweep.h"
#include "fresh_dir.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;

const std::string kPaper = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml";

std::string fresh_dir(const std::string& name) {
  const fs::path dir = ::cartpole::testing::fresh_dir("sweep_" + name);
  return dir.string();
}

SweepPlan small_plan() { return small_sweep_plan("1"); }

SweepTable table_of(const SweepPlan& plan, const std::vector<SweepRow>& rows, std::optional<Shard> shard = {}) {
  SweepTable t;
  t.sweep = describe_sweep(plan);
  t.rows = rows;
  t.shard = shard;
  return t;
}

TEST(Sweep, MergedShardsGiveTheBytesOfTheWholeSweep) {
  const SweepPlan plan = small_plan();
  ProgressLine quiet("test", plan.rollouts(), false);
  const std::string whole = fresh_dir("whole");
  write_sweep_outputs(whole, table_of(plan, run_sweep(plan, Shard{}, 2, quiet)));
  std::vector<std::string> parts;
  for (std::size_t k = 1; k <= 3; ++k) {
    const Shard shard{k, 3};
    parts.push_back(fresh_dir("part" + std::to_string(k)));
    const std::vector<SweepRow> rows = run_sweep(plan, shard, 2, quiet);
    for (const SweepRow& r : rows) EXPECT_TRUE(shard.contains(r.index));
    write_sweep_outputs(parts.back(), table_of(plan, rows, shard));
  }
  const std::string merged = fresh_dir("merged");
  // Folder order does not matter.
  write_sweep_outputs(merged, merge_sweep_dirs({parts[2], parts[0], parts[1]}));
  EXPECT_EQ(read_file(merged + "/sweep.csv"), read_file(whole + "/sweep.csv"));
  EXPECT_EQ(read_file(merged + "/sweep.json"), read_file(whole + "/sweep.json"));
  std::printf("merged 3 shards: sweep.csv %zu bytes, sweep.json %zu bytes, identical to the unsharded sweep\n",
              read_file(merged + "/sweep.csv").size(), read_file(merged + "/sweep.json").size());

  // A missing shard, a repeated one, and a shard of another sweep are refused.
  try {
    (void)merge_sweep_dirs({parts[0], parts[1]});
    ADD_FAILURE() << "missing shard accepted";
  } catch (const InputError& e) {
    std::printf("%s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("merge: shard 3/3 is missing (rerun it with --shard 3/3): 5 of 16 rollouts are missing (2, 5,"),
              std::string::npos) << e.what();
  }
  try {
    (void)merge_sweep_dirs({parts[1]});
    ADD_FAILURE() << "missing shards accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("merge: shards 1/3, 3/3 are missing: 11 of 16 rollouts"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)merge_sweep_dirs({parts[0], parts[0], parts[1], parts[2]}), InputError);
  SweepSpec other_spec = plan.spec;
  other_spec.seed = 8;
  const SweepPlan other = make_sweep_plan(kPaper, {"sim.duration=1"}, "aftsmc-do,afotvsmc", "paper", other_spec);
  const std::string foreign = fresh_dir("foreign");
  write_sweep_outputs(foreign, table_of(other, run_sweep(other, Shard{3, 3}, 2, quiet), Shard{3, 3}));
  try {
    (void)merge_sweep_dirs({parts[0], parts[1], foreign});
    ADD_FAILURE() << "foreign shard accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is from a different sweep"), std::string::npos) << e.what();
  }
}

TEST(Sweep, RowsRoundTripThroughSweepCsv) {
  const SweepPlan plan = small_plan();
  ProgressLine quiet("test", plan.rollouts(), false);
  const SweepTable table = table_of(plan, run_sweep(plan, Shard{}, 2, quiet));
  const std::string dir = fresh_dir("roundtrip");
  write_sweep_outputs(dir, table);
  const SweepTable back = read_sweep_dir(dir);
  ASSERT_EQ(back.rows.size(), table.rows.size());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    EXPECT_EQ(back.rows[i].parameters, table.rows[i].parameters);
    EXPECT_EQ(back.rows[i].metrics, table.rows[i].metrics);
    EXPECT_EQ(back.rows[i].status, table.rows[i].status);
  }
  // Parameter columns hold the values each rollout used.
  EXPECT_EQ(table.rows[0].controller, "aftsmc-do");
  EXPECT_EQ(table.rows[8].controller, "afotvsmc");
  EXPECT_EQ(table.rows[0].parameters[0], 2.0);
  EXPECT_EQ(table.rows[7].parameters[0], 6.0);
  EXPECT_EQ(table.rows[0].parameters[1], -0.5);
  EXPECT_EQ(table.rows[2].parameters[1], 0.5);
  EXPECT_EQ(table.rows[0].parameters[2], table.rows[8].parameters[2]);  // common random numbers
}

TEST(Sweep, InvalidValuesGiveInvalidRowsNotAFailedSweep) {
  SweepSpec spec;
  spec.random = {parse_random_param("controller.aftsmc-do.gamma1=normal(0.9,0.2)")};
  spec.samples = 12;
  const SweepPlan plan = make_sweep_plan(kPaper, {"sim.duration=0.5"}, "aftsmc-do", "paper", spec);
  ProgressLine quiet("test", plan.rollouts(), false);
  const std::vector<SweepRow> rows = run_sweep(plan, Shard{}, 2, quiet);
  std::size_t invalid = 0;
  for (const SweepRow& r : rows) {
    const double g = r.parameters[0];
    EXPECT_EQ(r.status == "invalid", !(g > 0.0 && g < 1.0)) << g;
    if (r.status == "invalid") {
      ++invalid;
      EXPECT_NE(r.reason.find("must be a finite number in (0, 1)"), std::string::npos) << r.reason;
    }
  }
  std::printf("gamma1 ~ N(0.9, 0.2): %zu of 12 samples invalid\n", invalid);
  EXPECT_GT(invalid, 0u);
  // A reason with commas and quotes survives the CSV.
  const std::string line = sweep_csv_line(rows[0]);
  SweepColumns columns{plan.spec.keys(), metric_names()};
  EXPECT_EQ(parse_sweep_csv_line(line, columns, "test").reason, rows[0].reason);
}

// A sweep row's metrics are summary.json's, key for key and value for value,
// both read from the metric table.
TEST(SweepRow, MetricsAreTheSummaryMetricsInTheirOrder) {
  Metrics m;
  m.iae = 0.25;
  m.settling_time = 1.5;
  m.max_abs_u = 12.0;  // tail metrics stay NaN: the run stopped before the tail
  RunOutcome run;
  run.scenario = default_scenario();
  run.metrics = m;
  const nlohmann::ordered_json summary = summary_json(run);
  std::vector<std::string> keys;
  for (const auto& [key, value] : summary.at("metrics").items()) keys.push_back(key);
  std::vector<std::string> expected = metric_names();
  expected.insert(expected.end(), {"settle_band", "horizon"});
  EXPECT_EQ(keys, expected);
  const MetricValues values = metric_values(m);
  ASSERT_EQ(values.size(), metric_names().size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto& json = summary["metrics"][metric_names()[i]];
    EXPECT_EQ(values[i].has_value(), !json.is_null()) << metric_names()[i];
    if (values[i]) {
      EXPECT_EQ(*values[i], json.get<double>()) << metric_names()[i];
    }
  }
  EXPECT_EQ(values[metric_index(metric_names(), metric_key(MetricId::kSettlingTime))], 1.5);
  EXPECT_FALSE(values[metric_index(metric_names(), metric_key(MetricId::kRmsE1Tail))].has_value());
}

// Rows with hand-made settling times, to check sweep.json's statistics.
SweepRow row(std::size_t index, const std::string& status, std::optional<double> settling, double iae) {
  const std::vector<std::string> names = metric_names();
  SweepRow r;
  r.index = index;
  r.controller = "aftsmc-do";
  r.status = status;
  r.duration = 10.0;
  r.metrics.assign(names.size(), std::nullopt);
  r.metrics[metric_index(names, "settling_time")] = settling;
  r.metrics[metric_index(names, "iae")] = iae;
  return r;
}

TEST(SweepSummary, StatisticsMatchHandComputedValues) {
  // ok runs settle at 1..8 s; one ok run never settles and one diverges: both
  // count as the 10 s duration for the settling time; IAE only over ok rows.
  std::vector<SweepRow> rows;
  for (int i = 1; i <= 8; ++i) rows.push_back(row(i - 1, "ok", i, 0.1 * i));
  rows.push_back(row(8, "ok", std::nullopt, 5.0));
  rows.push_back(row(9, "diverged", 0.5, 99.0));
  rows.push_back(row(10, "invalid", std::nullopt, 0.0));
  const nlohmann::ordered_json s = summarize_controller(rows, metric_names(), "aftsmc-do");
  std::printf("%s\n", s.dump(1).c_str());
  EXPECT_EQ(s["count"], 11);
  EXPECT_EQ(s["ok"], 9);
  EXPECT_EQ(s["diverged"], 1);
  EXPECT_EQ(s["invalid"], 1);
  EXPECT_EQ(s["never_settled"], 1);
  EXPECT_DOUBLE_EQ(s["success_rate"].get<double>(), 9.0 / 11.0);
  // Settling sample {1..8, 10, 10}: median (5 + 6)/2 = 5.5; p95: h = 9 * 0.95 =
  // 8.55 -> 10; worst 10; CVaR_0.9 of 10 values = the worst one = 10.
  const auto& st = s["metrics"]["settling_time"];
  EXPECT_EQ(st["n"], 10);
  EXPECT_DOUBLE_EQ(st["median"].get<double>(), 5.5);
  EXPECT_DOUBLE_EQ(st["p95"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(st["worst"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(s["settling_time_cvar_0.9"].get<double>(), 10.0);
  // IAE over the 9 ok rows {0.1..0.8, 5}: median 0.5, p95 h = 7.6 -> 0.8 + 0.6 (5 - 0.8) = 3.32.
  const auto& iae = s["metrics"]["iae"];
  EXPECT_EQ(iae["n"], 9);
  EXPECT_NEAR(iae["median"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(iae["p95"].get<double>(), 3.32, 1e-12);
  EXPECT_DOUBLE_EQ(iae["worst"].get<double>(), 5.0);
  // A metric nobody has: nulls.
  EXPECT_TRUE(s["metrics"]["delta_rms_error"]["median"].is_null());
}

TEST(SweepSummary, TheWorstOfAHigherIsBetterMetricIsItsMinimum) {
  const std::vector<std::string> names = metric_names();
  std::vector<SweepRow> rows;
  for (int i = 1; i <= 3; ++i) {
    rows.push_back(row(i - 1, "ok", 1.0, 1.0));
    rows.back().metrics[metric_index(names, "upright_fraction")] = 0.25 * i;  // 0.25, 0.5, 0.75
    rows.back().metrics[metric_index(names, "max_abs_x")] = 0.25 * i;
  }
  const nlohmann::ordered_json s = summarize_controller(rows, names, "aftsmc-do");
  EXPECT_DOUBLE_EQ(s["metrics"]["upright_fraction"]["worst"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(s["metrics"]["max_abs_x"]["worst"].get<double>(), 0.75);
}

TEST(SweepSummary, CvarOfTwentyRunsIsTheMeanOfTheWorstTwo) {
  std::vector<SweepRow> rows;
  for (int i = 1; i <= 20; ++i) rows.push_back(row(i - 1, "ok", 0.1 * i, 1.0));
  const nlohmann::ordered_json s = summarize_controller(rows, metric_names(), "aftsmc-do");
  EXPECT_NEAR(s["settling_time_cvar_0.9"].get<double>(), (1.9 + 2.0) / 2, 1e-12);
}

}  // namespace
}  // namespace cartpole::analysis
