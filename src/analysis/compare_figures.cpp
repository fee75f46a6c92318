#include "cartpole/base/run_folder.h"
#include "cartpole/analysis/compare_figures.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "cartpole/analysis/sweep_spec.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/number_format.h"
#include "cartpole/sim/trajectory_csv_reader.h"

namespace cartpole::analysis {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFolder = "figures";

std::string colour_of(const std::string& controller, std::size_t order) { return controller_colour(controller, order); }

// A run's trajectory.csv as the figure folder sees it.
std::string data_path(const CompareRunEntry& run) {
  return fs::path(run.dir).is_absolute() ? run.trajectory_path() : run_file_path("../" + run.dir, RunFile::kTrajectory);
}

// What the figures need of each run's trajectory.csv (which columns have a
// value, the last time), found in one pass a block of rows at a time: the
// figures plot the files themselves, so no trajectory is held in memory.
class RunData {
 public:
  // Whether the column has at least one value.
  bool has(const CompareRunEntry& run, std::string_view name) {
    const Scan& s = scan(run);
    for (const std::string& n : s.with_values) {
      if (n == name) return true;
    }
    return false;
  }
  // The time of the last row; 0 without rows.
  double last_time(const CompareRunEntry& run) { return scan(run).last_t; }
  std::string using_time(const CompareRunEntry& run, std::string_view name) const {
    return std::to_string(csv_column(run.trajectory_path(), Column::kT)) + ":" +
           std::to_string(csv_column(run.trajectory_path(), name));
  }

 private:
  struct Scan {
    std::vector<std::string> with_values;
    double last_t = 0.0;
  };
  const Scan& scan(const CompareRunEntry& run) {
    auto it = cache_.find(run.dir);
    if (it != cache_.end()) return it->second;
    TrajectoryCsvReader reader(run.trajectory_path());
    Trajectory block = reader.make_block();
    std::vector<bool> any(block.column_count(), false);
    Scan s;
    while (const std::size_t n = reader.read(block, kCsvBlockRows)) {
      for (std::size_t c = 0; c < block.column_count(); ++c) {
        for (std::size_t k = 0; k < n && !any[c]; ++k) any[c] = !std::isnan(block.column(c)[k]);
      }
      s.last_t = block.get(n - 1, Column::kT);
    }
    for (std::size_t c = 0; c < block.column_count(); ++c) {
      if (any[c]) s.with_values.push_back(block.column_name(c));
    }
    return cache_.emplace(run.dir, std::move(s)).first->second;
  }
  std::map<std::string, Scan> cache_;
};

std::vector<const CompareRunEntry*> runs_on(const CompareSet& set, const std::string& plant) {
  std::vector<const CompareRunEntry*> runs;
  for (const std::string& c : set.controllers) {
    const CompareRunEntry* r = set.find(c, plant);
    if (r != nullptr && r->has_trajectory) runs.push_back(r);
  }
  return runs;
}

std::string style(const std::string& colour, double width, int dash = 1) {
  char text[96];
  std::snprintf(text, sizeof text, "lines lw %.1f dt %d lc rgb '%s'", width, dash, colour.c_str());
  return text;
}

// " (track_limit)" for a run that stopped, shown as it is spelt.
std::string status_note(const CompareRunEntry& r) {
  return r.status == "ok" ? std::string() : " (" + gnuplot_plain(r.status) + ")";
}

// A controller's or a plant's name as legend or title text.
std::string controller_text(const std::string& controller) { return gnuplot_plain(controller_label(controller)); }
std::string plant_text(const std::string& plant) { return gnuplot_plain(plant_label(plant)); }

// Two dashed lines at +-limit across the panel, drawn as series (so the
// y range includes them), one legend entry.
void add_limits(PlotPanel& panel, const CompareRunEntry& run, double limit, const std::string& title) {
  const std::string t = std::to_string(csv_column(run.trajectory_path(), Column::kT));
  const std::string style = "lines lw 1.2 dt 4 lc rgb '#aa0000'";
  panel.series.push_back({data_path(run), t + ":(" + format_number(limit) + ")", title, style});
  panel.series.push_back({data_path(run), t + ":(" + format_number(-limit) + ")", "", style});
}

// Adds `f` unless a panel has nothing to plot (gnuplot refuses an empty
// plot): e.g. Fig. 4 of a passive controller, which has no surface s, or a
// run that stopped before its first sample.
void add_figure(ComparePlan& plan, const CompareFigure& f) {
  if (f.figure.panels.empty()) return;
  for (const PlotPanel& p : f.figure.panels) {
    if (p.series.empty()) return;
  }
  plan.figures.push_back(f);
}

PlotPanel time_panel(const std::string& ylabel, double duration) {
  PlotPanel p;
  p.xlabel = "time t [s]";
  p.ylabel = ylabel;
  p.settings.push_back("set xrange [0:" + format_number(duration) + "]");
  return p;
}

// One figure with every controller's `column` against time.
CompareFigure signal_figure(const CompareSet& set, RunData& data, const std::string& plant, const std::string& stem,
                            const std::string& title, const std::string& ylabel, std::string_view column,
                            const std::string& caption, double duration) {
  CompareFigure f;
  f.group = plant;
  f.caption = caption;
  f.figure.name = stem + "_" + plant;
  f.figure.title = title + ", " + plant_text(plant);
  PlotPanel panel = time_panel(ylabel, duration);
  std::size_t order = 0;
  for (const CompareRunEntry* r : runs_on(set, plant)) {
    if (!data.has(*r, column)) continue;
    panel.series.push_back({data_path(*r), data.using_time(*r, column), controller_text(r->controller) + status_note(*r),
                            style(colour_of(r->controller, order++), 2.0)});
  }
  f.figure.panels.push_back(panel);
  return f;
}

double duration_of(RunData& data, const std::vector<const CompareRunEntry*>& runs) {
  double t = 0.0;
  for (const CompareRunEntry* r : runs) {
    t = std::max(t, data.last_time(*r));
  }
  return t > 0.0 ? t : 1.0;
}

void add_plant_figures(const CompareSet& set, RunData& data, const std::string& plant, ComparePlan& plan) {
  const std::vector<const CompareRunEntry*> runs = runs_on(set, plant);
  if (runs.empty()) return;
  const double duration = duration_of(data, runs);
  const std::string on = " on the " + plant_label(plant);

  CompareFigure theta = signal_figure(set, data, plant, "fig2_theta", "Fig. 2: pole angle θ(t)", "θ [rad]",
                                      column_name(Column::kTheta), "Fig. 2, pole angle θ(t) and the reference" + on, duration);
  const CompareRunEntry& first = *runs.front();
  if (data.has(first, column_name(Column::kThetaRef))) {
    theta.figure.panels[0].series.push_back({data_path(first), data.using_time(first, column_name(Column::kThetaRef)),
                                             "reference " + first.info.reference_label,
                                             "lines lw 1.5 dt 2 lc rgb '#000000'"});
  }
  add_figure(plan, theta);

  CompareFigure error;
  error.group = plant;
  error.caption = "Tracking error |e_1| = |θ - θ_d| on a log scale, with the settle band" + on;
  error.figure.name = "fig2e_error_" + plant;
  error.figure.title = "Tracking error |e_1(t)|, " + plant_text(plant);
  PlotPanel ep = time_panel("|θ - θ_d| [rad]", duration);
  ep.settings.push_back("set logscale y");
  ep.settings.push_back("set format y '10^{%T}'");
  std::size_t order = 0;
  for (const CompareRunEntry* r : runs) {
    if (!data.has(*r, column_name(Column::kTheta)) || !data.has(*r, column_name(Column::kThetaRef))) continue;
    const std::string file = r->trajectory_path();
    const std::string u = std::to_string(csv_column(file, Column::kT)) + ":(abs(column(" +
                          std::to_string(csv_column(file, Column::kTheta)) + ") - column(" +
                          std::to_string(csv_column(file, Column::kThetaRef)) + ")) + 1e-12)";
    ep.series.push_back({data_path(*r), u, controller_text(r->controller) + status_note(*r),
                         style(colour_of(r->controller, order++), 1.5)});
  }
  const std::optional<double> band = first.settle_band;
  if (band) {
    ep.settings.push_back("set arrow from graph 0, first " + format_number(*band) + " to graph 1, first " +
                          format_number(*band) + " nohead dt 3 lw 1.5 lc rgb '#555555'");
    ep.settings.push_back("set label 'settle band " + format_number(*band) +
                          " rad' at graph 0.99, first " + format_number(*band * 1.6) + " right tc rgb '#555555'");
  }
  error.figure.panels.push_back(ep);
  add_figure(plan, error);

  add_figure(plan, signal_figure(set, data, plant, "fig3_theta_dot", "Fig. 3: angular velocity dθ/dt",
                                       "dθ/dt [rad/s]", column_name(Column::kThetaDot), "Fig. 3, angular velocity" + on, duration));
  add_figure(plan, signal_figure(set, data, plant, "fig4_s", "Fig. 4: sliding surface s(t)", "s [rad/s]",
                                       "s",
                                       "Fig. 4, sliding surface s(t): (17) for AFTSMC-DO, (3) for AFOTVSMC" + on,
                                       duration));
  CompareFigure u = signal_figure(set, data, plant, "fig5_u", "Fig. 5: control law u(t)", "u [N]",
                                  column_name(Column::kU), "Fig. 5, control force u(t)" + on, duration);
  if (first.info.u_max > 0.0 && !u.figure.panels[0].series.empty()) {
    add_limits(u.figure.panels[0], first, first.info.u_max, "saturation ±" + format_number(first.info.u_max) + " N");
    u.caption += ", with the saturation limit ±" + format_number(first.info.u_max) + " N (actuator.u_max)";
  }
  add_figure(plan, u);

  // The cart, on plants that have one: x(t) with the track limits, x_dot(t).
  if (first.info.has_cart && data.has(first, column_name(Column::kX))) {
    CompareFigure x = signal_figure(set, data, plant, "fig_x", "Cart position x(t)", "x [m]", column_name(Column::kX),
                                    "Cart position x(t)" + on, duration);
    const double half = first.info.track_half_length;
    if (half > 0.0 && !x.figure.panels[0].series.empty()) {
      add_limits(x.figure.panels[0], first, half, "track limits ±" + format_number(half) + " m");
      x.caption += ", with the track limits ±" + format_number(half) + " m (track.half_length)";
    }
    add_figure(plan, x);
    add_figure(plan, signal_figure(set, data, plant, "fig_x_dot", "Cart velocity dx/dt", "dx/dt [m/s]",
                                   column_name(Column::kXDot), "Cart velocity dx/dt" + on, duration));
  }

  // Fig. 6: the estimate of each controller that has one, over the paper's
  // Delta (33) (the disturbance injected) and over the lumped Delta the
  // verdict on the estimate is judged against (what the controller's
  // nominal model misses: on a model plant Delta (33) itself, on Bullet it
  // adds the model error), each labelled.
  CompareFigure delta;
  delta.group = plant;
  delta.figure.name = "fig6_delta_" + plant;
  delta.figure.title = "Fig. 6: disturbance Δ and its estimate, " + plant_text(plant);
  PlotPanel dp = time_panel("Δ, estimate of Δ [rad/s^2]", duration);
  const CompareRunEntry* truth_run = nullptr;
  order = 0;
  std::vector<PlotSeries> estimates, lumped;
  for (const CompareRunEntry* r : runs) {
    const std::string colour = colour_of(r->controller, order++);
    if (!data.has(*r, "delta_hat")) continue;
    if (truth_run == nullptr) truth_run = r;
    estimates.push_back({data_path(*r), data.using_time(*r, "delta_hat"),
                         "estimate (16), " + controller_text(r->controller), style(colour, 2.0)});
    if (data.has(*r, column_name(Column::kDeltaLumped))) {
      lumped.push_back({data_path(*r), data.using_time(*r, column_name(Column::kDeltaLumped)),
                        "lumped Δ, " + controller_text(r->controller),
                        "lines lw 0.8 dt 3 lc rgb '" + colour + "'"});
    }
  }
  if (truth_run != nullptr && data.has(*truth_run, column_name(Column::kDelta))) {
    dp.series.push_back({data_path(*truth_run), data.using_time(*truth_run, column_name(Column::kDelta)),
                         truth_run->info.disturbance_kind == "paper" ? "paper's Δ (33)" : "injected Δ",
                         "lines lw 0.6 lc rgb '#a0a0a0'"});
  }
  delta.caption = "Fig. 6, disturbance estimate against the paper's Δ (33) and the lumped Δ its verdict uses "
                  "(what the controller's nominal model misses; dotted)" + on;
  dp.series.insert(dp.series.end(), lumped.begin(), lumped.end());
  dp.series.insert(dp.series.end(), estimates.begin(), estimates.end());
  delta.figure.panels.push_back(dp);
  if (!estimates.empty()) add_figure(plan, delta);  // the true Δ alone is no Fig. 6
}

// theta of two runs aligned by sample, and their difference, written a
// block of rows at a time.
void write_difference_data(const std::string& path, const DerivedData& d) {
  AtomicFileWriter file(path);
  file.append("t,theta_model,theta_engine,theta_engine_minus_model\n");
  std::string text;
  read_in_lockstep(d.model_csv, d.engine_csv, [&](const Trajectory& a, const Trajectory& b, std::size_t n) {
    text.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const double ta = a.get(k, Column::kTheta), tb = b.get(k, Column::kTheta);
      text += format_number(a.get(k, Column::kT)) + "," + format_number(ta) + "," + format_number(tb) + "," +
              format_number(tb - ta) + "\n";
    }
    file.append(text);
  });
  file.commit();
}

void add_pair_figures(const CompareSet& set, RunData& data, ComparePlan& plan) {
  for (const ComparePair& pair : set.pairs) {
    const CompareRunEntry* model = set.find(pair.controller, pair.reference_plant);
    const CompareRunEntry* engine = set.find(pair.controller, pair.engine_plant);
    if (model == nullptr || engine == nullptr || !model->has_trajectory || !engine->has_trajectory) continue;
    if (!data.has(*model, column_name(Column::kTheta)) || !data.has(*engine, column_name(Column::kTheta))) continue;
    const std::string name = "model_vs_engine_" + pair.controller + "_" + pair.reference_plant + "_" + pair.engine_plant;
    plan.data.push_back({name + ".csv", model->trajectory_path(), engine->trajectory_path()});
    const double duration = duration_of(data, {model, engine});
    CompareFigure f;
    f.group = "model vs engine";
    f.caption = controller_label(pair.controller) + ": θ on the " + plant_label(pair.reference_plant) + " and on " +
                plant_label(pair.engine_plant) + ", and their difference";
    f.figure.name = name;
    f.figure.title = controller_text(pair.controller) + ": " + plant_text(pair.reference_plant) + " vs " +
                     plant_text(pair.engine_plant);
    f.figure.height = 800;
    const std::string colour = colour_of(pair.controller, 0);
    PlotPanel top = time_panel("θ [rad]", duration);
    top.title = "pole angle on both plants";
    top.series.push_back({data_path(*model), data.using_time(*model, column_name(Column::kTheta)),
                          plant_text(pair.reference_plant) + status_note(*model), style(colour, 2.0)});
    top.series.push_back({data_path(*engine), data.using_time(*engine, column_name(Column::kTheta)),
                          plant_text(pair.engine_plant) + status_note(*engine), style("#ff7f0e", 2.0, 2)});
    top.series.push_back({data_path(*model), data.using_time(*model, column_name(Column::kThetaRef)),
                          "reference " + model->info.reference_label,
                          "lines lw 1 dt 3 lc rgb '#000000'"});
    PlotPanel bottom = time_panel("θ_{" + gnuplot_plain(pair.engine_plant) + "} - θ_{" + gnuplot_plain(pair.reference_plant) + "} [rad]",
                                  duration);
    bottom.title = "difference, engine minus model";
    bottom.series.push_back({name + ".csv", "1:4", "difference", style("#444444", 1.5)});
    f.figure.panels = {top, bottom};
    add_figure(plan, f);
  }
}

}  // namespace

ComparePlan plan_compare_figures(const CompareSet& set) {
  ComparePlan plan;
  RunData data;
  for (const std::string& plant : set.plants) add_plant_figures(set, data, plant, plan);
  add_pair_figures(set, data, plan);
  return plan;
}

CompareFiguresResult write_compare_figures(const std::string& compare_dir, const std::atomic<bool>* stop) {
  return write_compare_figures(read_compare_set(compare_dir), stop);
}

CompareFiguresResult write_compare_figures(const CompareSet& set, const std::atomic<bool>* stop) {
  const ComparePlan plan = plan_compare_figures(set);
  CompareFiguresResult result;
  result.folder = set.dir + "/" + kFolder;
  fs::create_directories(result.folder);
  for (const DerivedData& d : plan.data) write_difference_data(result.folder + "/" + d.name, d);
  const Gnuplot gnuplot;
  std::vector<Figure> figures;
  for (const CompareFigure& f : plan.figures) figures.push_back(f.figure);
  for (DrawOutcome& o : gnuplot.draw_all(result.folder, figures, std::thread::hardware_concurrency(), stop)) {
    // One figure gnuplot cannot draw costs that figure, not the report.
    if (!o.error.empty() && !(stop != nullptr && stop->load())) {
      result.failed.push_back(o.error);
      std::fprintf(stderr, "warning: %s\n", o.error.c_str());
    }
    result.drawn.push_back(std::move(o.result));
  }
  result.gnuplot_missing = !gnuplot.available();
  if (result.gnuplot_missing) std::fprintf(stderr, "note: %s\n", Gnuplot::missing_message().c_str());
  return result;
}

}  // namespace cartpole::analysis
