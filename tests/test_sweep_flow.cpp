// run_sweep_into (analysis/sweep_flow.h), the sweep from a plan to its
// folder: each rollout this process runs is validated once and compiled
// once, when it runs; rollouts of other shards, and on --resume those the
// journal holds, are neither; a resumed folder equals an uninterrupted one.
// Counted with a controller whose check and factory count their calls.
#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/analysis/sweep.h"
#include "cartpole/analysis/sweep_flow.h"
#include "cartpole/analysis/sweep_io.h"
#include "cartpole/analysis/sweep_journal.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/output_folder.h"
#include "counting_registry.h"
#include "fresh_dir.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;

// 4 rollouts of counted-lqr on the exact plant, 0.2 s each.
SweepPlan counted_sweep(const std::shared_ptr<testing::Counts>& counts) {
  const Scenario s = parse_scenario("[sim]\nduration = 0.2\nplant = \"exact\"\n[controller]\nname = \"counted-lqr\"\n",
                                    "counted.toml", testing::counting_registry(counts));
  SweepSpec spec;
  spec.grid = {parse_grid_axis("initial.theta=0.1:0.4:4")};
  return make_sweep_plan(s, "counted.toml", {}, "counted-lqr", "exact", spec);
}

SweepRunOptions into(const std::string& out) {
  SweepRunOptions o;
  o.out = out;
  o.jobs = 2;
  o.plots = false;
  return o;
}

TEST(SweepFlow, EachRolloutThisProcessRunsIsValidatedAndCompiledOnceWhenItRuns) {
  const auto counts = std::make_shared<testing::Counts>();
  const SweepPlan plan = counted_sweep(counts);
  EXPECT_EQ(counts->checks, 1);  // the base scenario; no rollout is checked before it is to run
  EXPECT_EQ(counts->builds, 0);

  // A shard runs its 2 rollouts: each checked once before the first runs, built once.
  SweepRunOptions half = into(testing::fresh_dir("flow_shard"));
  half.shard = Shard{1, 2};
  const SweepRunResult shard = run_sweep_into(plan, half, nullptr);
  ASSERT_EQ(shard.end, SweepEnd::kFinished);
  EXPECT_EQ(shard.table.rows.size(), 2u);
  EXPECT_EQ(counts->checks, 1 + 2);
  EXPECT_EQ(counts->builds, 2);

  const std::string whole = testing::fresh_dir("flow_whole");
  const SweepRunResult all = run_sweep_into(plan, into(whole), nullptr);
  ASSERT_EQ(all.end, SweepEnd::kFinished);
  for (const SweepRow& row : all.table.rows) EXPECT_EQ(row.status, "ok") << row.reason;
  EXPECT_EQ(counts->checks, 3 + 4);
  EXPECT_EQ(counts->builds, 2 + 4);

  // An interrupted sweep that finished rollouts 1 and 3: --resume checks and runs 0 and 2 only,
  // and the folder ends as the uninterrupted one, file for file and byte for byte.
  const std::string resumed = testing::fresh_dir("flow_resumed");
  const std::string pending = pending_sweep_folder(resumed);
  fs::remove_all(pending);
  fs::create_directories(pending);
  write_output_marker(pending, "sweep");
  write_sweep_pending(pending, describe_sweep(plan), std::nullopt);
  {
    SweepJournal journal(pending, all.table.columns());
    journal.append(all.table.rows[1]);
    journal.append(all.table.rows[3]);
  }
  SweepRunOptions resume = into(resumed);
  resume.resume = true;
  const SweepRunResult again = run_sweep_into(plan, resume, nullptr);
  ASSERT_EQ(again.end, SweepEnd::kFinished);
  EXPECT_EQ(again.done_before, 2u);
  EXPECT_EQ(again.ran, 2u);
  EXPECT_EQ(counts->checks, 7 + 2);
  EXPECT_EQ(counts->builds, 6 + 2);
  std::vector<std::string> names_whole, names_resumed;
  for (const auto& e : fs::directory_iterator(whole)) names_whole.push_back(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(resumed)) names_resumed.push_back(e.path().filename().string());
  std::sort(names_whole.begin(), names_whole.end());
  std::sort(names_resumed.begin(), names_resumed.end());
  EXPECT_EQ(names_resumed, names_whole);
  EXPECT_FALSE(fs::exists(pending));
  for (const std::string& name : names_whole) {
    EXPECT_EQ(read_file(resumed + "/" + name), read_file(whole + "/" + name)) << name;
  }

  // Interrupted by a build that journalled in the folder itself: resumed the same way.
  const std::string in_place = testing::fresh_dir("flow_in_place");
  fs::create_directories(in_place + "/plots");
  write_output_marker(in_place, "sweep");
  write_sweep_pending(in_place, describe_sweep(plan), std::nullopt);
  {
    SweepJournal journal(in_place, all.table.columns());
    journal.append(all.table.rows[0]);
  }
  resume.out = in_place;
  const SweepRunResult older = run_sweep_into(plan, resume, nullptr);
  ASSERT_EQ(older.end, SweepEnd::kFinished);
  EXPECT_EQ(older.done_before, 1u);
  EXPECT_EQ(older.ran, 3u);
  for (const std::string& name : names_whole) {
    EXPECT_EQ(read_file(in_place + "/" + name), read_file(whole + "/" + name)) << name;
  }
  EXPECT_FALSE(fs::exists(in_place + "/plots"));
  EXPECT_FALSE(fs::exists(pending_sweep_folder(in_place)));
}

}  // namespace
}  // namespace cartpole::analysis
