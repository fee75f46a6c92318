// cartpole compare SCENARIO [--controllers A,B] [--plants P,Q,...] [--set KEY=VALUE]... [--out DIR]
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cartpole/analysis/compare_figures.h"
#include "cartpole/analysis/compare_report.h"
#include "cartpole/analysis/compare_set.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/claims_file.h"
#include "cartpole/app/claims_output.h"
#include "cartpole/app/compare.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"
#include "commands.h"
#include "cartpole/analysis/progress.h"
#include "render_after_run.h"

namespace cartpole::cli {

namespace {

// The videos of a comparison: the controllers side by side on the engine
// plant (Bullet when present, else the last plant listed), and for each
// controller the engine run solid with its other-plant runs as ghosts;
// rendered side by side (render_jobs), reported in this order.
void render_compare(const CompareSpec& spec, const RenderRequest& request, const std::atomic<bool>* stop,
                    const StagedPaths& staged) {
  std::string engine = spec.plants.back();
  for (const std::string& p : spec.plants) {
    if (spec.base.scenario.registry->plants.at(p, "--plants").ground_truth) engine = p;
  }
  std::vector<RenderJob> jobs;
  std::vector<std::string> side_by_side;
  for (const CompareController& c : spec.controllers) {
    const std::string& controller = c.label;
    side_by_side.push_back(spec.out_dir + "/" + controller + "-" + engine);
    if (spec.plants.size() < 2) continue;
    std::vector<std::string> model_vs_engine{side_by_side.back()};
    for (const std::string& p : spec.plants) {
      if (p != engine) model_vs_engine.push_back(spec.out_dir + "/" + controller + "-" + p);
    }
    jobs.push_back({model_vs_engine, Layout::kOverlay, spec.out_dir + "/video-" + controller + "-model-vs-engine"});
  }
  jobs.push_back({side_by_side, Layout::kTiles, spec.out_dir + "/video-controllers-" + engine});
  render_jobs(jobs, request, stop, staged);
}

}  // namespace

int compare_command(const CompareOptions& o, const std::atomic<bool>* stop) {
  CompareSpec spec;
  spec.scenario_path = o.scenario;
  Scenario scenario = load_builtin_scenario(o.scenario);
  for (const std::string& assignment : o.overrides) apply_override(scenario, assignment);
  spec.base = compile(scenario, o.scenario);  // a bad URDF fails here, before any folder exists
  for (const std::string& c : o.controllers) {
    spec.controllers.emplace_back(spec.base.scenario.registry->controllers.at(c, "--controllers").name);
  }
  for (const std::string& p : o.plants) spec.plants.push_back(spec.base.scenario.registry->plants.at(p, "--plants").name);
  // The seeds and the claims checked before any folder exists.
  spec.seeds = o.seeds;
  spec.claims = o.claims.empty() ? default_claims(spec.base.scenario, o.controllers) : read_claims_file(o.claims);
  check_compare_spec(spec);
  check_render_tools(o.render);
  const OutputFolder folder = claim_output_folder(
      {o.out, "renders/" + std::filesystem::path(o.scenario).stem().string() + "/compare", "compare"});
  // Written in a staging folder and published whole (an interrupted compare
  // too, with what it finished): never old and new runs or figures side by side.
  StagedDir staged(folder.path, "--out");
  const std::string& out = folder.path;
  spec.out_dir = staged.path();
  spec.stop = stop;
  analysis::ProgressLine progress("compare", spec.controllers.size() * spec.plants.size() * spec.seeds);
  spec.on_run = [&progress](std::size_t done, std::size_t) { progress.update(done); };
  const CompareResult result = run_compare(spec);
  progress.finish(spec.controllers.size() * spec.plants.size() * spec.seeds);
  if (result.interrupted) {
    staged.publish();
    std::printf("interrupted: the finished runs and the partial one (status \"interrupted\") are in %s; "
                "compare.json says \"status\": \"interrupted\"\n", out.c_str());
    return 0;
  }
  // The figures and the report take the runs in memory; only the rows are read back, from each trajectory.csv.
  const analysis::CompareSet set = analysis::compare_set(spec, result);
  (void)analysis::write_compare_figures(set, stop);
  if (stop->load()) {
    staged.publish();
    std::printf("interrupted while drawing the figures: the runs and compare.json are in %s, the figures are not all drawn\n",
                out.c_str());
    return 0;
  }
  analysis::write_compare_report(set);
  if (o.render.any()) render_compare(spec, o.render, stop, {staged.path(), out});
  staged.publish();
  for (const RunOutcome& run : result.runs) {
    const Metrics& m = run.metrics;
    std::printf("%-10s %-8s %-11s settling %-8s tail rms |e1| %-10.3g max |u| %.4g N\n",
                run.scenario.controller.name.c_str(), run.scenario.plant.name.c_str(),
                std::string(to_string(run.result.status)).c_str(),
                m.settling_time ? std::to_string(*m.settling_time).substr(0, 6).c_str() : "never", m.rms_e1_tail,
                m.max_abs_u);
  }
  for (const ClaimOutcome& c : result.claims) {
    std::printf("claim \"%s\" on %s: %s, margin %s\n", c.claim.c_str(), c.plant.c_str(), c.verdict_text.c_str(),
                margin_text(c).c_str());
  }
  std::printf("-> %s/compare.md, %s/report.md, %s/figures/\n", out.c_str(), out.c_str(), out.c_str());
  return result.all_ok ? 0 : 3;
}

}  // namespace cartpole::cli
