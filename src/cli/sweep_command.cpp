// cartpole sweep SCENARIO [--controllers A,B] [--plant P] [--set KEY=VALUE]...
//   [--grid KEY=LO:HI:N]... [--random KEY=uniform(LO,HI)|normal(MU,SD)]... [--samples N] [--seed S]
//   [--jobs J] [--shard K/N] [--metric NAME] [--no-plots] [--out DIR]
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cartpole/analysis/plot.h"
#include "cartpole/analysis/progress.h"
#include "cartpole/analysis/sweep.h"
#include "cartpole/analysis/sweep_io.h"
#include "cartpole/analysis/sweep_plots.h"
#include "cartpole/analysis/sweep_summary.h"
#include "cartpole/base/errors.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/builtin_registry.h"
#include "commands.h"

namespace cartpole::cli {

namespace {

struct SweepOptions {
  std::string scenario;
  std::string controllers = "aftsmc-do,afotvsmc";
  std::string plant;
  std::vector<std::string> overrides;
  std::vector<std::string> grid;
  std::vector<std::string> random;
  std::int64_t samples = 1;  // signed, so that --samples -1 is refused, not 2^64 - 1
  std::string seed = "0";  // text, so that --seed -1 is refused, not taken as 2^64 - 1
  unsigned jobs = 0;
  std::string shard;
  std::string metric = "settling_time";
  bool no_plots = false;
  std::string out;
};

}  // namespace

// Draws a sweep folder's plots and says where they are (sweep and merge).
// sweep.csv and sweep.json are on disk by now: a gnuplot failure is a
// warning, not a lost sweep.
void draw_sweep_plots(const std::string& dir, const analysis::SweepTable& table, const std::string& metric) {
  analysis::SweepPlotsResult plots;
  try {
    plots = analysis::write_sweep_plots(dir, table, metric);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "warning: plots not drawn: %s\n", e.what());
    return;
  }
  if (plots.gnuplot_missing && !plots.drawn.empty()) {
    std::fprintf(stderr, "note: %s\n", analysis::Gnuplot::missing_message().c_str());
  }
  if (!plots.drawn.empty()) std::printf("plots: %s/plots (%zu figures)\n", dir.c_str(), plots.drawn.size());
}

namespace {

int run(const SweepOptions& o) {
  // Everything that needs no rollout is checked first: a bad option costs nothing.
  for (std::size_t at = 0; at <= o.metric.size();) {
    const std::size_t comma = std::min(o.metric.find(',', at), o.metric.size());
    if (comma > at) (void)analysis::metric_index(analysis::metric_names(), o.metric.substr(at, comma - at));
    at = comma + 1;
  }
  if (!o.out.empty()) check_output_dir(o.out, "--out");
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
  const std::optional<analysis::Shard> shard =
      o.shard.empty() ? std::nullopt : std::optional<analysis::Shard>(analysis::parse_shard(o.shard));
  const unsigned jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::string out = o.out;
  if (out.empty()) {
    out = "renders/" + std::filesystem::path(o.scenario).stem().string() + "/sweep";
    if (shard) out += "-shard-" + std::to_string(shard->k) + "-of-" + std::to_string(shard->n);
    check_output_dir(out, "--out");
  }

  analysis::SweepTable table;
  table.sweep = analysis::describe_sweep(plan);
  table.shard = shard;
  const analysis::Shard slice = shard.value_or(analysis::Shard{});
  analysis::ProgressLine progress("sweep", analysis::shard_indices(plan.rollouts(), slice).size());
  const auto start = std::chrono::steady_clock::now();
  table.rows = analysis::run_sweep(plan, slice, jobs, progress);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  analysis::write_sweep_outputs(out, table);

  std::fputs(analysis::sweep_summary_text(table).c_str(), stdout);
  std::printf("%zu rollouts in %.2f s (%.1f rollouts/s, %u jobs)%s -> %s\n", table.rows.size(), seconds,
              seconds > 0 ? static_cast<double>(table.rows.size()) / seconds : 0.0, jobs,
              shard ? (" shard " + o.shard).c_str() : "", out.c_str());
  if (!o.no_plots && !shard) draw_sweep_plots(out, table, o.metric);
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a scenario over a grid and/or Monte Carlo samples of its keys; write sweep.csv and sweep.json");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--controllers", o->controllers, "Comma-separated controllers: " + builtin_registry()->controllers.alternatives())->capture_default_str();
  cmd->add_option("--plant", o->plant, builtin_registry()->plants.alternatives() + " (default: the scenario's)");
  cmd->add_option("--set", o->overrides, "Override a scenario key for every rollout: KEY=VALUE (repeatable)");
  cmd->add_option("--grid", o->grid, "Grid axis KEY=LO:HI:N, N points from LO to HI inclusive (repeatable)");
  cmd->add_option("--random", o->random, "Random key KEY=uniform(LO,HI) or KEY=normal(MU,SD) (repeatable)");
  cmd->add_option("--samples", o->samples, "Random samples per grid point")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the random samples")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Worker threads (default: the number of cores); results do not depend on it");
  cmd->add_option("--shard", o->shard, "Run only slice K of N (rollouts with index % N == K - 1); merge them later");
  cmd->add_option("--metric", o->metric, "Metrics (comma-separated) of the Monte Carlo histogram/CDF plots and of the 1-D grid plots")->capture_default_str();
  cmd->add_flag("--no-plots", o->no_plots, "Do not draw the robustness plots");
  cmd->add_option("--out", o->out, "Output folder (default renders/<scenario>/sweep)");
  cmd->callback([o, &exit_code]() { exit_code = run(*o); });
}

}  // namespace cartpole::cli
