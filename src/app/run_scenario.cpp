#include "cartpole/app/run_scenario.h"

#include <stdexcept>

#include "cartpole/app/plants.h"
#include "cartpole/app/run_output.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/run_folder.h"
#include "cartpole/sim/background_sink.h"
#include "cartpole/sim/trajectory_csv_file.h"

namespace cartpole {

std::unique_ptr<Controller> make_controller(const RunPlan& plan) {
  return plan.controller->make(plan.scenario.selected_controller_params(), plan.context);
}

RolloutResult run_rollout(const RunPlan& plan, Plant& plant, Controller& controller, const RolloutOptions& options) {
  const Scenario& s = plan.scenario;
  const std::unique_ptr<Reference> reference = plan.reference->make(s.selected_reference_params());
  const std::unique_ptr<Disturbance> disturbance =
      plan.disturbance->make(s.selected_disturbance_params(), s.disturbance_seed);
  RolloutOptions with_log = options;
  with_log.log_every = static_cast<std::size_t>(s.log.every);
  return run_rollout(plan.rollout, plant, controller, *reference, *disturbance, with_log);
}

RunOutcome run_plan(const RunPlan& plan, const std::atomic<bool>* stop, TrajectorySink* sink,
                    Controller* controller, std::size_t interrupt_at_period) {
  RunOutcome outcome{plan.scenario, plan.toml, {}, {}, plan.scenario.controller.name,
                     plan.scenario.selected_controller_params(), provenance(plan.hash)};
  try {
    const std::unique_ptr<Plant> plant = make_plant(plan);
    const std::unique_ptr<Controller> selected = controller == nullptr ? make_controller(plan) : nullptr;
    RolloutOptions options;
    options.stop = stop;
    options.sink = sink;
    options.interrupt_at_period = interrupt_at_period;
    outcome.result = run_rollout(plan, *plant, controller != nullptr ? *controller : *selected, options);
  } catch (const std::invalid_argument& e) {
    // The plants refuse what they cannot simulate (a step, a mass) this way.
    throw InputError(plan.scenario.plant.name + " plant: " + e.what());
  }
  outcome.metrics = outcome.result.metrics;
  return outcome;
}

RunOutcome run_scenario(const Scenario& scenario, const std::atomic<bool>* stop, TrajectorySink* sink,
                        Controller* controller) {
  return run_plan(compile(scenario, "scenario"), stop, sink, controller);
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

RunOutcome run_plan_into(const RunPlan& plan, const std::string& dir, const std::atomic<bool>* stop) {
  RunOutcome outcome = run_into_csv(run_file_path(dir, RunFile::kTrajectory),
                                    [&](TrajectorySink* sink) { return run_plan(plan, stop, sink); });
  write_run_metadata(dir, outcome);
  return outcome;
}

}  // namespace cartpole
