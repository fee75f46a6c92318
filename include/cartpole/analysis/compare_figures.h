#pragma once
// The paper's figures from a compare folder (compare_set.h), in
// COMPARE_DIR/figures/, one set per plant present, every controller on the
// same axes (data read straight from each run's trajectory.csv):
//   fig2_theta_<plant>        theta(t) with theta_ref(t)              (Fig. 2)
//   fig2e_error_<plant>       |e1(t)| = |theta - theta_ref|, log scale, settle band
//   fig3_theta_dot_<plant>    theta_dot(t)                           (Fig. 3)
//   fig4_s_<plant>            s(t), each controller's own surface    (Fig. 4)
//   fig5_u_<plant>            u(t)                                   (Fig. 5)
//   fig6_delta_<plant>        Delta_hat(t) against Delta(t)          (Fig. 6)
//   fig_x_<plant>, fig_x_dot_<plant>  cart x(t) (with the track limits
//                             when track.half_length > 0) and x_dot(t), on
//                             plants with a cart
// The reference is labelled by its registry label (θ_d (34) only for the
// paper's reference); u(t) shows the saturation limit when actuator.u_max > 0.
// and, for each model-vs-engine pair (compare.json "divergence"; paper vs
// bullet when it is absent) whose two runs exist:
//   model_vs_engine_<controller>_<model>_<engine>: theta on both plants,
//   and their difference (from model_vs_engine_....csv beside the script).
// Each figure is a .gp script and, when gnuplot is installed, a PNG. A figure
// with nothing to plot (Fig. 4 of a controller without a surface, Fig. 6
// without an estimate, any figure of runs without samples) is left out.

#include <atomic>
#include <string>
#include <vector>

#include "cartpole/analysis/compare_set.h"
#include "cartpole/analysis/plot.h"

namespace cartpole::analysis {

struct CompareFigure {
  Figure figure;
  std::string caption;  // one line for the report
  std::string group;    // the plant, or "model vs engine"
};

// A data file a figure reads that is derived from two runs: theta of both
// and their difference, row by row (`name` relative to COMPARE_DIR/figures).
struct DerivedData {
  std::string name;
  std::string model_csv;   // the model run's trajectory.csv
  std::string engine_csv;  // the engine run's
};

struct ComparePlan {
  std::vector<CompareFigure> figures;
  std::vector<DerivedData> data;
};

// The figures (and derived data) for the runs present. Reads the runs'
// trajectories a block at a time; throws InputError if one is malformed.
[[nodiscard]] ComparePlan plan_compare_figures(const CompareSet& set);

struct CompareFiguresResult {
  std::string folder;                // COMPARE_DIR/figures
  std::vector<DrawResult> drawn;     // one per figure
  bool gnuplot_missing = false;      // scripts written, no PNG
  std::vector<std::string> failed;   // one line per figure gnuplot failed on (its PNG is absent)
};

// Writes SET.dir/figures/. Without gnuplot it writes the scripts and
// prints Gnuplot::missing_message() once on stderr. A figure gnuplot fails
// on is a one-line warning on stderr and a line in `failed`, and the other
// figures are still drawn. Once `stop` (may be null) is set, the gnuplot
// processes are ended and no other figure is started (nothing is warned
// about then). Throws InputError for a missing or malformed compare folder.
CompareFiguresResult write_compare_figures(const CompareSet& set, const std::atomic<bool>* stop = nullptr);
// The same of a compare folder on disk (read_compare_set).
CompareFiguresResult write_compare_figures(const std::string& compare_dir, const std::atomic<bool>* stop = nullptr);

}  // namespace cartpole::analysis
