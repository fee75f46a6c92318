// cartpole merge DIR... --out DIR [--metric NAME] [--no-plots]
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cartpole/analysis/sweep_io.h"
#include "cartpole/analysis/sweep_row.h"
#include "cartpole/analysis/sweep_summary.h"
#include "cartpole/app/run_output.h"
#include "commands.h"

namespace cartpole::cli {

// In sweep_command.cpp.
void draw_sweep_plots(const std::string& dir, const analysis::SweepTable& table, const std::string& metric);

namespace {

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
  std::string metric = "settling_time";
  bool no_plots = false;
};

int run(const MergeOptions& o) {
  // Checked before anything is read or written.
  (void)analysis::metric_index(analysis::metric_names(), o.metric);
  check_output_dir(o.out, "--out");
  const analysis::SweepTable table = analysis::merge_sweep_dirs(o.dirs);
  // The shards may come from another build: the metric must be one of theirs.
  (void)analysis::metric_index(table.metrics(), o.metric);
  analysis::write_sweep_outputs(o.out, table);
  std::fputs(analysis::sweep_summary_text(table).c_str(), stdout);
  std::printf("merged %zu folders, %zu rollouts -> %s\n", o.dirs.size(), table.rows.size(), o.out.c_str());
  if (!o.no_plots) draw_sweep_plots(o.out, table, o.metric);
  return 0;
}

}  // namespace

void add_merge_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Combine the shard folders of one sweep into the sweep.csv and sweep.json of the whole sweep");
  cmd->add_option("dirs", o->dirs, "Shard folders (each with sweep.csv and sweep.json)")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--metric", o->metric, "Metric of the Monte Carlo histogram/CDF plots")->capture_default_str();
  cmd->add_flag("--no-plots", o->no_plots, "Do not draw the robustness plots");
  cmd->callback([o, &exit_code]() { exit_code = run(*o); });
}

}  // namespace cartpole::cli
