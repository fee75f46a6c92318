#include "cartpole/analysis/sweep.h"

#include <algorithm>
#include <cctype>

#include "cartpole/analysis/parallel.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole::analysis {

namespace {

// Makes `scenario` (a copy of plan.base.scenario) rollout `index`'s: its controller,
// the plant, and `values` for the sweep's keys in order. apply_parameter
// throws InputError for a value outside its own key's range.
void set_up_rollout(Scenario& scenario, const SweepPlan& plan, std::size_t index, const std::vector<double>& values) {
  scenario.select_controller(plan.controllers.at(index / plan.spec.points()));
  scenario.select_plant(plan.plant);
  const std::vector<std::string> keys = plan.spec.keys();
  for (std::size_t k = 0; k < keys.size(); ++k) apply_parameter(scenario, keys[k], values[k]);
}

// The schema keys that `message` names (whole words), in schema order.
std::vector<std::string> keys_named_in(const std::string& message, const Scenario& scenario) {
  const auto key_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-'; };
  std::vector<std::string> named;
  for (const std::string& key : schema_keys(scenario)) {
    for (std::size_t at = message.find(key); at != std::string::npos; at = message.find(key, at + 1)) {
      const std::size_t end = at + key.size();
      if ((at == 0 || !key_char(message[at - 1])) && (end == message.size() || !key_char(message[end]))) {
        named.push_back(key);
        break;
      }
    }
  }
  return named;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

}  // namespace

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
  Scenario base = load_builtin_scenario(scenario_path);
  for (const std::string& o : overrides) apply_override(base, o);
  return make_sweep_plan(std::move(base), scenario_path, overrides, controllers, plant, std::move(spec));
}

SweepPlan make_sweep_plan(Scenario base, const std::string& scenario_path, const std::vector<std::string>& overrides,
                          const std::string& controllers, const std::string& plant, SweepSpec spec) {
  SweepPlan plan;
  plan.scenario_path = scenario_path;
  plan.overrides = overrides;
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

SweepDescription describe_sweep(const SweepPlan& plan) {
  return {plan.scenario_path, plan.overrides, plan.plant,       plan.controllers,   plan.spec.keys(),
          metric_names(),     plan.spec,      plan.spec.points(), plan.rollouts(), plan.base.toml};
}

void check_rollouts(const SweepPlan& plan, const std::vector<std::size_t>& indices) {
  const std::vector<std::string> keys = plan.spec.keys();
  const std::size_t points = plan.spec.points();
  for (const std::size_t i : indices) {
    const std::vector<double> values = plan.spec.point(i % points);
    Scenario scenario = plan.base.scenario;
    try {
      set_up_rollout(scenario, plan, i, values);
    } catch (const InputError&) {
      continue;
    }
    std::vector<std::string> point;
    for (std::size_t k = 0; k < keys.size(); ++k) point.push_back(keys[k] + " = " + format_number(values[k]));
    const std::string where = "sweep point " + join(point) + " (rollout " + std::to_string(i) + ", " +
                              plan.controllers.at(i / points) + ")";
    try {
      check_variant(plan.base, scenario, where);
    } catch (const InputError& e) {
      std::string what = e.what();
      if (what.rfind(where, 0) != 0) what = where + ": " + what;
      std::vector<std::string> swept, fixed;
      for (const std::string& key : keys_named_in(e.what(), scenario)) {
        (std::find(keys.begin(), keys.end(), key) != keys.end() ? swept : fixed).push_back(key);
      }
      if (!fixed.empty()) {
        what += "; " + join(fixed) + (fixed.size() == 1 ? " is" : " are") + " not swept: set " +
                (fixed.size() == 1 ? "it" : "them") + " with " + (swept.empty() ? "the swept keys" : join(swept)) +
                " (--set KEY=VALUE that suits every point, or sweep " + (fixed.size() == 1 ? "it" : "them") + " too)";
      }
      throw InputError(what);
    }
  }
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
  RunPlan rollout;
  try {
    // check_rollouts has checked the rules between keys: compiled once, here.
    set_up_rollout(scenario, plan, index, row.parameters);
    rollout = compile_checked(plan.base, scenario);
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
  check_rollouts(plan, indices);
  std::vector<SweepRow> rows(indices.size());
  run_parallel(
      indices.size(), jobs, [&](std::size_t slot) { rows[slot] = run_sweep_rollout(plan, indices[slot]); },
      progress);
  return rows;
}

}  // namespace cartpole::analysis
