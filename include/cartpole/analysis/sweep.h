#pragma once
// A sweep: one scenario, run for each controller on one plant at every point
// of a SweepSpec. Rollout i is a pure function of (plan, i):
//   controller c = i / points, point p = i % points (sweep_spec.h),
//   scenario = base, controller and plant set, then each parameter applied
//   with apply_override.
// so results do not depend on the number of threads or on sharding.

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "cartpole/analysis/progress.h"
#include "cartpole/analysis/sweep_description.h"
#include "cartpole/analysis/sweep_row.h"
#include "cartpole/analysis/sweep_spec.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole::analysis {

struct SweepPlan {
  std::string scenario_path;           // as given on the command line
  std::vector<std::string> overrides;  // --set KEY=VALUE, applied to the file first
  RunPlan base;                        // the file with the overrides and the plant applied, compiled
  std::vector<std::string> controllers;  // registered names
  std::string plant;                     // registered name
  SweepSpec spec;

  [[nodiscard]] std::size_t rollouts() const { return controllers.size() * spec.points(); }
};

// "aftsmc-do,afotvsmc" -> the controllers, each once. Throws InputError.
[[nodiscard]] std::vector<std::string> parse_controller_list(const Registry& registry,
                                                           const std::string& text);

// Loads and checks everything that needs no rollout's scenario: the
// scenario file, the overrides, controller and plant names (comma-separated
// list / one name), the spec against the base scenario, at most
// kMaxRollouts rollouts. Throws InputError.
[[nodiscard]] SweepPlan make_sweep_plan(const std::string& scenario_path,
                                        const std::vector<std::string>& overrides,
                                        const std::string& controllers, const std::string& plant,
                                        SweepSpec spec);
// The same for `base`, a scenario already read from `scenario_path` with
// `overrides` applied, whose registry names the controllers (one with
// entries of its own: a test's, or Python controllers, app/outside_controllers.h).
[[nodiscard]] SweepPlan make_sweep_plan(Scenario base, const std::string& scenario_path,
                                        const std::vector<std::string>& overrides, const std::string& controllers,
                                        const std::string& plant, SweepSpec spec);

// The "sweep" object of sweep.json (sweep_description.h): everything needed to repeat the sweep
// (scenario path, overrides, plant, controllers, parameter keys, spec,
// point and rollout counts, the resolved base scenario as TOML).
[[nodiscard]] SweepDescription describe_sweep(const SweepPlan& plan);

// The rollouts `indices` through compile's checks (app/run_plan.h
// check_variant), before the first of them runs, keeping nothing: values
// each in their key's range that together break a rule between keys
// (truth.cart_static >= truth.cart_coulomb, sim.duration a multiple of
// sim.control_period, a controller's own check) refuse the sweep, naming the
// point's values and the rule's keys that are not swept. A value outside its
// own key's range (a normal draw's tail) stays that rollout's "invalid" row.
// Throws InputError.
void check_rollouts(const SweepPlan& plan, const std::vector<std::size_t>& indices);

// Rollout `index` < plan.rollouts(), which check_rollouts has accepted:
// compiled here, once, without validating it again. A value outside its key's range (a
// normal draw's tail) gives an "invalid" row; errors of the set-up itself (e.g. a plant this build lacks)
// are thrown. With `stop` set during the rollout the row's status is
// "interrupted" (not a result: it is not written).
[[nodiscard]] SweepRow run_sweep_rollout(const SweepPlan& plan, std::size_t index,
                                         const std::atomic<bool>* stop = nullptr);

// The rollouts of `shard`, checked (check_rollouts), then run in index
// order on `jobs` threads.
[[nodiscard]] std::vector<SweepRow> run_sweep(const SweepPlan& plan, const Shard& shard, unsigned jobs,
                                              ProgressLine& progress);
// Indices of the rollouts that `shard` runs.
[[nodiscard]] std::vector<std::size_t> shard_indices(std::size_t rollouts, const Shard& shard);

}  // namespace cartpole::analysis
