#pragma once
// Robustness figures of a sweep, in <sweep dir>/plots/:
//   heatmap_settling_time_<controller>  settling time over a 2-D grid (when
//       the grid has exactly 2 axes of >= 2 points): the worst over the
//       point's random samples, never settled or diverged = the duration;
//   mc_<metric>_<controller>            histogram and empirical CDF of a
//       metric over the Monte Carlo samples (when the sweep has --random);
//   cdf_<metric>                        the CDFs of all controllers together;
//   line_<metric>                       a 1-D grid (one axis of >= 2 points):
//       the metric against the parameter, per controller the median line,
//       the p5-p95 band over the point's random samples (when samples > 1),
//       and the rows that diverged/left the track (x) or never settled (o)
//       marked at their value.
// The data each figure reads is written beside its script as
// <name>.csv, derived from sweep.csv.

#include <string>
#include <vector>

#include "cartpole/analysis/plot.h"
#include "cartpole/analysis/sweep_io.h"

namespace cartpole::analysis {

struct SweepPlotsResult {
  std::vector<DrawResult> drawn;
  bool gnuplot_missing = false;
};

// `metric` names the metric(s) of the Monte Carlo and 1-D plots, comma
// separated (throws InputError if one is unknown).
// Throws std::runtime_error if gnuplot fails.
SweepPlotsResult write_sweep_plots(const std::string& sweep_dir, const SweepTable& table,
                                   const std::string& metric);

}  // namespace cartpole::analysis
