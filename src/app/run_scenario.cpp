#include "cartpole/app/run_scenario.h"

#include "cartpole/app/plants.h"
#include "cartpole/control/controller_factory.h"
#include "cartpole/sim/run_output.h"

namespace cartpole {

RunOutcome run_scenario(Scenario scenario) {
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
