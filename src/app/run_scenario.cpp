#include "cartpole/app/run_scenario.h"

#include "cartpole/app/plants.h"
#include "cartpole/app/run_output.h"

namespace cartpole {

RolloutConfig rollout_config(const Scenario& s) {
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
  return c;
}

std::unique_ptr<Controller> make_controller(const Scenario& s) {
  const ControllerContext context{NominalModel(s.nominal.kind, s.nominal.params), s.sim.control_period};
  return s.controller_entry().make(s.selected_controller_params(), context);
}

RolloutResult run_rollout(const Scenario& scenario, Plant& plant, Controller& controller) {
  const std::unique_ptr<Reference> reference =
      scenario.reference_entry().make(scenario.selected_reference_params());
  const std::unique_ptr<Disturbance> disturbance =
      scenario.disturbance_entry().make(scenario.selected_disturbance_params(), scenario.disturbance_seed);
  return run_rollout(rollout_config(scenario), plant, controller, *reference, *disturbance);
}

RunOutcome run_scenario(Scenario scenario) {
  validate_scenario(scenario, "scenario");
  resolve_truth(scenario);
  const std::unique_ptr<Plant> plant = make_plant(scenario);
  const std::unique_ptr<Controller> controller = make_controller(scenario);
  RunOutcome outcome{scenario, run_rollout(scenario, *plant, *controller), {}, {}};
  outcome.metrics = compute_metrics(outcome.result.trajectory, scenario.sim.duration,
                                    scenario.metrics.settle_band);
  outcome.summary = make_summary(scenario, outcome.result, outcome.metrics);
  return outcome;
}

}  // namespace cartpole
