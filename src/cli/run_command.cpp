// cartpole run SCENARIO [--controller NAME] [--plant NAME] [--set KEY=VALUE]... [--out DIR]
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/metrics.h"
#include "cartpole/sim/rollout.h"
#include "cartpole/app/run_output.h"
#include "commands.h"
#include "render_after_run.h"

namespace cartpole::cli {

int run_command(const RunOptions& o, const std::atomic<bool>* stop) {
  Scenario scenario = load_builtin_scenario(o.scenario);
  for (const std::string& assignment : o.overrides) apply_override(scenario, assignment);
  if (!o.controller.empty()) scenario.select_controller(o.controller);
  if (!o.plant.empty()) scenario.select_plant(o.plant);
  const RunPlan plan = compile(scenario, o.scenario);
  check_render_tools(o.render);

  const std::string base = "renders/" + std::filesystem::path(o.scenario).stem().string() + "/" +
                           scenario.controller.name + "-" +
                           scenario.plant.name;
  // Locked for the whole command; written in a staging folder, then published whole.
  const OutputFolder folder = claim_output_folder({o.out, base, "run"});
  const std::string& out = folder.path;
  StagedDir staged(out, "--out");
  // The rows stream into the staged trajectory.csv while the run goes.
  const RunOutcome outcome = run_plan_into(plan, staged.path(), stop);
  const RolloutResult& result = outcome.result;
  const Metrics& metrics = outcome.metrics;
  const bool interrupted = result.status == RolloutStatus::kInterrupted;
  if (o.render.any() && result.samples >= 2 && !interrupted) {
    render_jobs({{{staged.path()}, Layout::kOverlay, staged.path()}}, o.render, stop, {staged.path(), out});
  } else if (o.render.any() && !interrupted) {
    std::printf("nothing to render: the run stopped at its first sample\n");
  }
  staged.publish();

  if (result.status == RolloutStatus::kOk) {
    char settled[96];
    if (metrics.settling_time) {
      std::snprintf(settled, sizeof settled, "settled at %.4g s", *metrics.settling_time);
    } else {
      std::snprintf(settled, sizeof settled, "never settled (band %.3g rad)", scenario.metrics.settle_band);
    }
    std::printf("%s on %s: ok, %s, tail rms |e1| %.3g rad, max |u| %.3g N -> %s\n",
                scenario.controller.name.c_str(), scenario.plant.name.c_str(), settled, metrics.rms_e1_tail,
                metrics.max_abs_u, out.c_str());
    return 0;
  }
  if (result.status == RolloutStatus::kFell) {
    std::printf("%s on %s: fell: %s -> %s\n", scenario.controller.name.c_str(), scenario.plant.name.c_str(),
                result.reason.c_str(), out.c_str());
    return 3;
  }
  std::printf("%s on %s: %s at t = %.4f s: %s -> %s\n",
              scenario.controller.name.c_str(),
              scenario.plant.name.c_str(),
              std::string(to_string(result.status)).c_str(), *result.stopped_at,
              result.reason.c_str(), out.c_str());
  return interrupted ? 0 : 3;  // interrupted: main exits 128 + the signal
}

}  // namespace cartpole::cli
