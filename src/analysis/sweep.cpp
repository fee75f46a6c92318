#include "cartpole/analysis/sweep.h"

#include "cartpole/analysis/parallel.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/errors.h"
#include "cartpole/sim/metric_table.h"
#include <nlohmann/json.hpp>

namespace cartpole::analysis {

std::vector<std::string> parse_controller_list(const Registry& registry, const std::string& text) {
  std::vector<std::string> kinds;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    if (name.empty()) throw InputError("--controllers " + text + ": expected NAME[,NAME...], e.g. aftsmc-do,afotvsmc");
    const std::string& kind = registry.controllers.at(name, "--controllers").name;
    for (const std::string& k : kinds) {
      if (k == kind) throw InputError("--controllers " + text + ": " + name + " is listed twice");
    }
    kinds.push_back(kind);
    start = comma + 1;
  }
  return kinds;
}

SweepPlan make_sweep_plan(const std::string& scenario_path, const std::vector<std::string>& overrides,
                          const std::string& controllers, const std::string& plant, SweepSpec spec) {
  SweepPlan plan;
  plan.scenario_path = scenario_path;
  plan.overrides = overrides;
  Scenario base = load_builtin_scenario(scenario_path);
  for (const std::string& o : overrides) apply_override(base, o);
  // The plant every rollout runs on, so that base_scenario in sweep.json says so.
  if (!plant.empty()) base.select_plant(plant);
  // Once here rather than in every rollout (the URDF parse is serialised).
  plan.base = compile(base, scenario_path);
  plan.plant = plan.base.scenario.plant.name;
  plan.controllers = parse_controller_list(*plan.base.scenario.registry, controllers);
  validate_sweep_spec(spec, plan.base.scenario);
  std::size_t rollouts = 0;
  if (__builtin_mul_overflow(plan.controllers.size(), spec.points(), &rollouts) || rollouts > kMaxRollouts) {
    throw InputError("the sweep has " + std::to_string(plan.controllers.size()) + " controllers x " +
                     std::to_string(spec.points()) + " points; at most " + std::to_string(kMaxRollouts) +
                     " rollouts are allowed");
  }
  plan.spec = std::move(spec);
  return plan;
}

nlohmann::ordered_json describe_sweep(const SweepPlan& plan) {
  nlohmann::ordered_json j;
  j["scenario"] = plan.scenario_path;
  j["overrides"] = plan.overrides;
  j["plant"] = plan.plant;
  j["controllers"] = plan.controllers;
  j["parameters"] = plan.spec.keys();
  j["metrics"] = metric_names();
  j["spec"] = to_json(plan.spec);
  j["points_per_controller"] = plan.spec.points();
  j["rollouts"] = plan.rollouts();
  j["base_scenario"] = plan.base.toml;
  return j;
}

SweepRow run_sweep_rollout(const SweepPlan& plan, std::size_t index, const std::atomic<bool>* stop) {
  const std::size_t points = plan.spec.points();
  SweepRow row;
  row.index = index;
  const std::string& controller = plan.controllers.at(index / points);
  row.controller = controller;
  row.parameters = plan.spec.point(index % points);
  row.metrics.assign(metric_table().size(), std::nullopt);

  Scenario scenario = plan.base.scenario;
  scenario.select_controller(controller);
  scenario.select_plant(plan.plant);
  const std::vector<std::string> keys = plan.spec.keys();
  RunPlan rollout;
  try {
    for (std::size_t k = 0; k < keys.size(); ++k) apply_parameter(scenario, keys[k], row.parameters[k]);
    rollout = compile(plan.base, scenario, "rollout " + std::to_string(index));
  } catch (const InputError& e) {
    row.status = std::string(kInvalidStatus);
    row.duration = scenario.sim.duration;
    row.reason = e.what();
    return row;
  }
  DiscardRows discard;  // a sweep keeps metrics only: its memory does not grow with the duration
  const RunOutcome outcome = run_plan(rollout, stop, &discard);
  row.status = std::string(to_string(outcome.result.status));
  row.metrics = metric_values(outcome.metrics);
  row.stopped_at = outcome.result.stopped_at;
  row.duration = outcome.scenario.sim.duration;
  row.reason = outcome.result.reason;
  return row;
}

std::vector<std::size_t> shard_indices(std::size_t rollouts, const Shard& shard) {
  std::vector<std::size_t> indices;
  for (std::size_t i = shard.k - 1; i < rollouts; i += shard.n) indices.push_back(i);
  return indices;
}

std::vector<SweepRow> run_sweep(const SweepPlan& plan, const Shard& shard, unsigned jobs, ProgressLine& progress) {
  const std::vector<std::size_t> indices = shard_indices(plan.rollouts(), shard);
  std::vector<SweepRow> rows(indices.size());
  run_parallel(
      indices.size(), jobs, [&](std::size_t slot) { rows[slot] = run_sweep_rollout(plan, indices[slot]); },
      progress);
  return rows;
}

}  // namespace cartpole::analysis
