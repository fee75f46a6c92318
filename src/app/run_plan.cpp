#include "cartpole/app/run_plan.h"

#include "cartpole/app/plants.h"
#include "cartpole/base/hash.h"

namespace cartpole {

namespace {

RolloutConfig make_rollout_config(const Scenario& s) {
  RolloutConfig c;
  c.duration = s.sim.duration;
  c.dt = s.sim.dt;
  c.control_period = s.sim.control_period;
  c.max_abs_u = s.sim.max_abs_u;
  c.initial = s.initial;
  c.channel = s.disturbance_channel;
  c.actuator = s.actuator;
  c.sensor = s.sensor;
  c.track_half_length = s.track.half_length;
  c.nominal = NominalModel(s.nominal.kind, s.nominal.params);
  c.settle_band = s.metrics.settle_band;
  c.task = s.task;
  c.constraints = s.constraints;
  return c;
}

// The plant's truth: the scenario's, with the track's bumpers when it has them.
TruthSpec make_plant_truth(const Scenario& s) {
  TruthSpec truth = s.truth;
  if (s.track.end_stop == EndStop::kBumper && s.track.half_length > 0.0) {
    truth.engine.end_stop_half_length = s.track.half_length;
    truth.engine.restitution = s.track.restitution;
  }
  return truth;
}

RunPlan finish(Scenario scenario) {
  RunPlan plan;
  plan.scenario = std::move(scenario);
  const Scenario& s = plan.scenario;
  plan.rollout = make_rollout_config(s);
  plan.plant_truth = make_plant_truth(s);
  plan.toml = to_toml(s);
  plan.hash = fnv1a64_tag(plan.toml);
  plan.controller = &s.controller_entry();
  plan.plant = &s.plant_entry();
  plan.reference = &s.reference_entry();
  plan.disturbance = &s.disturbance_entry();
  return plan;
}

}  // namespace

RunPlan compile(const Scenario& scenario, const std::string& origin) {
  validate_scenario(scenario, origin);
  Scenario resolved = scenario;
  resolve_truth(resolved, nullptr);
  return finish(std::move(resolved));
}

RunPlan compile(const RunPlan& base, const Scenario& variant, const std::string& origin) {
  validate_scenario(variant, origin);
  return compile_checked(base, variant);
}

void check_variant(const RunPlan& base, const Scenario& variant, const std::string& origin) {
  validate_scenario(variant, origin);
  Scenario resolved = variant;
  resolve_truth(resolved, &base.scenario.truth);
}

RunPlan compile_checked(const RunPlan& base, const Scenario& variant) {
  Scenario resolved = variant;
  resolve_truth(resolved, &base.scenario.truth);
  return finish(std::move(resolved));
}

}  // namespace cartpole
