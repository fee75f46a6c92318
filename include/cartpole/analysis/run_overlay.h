#pragma once
// Saved runs overlaid: `cartpole plot RUN_DIR... --out DIR` draws, per
// signal (a trajectory.csv column: theta, u, x, ...), one figure with every
// run on the same axes, DIR/overlay_<signal>.gp and .png (gnuplot), the data
// read straight from each run's trajectory.csv.
//
// Legend: the given labels, else what differs between the runs' scenarios
// (scenario.toml parsed against the built-in registry, key by key, the
// component tables of the selected components only): "controller.name =
// lqr, truth.pole_mass = 0.13". Runs whose scenarios are identical, or that
// have none, are named by their folder.

#include <string>
#include <vector>

#include "cartpole/analysis/plot.h"

namespace cartpole::analysis {

struct OverlayOptions {
  std::vector<std::string> run_dirs;
  std::vector<std::string> signals = {"theta", "u"};
  std::vector<std::string> labels;  // one per run, or empty
  std::string out;
};

struct OverlayResult {
  std::vector<std::string> labels;  // the legend entries, one per run
  std::vector<DrawResult> drawn;    // one per signal that some run has
  bool gnuplot_missing = false;
};

// The legend entries of `run_dirs` from their scenarios' differences.
[[nodiscard]] std::vector<std::string> overlay_labels(const std::vector<std::string>& run_dirs);

// Throws InputError for a run folder without trajectory.csv, a label count
// that is not the run count, or a signal no run has.
OverlayResult write_run_overlay(const OverlayOptions& options);

}  // namespace cartpole::analysis
