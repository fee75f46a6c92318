#include "cartpole/app/run_plan.h"

#include "cartpole/app/plants.h"
#include "cartpole/base/hash.h"

namespace cartpole {

namespace {

RolloutConfig make_rollout_config(const Scenario& s, const ControllerContext& context) {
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
  c.nominal = context.model;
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

RunPlan finish(Scenario scenario, ControllerContext context) {
  RunPlan plan;
  plan.scenario = std::move(scenario);
  plan.context = std::move(context);
  const Scenario& s = plan.scenario;
  plan.rollout = make_rollout_config(s, plan.context);
  plan.plant_truth = make_plant_truth(s);
  plan.toml = to_toml(s);
  plan.hash = fnv1a64_tag(plan.toml);
  plan.controller = &s.controller_entry();
  plan.plant = &s.plant_entry();
  plan.reference = &s.reference_entry();
  plan.disturbance = &s.disturbance_entry();
  return plan;
}

// A variant's truth resolved against its base (the URDF read again only if
// the variant names another file), then the rest derived.
RunPlan finish_variant(const RunPlan& base, const Scenario& variant, ControllerContext context) {
  Scenario resolved = variant;
  resolve_truth(resolved, &base.scenario.truth);
  return finish(std::move(resolved), std::move(context));
}

}  // namespace

// The nominal model is the scenario's [nominal] table, not the truth:
// built once, before the truth is resolved, for the check and the run.
RunPlan compile(const Scenario& scenario, const std::string& origin) {
  ControllerContext context = controller_context(scenario);
  validate_scenario(scenario, context, origin);
  Scenario resolved = scenario;
  resolve_truth(resolved, nullptr);
  return finish(std::move(resolved), std::move(context));
}

RunPlan compile(const RunPlan& base, const Scenario& variant, const std::string& origin) {
  ControllerContext context = controller_context(variant);
  validate_scenario(variant, context, origin);
  return finish_variant(base, variant, std::move(context));
}

void check_variant(const RunPlan& base, const Scenario& variant, const std::string& origin) {
  validate_scenario(variant, origin);
  Scenario resolved = variant;
  resolve_truth(resolved, &base.scenario.truth);
}

RunPlan compile_checked(const RunPlan& base, const Scenario& variant) {
  return finish_variant(base, variant, controller_context(variant));
}

}  // namespace cartpole
