// assets/scenarios/lab.toml: the balance task on a rig with dry friction,
// stiction, a tip mass, saturation, lag and an encoder. Every registered
// controller runs on it without crashing; each feedback controller still
// balances the pole (settles inside the 0.02 rad band within 3 s); the
// three without feedback (open-loop, passive, replay) only have to run.
#include <string>

#include <gtest/gtest.h>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_scenario.h"

namespace cartpole {
namespace {

const std::string kLab = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/lab.toml";

TEST(LabScenario, EveryControllerRunsAndTheFeedbackOnesBalance) {
  const Scenario lab = load_builtin_scenario(kLab);
  EXPECT_EQ(lab.plant.name, "bullet");
  EXPECT_GT(lab.truth.engine.cart_static, lab.truth.engine.cart_coulomb);
  for (const ControllerEntry& entry : builtin_registry()->controllers.entries()) {
    Scenario s = lab;
    s.select_controller(entry.name);
    s.sim.duration = 4.0;
    const RunOutcome run = run_scenario(s);
    // Without feedback the pole falls and stays down: the run lasts its duration, status fell.
    if (entry.name == "open-loop" || entry.name == "passive" || entry.name == "replay") {
      EXPECT_EQ(run.result.status, RolloutStatus::kFell) << entry.name << ": " << run.result.reason;
      continue;
    }
    EXPECT_EQ(run.result.status, RolloutStatus::kOk) << entry.name << ": " << run.result.reason;
    ASSERT_TRUE(run.metrics.settling_time.has_value()) << entry.name;
    EXPECT_LT(*run.metrics.settling_time, 3.0) << entry.name;
  }
}

}  // namespace
}  // namespace cartpole
