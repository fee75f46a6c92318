// cartpole sweep SCENARIO [--controllers A,B] [--plant P] [--set KEY=VALUE]...
//   [--grid KEY=LO:HI:N]... [--random KEY=uniform(LO,HI)|normal(MU,SD)]... [--samples N] [--seed S]
//   [--jobs J] [--shard K/N] [--metric NAME] [--no-plots] [--out DIR] [--resume]
// Parses its arguments into a plan and runs it into its folder (analysis/sweep_flow.h).
#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdio>
#include <string>

#include "cartpole/analysis/sweep.h"
#include "cartpole/analysis/sweep_flow.h"
#include "cartpole/analysis/sweep_row.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/output_folder.h"
#include "commands.h"

namespace cartpole::cli {

analysis::SweepMessages printed_messages() {
  return {[](const std::string& text) { std::fputs(text.c_str(), stdout); },
          [](const std::string& text) { std::fputs(text.c_str(), stderr); }};
}

int sweep_command(const SweepOptions& o, const std::atomic<bool>* stop) {
  // Everything that needs no rollout is checked first: a bad option costs nothing.
  analysis::check_metric_list(o.metric);
  if (!o.out.empty()) check_output_path(o.out, "--out");
  if (o.samples < 1) throw InputError("--samples " + std::to_string(o.samples) + ": must be an integer >= 1");
  analysis::SweepSpec spec;
  for (const std::string& g : o.grid) spec.grid.push_back(analysis::parse_grid_axis(g));
  for (const std::string& r : o.random) spec.random.push_back(analysis::parse_random_param(r));
  spec.samples = static_cast<std::uint64_t>(o.samples);
  const auto parsed = std::from_chars(o.seed.data(), o.seed.data() + o.seed.size(), spec.seed);
  if (o.seed.empty() || parsed.ec != std::errc() || parsed.ptr != o.seed.data() + o.seed.size()) {
    throw InputError("--seed " + o.seed + ": must be an integer in [0, 18446744073709551615]");
  }
  const analysis::SweepPlan plan = analysis::make_sweep_plan(o.scenario, o.overrides, o.controllers, o.plant, spec);
  analysis::SweepRunOptions run;
  run.out = o.out;
  if (!o.shard.empty()) run.shard = analysis::parse_shard(o.shard);
  run.jobs = o.jobs;
  run.resume = o.resume;
  run.plots = !o.no_plots;
  run.metric = o.metric;
  run.messages = printed_messages();
  (void)analysis::run_sweep_into(plan, run, stop);
  return 0;
}

}  // namespace cartpole::cli
