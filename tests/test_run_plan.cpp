// compile() is the one step that validates a scenario and resolves its
// truth: a run of the compiled plan, streamed or in memory, does neither
// again, and a variant of a plan reuses the plan's truth. Counted with a
// controller defined here whose cross-key check counts its calls.
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/replay.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/hash.h"
#include "cartpole/base/run_folder.h"
#include "counting_registry.h"
#include "fresh_dir.h"

namespace cartpole {
namespace {

Scenario counted_scenario(const std::shared_ptr<testing::Counts>& counts) {
  return parse_scenario("[sim]\nduration = 0.2\nplant = \"exact\"\n[controller]\nname = \"counted-lqr\"\n",
                        "counted.toml", testing::counting_registry(counts));
}

TEST(RunPlan, ValidationRunsOncePerRunInCompileOnly) {
  const auto counts = std::make_shared<testing::Counts>();
  const int& checks = counts->checks;
  const Scenario s = counted_scenario(counts);
  EXPECT_EQ(checks, 0);  // reading the file checks keys and ranges, not the cross-key rules
  const RunPlan plan = compile(s, "counted.toml");
  EXPECT_EQ(checks, 1);
  const RunOutcome in_memory = run_plan(plan);
  ASSERT_EQ(in_memory.result.status, RolloutStatus::kOk) << in_memory.result.reason;
  const std::string dir = ::cartpole::testing::fresh_dir("run_plan_streamed");
  std::filesystem::create_directories(dir);
  const RunOutcome streamed = run_plan_into(plan, dir);
  EXPECT_EQ(checks, 1);  // neither run validated again
  EXPECT_EQ(metrics_json(streamed), metrics_json(in_memory));
  // A variant is validated once more, as itself.
  Scenario longer = plan.scenario;
  longer.sim.duration = 0.4;
  (void)compile(plan, longer, "longer");
  EXPECT_EQ(checks, 2);
}

TEST(RunPlan, TheUrdfIsReadByCompileAndNeverByARun) {
  const std::string dir = ::cartpole::testing::fresh_dir("run_plan_urdf");
  std::filesystem::create_directories(dir);
  const std::string urdf = dir + "/cartpole.urdf";
  std::filesystem::copy_file(std::string(CARTPOLE_ASSET_DIR) + "/cartpole.urdf", urdf);
  Scenario s = default_scenario();
  s.sim.duration = 0.2;
  s.select_plant("exact");
  s.truth.urdf = urdf;
  const RunPlan plan = compile(s, "s");
  std::filesystem::remove(urdf);
  // Runs of the plan and of its variants need no file: the truth is the plan's.
  EXPECT_EQ(run_plan(plan).result.status, RolloutStatus::kOk);
  EXPECT_EQ(run_plan(plan).result.status, RolloutStatus::kOk);
  Scenario other = plan.scenario;
  other.select_controller("lqr");
  EXPECT_EQ(run_plan(compile(plan, other, "other")).result.status, RolloutStatus::kOk);
  // Compiling the scenario afresh reads the file, which is gone.
  try {
    (void)compile(s, "s");
    ADD_FAILURE() << "compile read no URDF";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(urdf), std::string::npos) << e.what();
  }
}

TEST(RunPlan, HoldsTheTomlItsHashAndTheBumpersOfTheTrack) {
  Scenario s = default_scenario();
  apply_override(s, "track.half_length=0.8");
  apply_override(s, "track.end_stop=bumper");
  apply_override(s, "track.restitution=0.3");
  const RunPlan plan = compile(s, "s");
  EXPECT_EQ(plan.toml, to_toml(plan.scenario));
  EXPECT_EQ(plan.hash, fnv1a64_tag(plan.toml));
  EXPECT_EQ(plan.plant_truth.engine.end_stop_half_length, 0.8);
  EXPECT_EQ(plan.plant_truth.engine.restitution, 0.3);
  EXPECT_EQ(plan.scenario.truth.engine.end_stop_half_length, 0.0);  // the scenario's truth has no track
  EXPECT_FALSE(std::isnan(plan.scenario.truth.params.pole_mass));   // resolved from the URDF
  EXPECT_EQ(plan.controller, &plan.scenario.controller_entry());
  EXPECT_EQ(run_plan(plan).provenance.scenario_hash, plan.hash);
  EXPECT_EQ(summary_json(run_plan(plan))["provenance"]["scenario_hash"], plan.hash);
}

// The writers and replay share one list of files: replay compares every one.
TEST(RunFolder, ReplayComparesEveryFileTheFolderListHas) {
  Scenario s = default_scenario();
  s.sim.duration = 0.2;
  s.select_plant("exact");
  const std::string dir = ::cartpole::testing::fresh_dir("run_folder_replay");
  write_run(dir, run_plan(compile(s, "s")));
  std::vector<std::string> listed;
  for (const RunFileInfo& f : run_files()) {
    listed.emplace_back(f.name);
    EXPECT_TRUE(std::filesystem::is_regular_file(run_file_path(dir, f.id))) << f.name;
  }
  const ReplayResult same = replay_run(dir);
  EXPECT_TRUE(same.identical);
  EXPECT_EQ(same.compared, listed);
  // The last file listed, changed: replay finds it.
  const RunFile last = run_files().back().id;
  write_file_atomically(run_file_path(dir, last), read_file(run_file_path(dir, last)) + " ");
  const ReplayResult changed = replay_run(dir);
  EXPECT_FALSE(changed.identical);
  EXPECT_EQ(changed.first.file, run_file_name(last));
}

}  // namespace
}  // namespace cartpole
