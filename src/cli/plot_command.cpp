// cartpole plot RUN_DIR... [--signals theta,u,x] [--labels A,B] --out DIR
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cartpole/analysis/run_overlay.h"
#include "cartpole/app/run_output.h"
#include "commands.h"

namespace cartpole::cli {

namespace {

struct PlotOptions {
  std::vector<std::string> dirs;
  std::vector<std::string> signals = {"theta", "u"};
  std::vector<std::string> labels;
  std::string out;
};

int run(const PlotOptions& o) {
  check_output_dir(o.out, "--out");
  analysis::OverlayOptions overlay;
  overlay.run_dirs = o.dirs;
  overlay.signals = o.signals;
  overlay.labels = o.labels;
  overlay.out = o.out;
  const analysis::OverlayResult r = analysis::write_run_overlay(overlay);
  for (std::size_t i = 0; i < o.dirs.size(); ++i) std::printf("%s: %s\n", o.dirs[i].c_str(), r.labels[i].c_str());
  if (r.gnuplot_missing) std::fprintf(stderr, "note: %s\n", analysis::Gnuplot::missing_message().c_str());
  std::printf("%zu figures -> %s\n", r.drawn.size(), o.out.c_str());
  return 0;
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Overlay saved runs, one figure per signal; the legend names what differs between their scenarios");
  cmd->add_option("dirs", o->dirs, "Run folders (each with trajectory.csv and scenario.toml)")->required();
  cmd->add_option("--signals", o->signals, "Comma-separated trajectory.csv columns")->delimiter(',')->capture_default_str();
  cmd->add_option("--labels", o->labels, "Comma-separated legend entries, one per run (default: the differences)")
      ->delimiter(',');
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->callback([o, &exit_code]() { exit_code = run(*o); });
}

}  // namespace cartpole::cli
