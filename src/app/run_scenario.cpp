#include "cartpole/app/run_scenario.h"

#include <stdexcept>

#include "cartpole/app/plants.h"
#include "cartpole/app/provenance.h"
#include "cartpole/app/run_output.h"
#include "cartpole/base/errors.h"
#include "cartpole/sim/background_sink.h"
#include "cartpole/sim/trajectory_csv_file.h"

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
  c.settle_band = s.metrics.settle_band;
  c.task = s.task;
  c.constraints = s.constraints;
  return c;
}

std::unique_ptr<Controller> make_controller(const Scenario& s) {
  return s.controller_entry().make(s.selected_controller_params(), controller_context(s));
}

RolloutResult run_rollout(const Scenario& scenario, Plant& plant, Controller& controller,
                          const RolloutOptions& options) {
  const std::unique_ptr<Reference> reference =
      scenario.reference_entry().make(scenario.selected_reference_params());
  const std::unique_ptr<Disturbance> disturbance =
      scenario.disturbance_entry().make(scenario.selected_disturbance_params(), scenario.disturbance_seed);
  RolloutOptions with_log = options;
  with_log.log_every = static_cast<std::size_t>(scenario.log.every);
  return run_rollout(rollout_config(scenario), plant, controller, *reference, *disturbance, with_log);
}

RunOutcome run_scenario(Scenario scenario, const std::atomic<bool>* stop, TrajectorySink* sink,
                        Controller* controller) {
  validate_scenario(scenario, "scenario");
  resolve_truth(scenario);
  RunOutcome outcome{scenario, {}, {}, {}};
  try {
    const std::unique_ptr<Plant> plant = make_plant(scenario);
    const std::unique_ptr<Controller> selected = controller == nullptr ? make_controller(scenario) : nullptr;
    RolloutOptions options;
    options.stop = stop;
    options.sink = sink;
    outcome.result = run_rollout(scenario, *plant, controller != nullptr ? *controller : *selected, options);
  } catch (const std::invalid_argument& e) {
    // The plants refuse what they cannot simulate (a step, a mass) this way.
    throw InputError(scenario.plant.name + " plant: " + e.what());
  }
  outcome.metrics = outcome.result.metrics;
  outcome.summary = make_summary(scenario, outcome.result, outcome.metrics);
  outcome.summary["provenance"] = provenance(scenario);
  return outcome;
}

RunOutcome run_into_csv(const std::string& path, const std::function<RunOutcome(TrajectorySink*)>& run) {
  TrajectoryCsvFile csv(path);
  RunOutcome outcome;
  {
    // The rows are formatted and written while the loop runs on.
    BackgroundSink background(csv);
    outcome = run(&background);
    background.finish();
  }
  csv.commit();
  return outcome;
}

RunOutcome run_scenario_into(const Scenario& scenario, const std::string& dir, const std::atomic<bool>* stop) {
  RunOutcome outcome = run_into_csv(dir + "/trajectory.csv",
                                    [&](TrajectorySink* sink) { return run_scenario(scenario, stop, sink); });
  write_run_metadata(dir, outcome.scenario, outcome.summary);
  return outcome;
}

}  // namespace cartpole
