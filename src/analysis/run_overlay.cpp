#include "cartpole/analysis/run_overlay.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <span>

#include "cartpole/app/outside_controllers.h"
#include "cartpole/base/run_folder.h"
#include "cartpole/analysis/compare_set.h"
#include "cartpole/analysis/scenario_diff.h"
#include "cartpole/base/errors.h"
#include "cartpole/sim/trajectory.h"

namespace cartpole::analysis {

namespace {

namespace fs = std::filesystem;

std::string unquoted(const std::string& toml) {
  return toml.size() >= 2 && toml.front() == '"' && toml.back() == '"' ? toml.substr(1, toml.size() - 2) : toml;
}

std::string folder_name(const std::string& run_dir) {
  fs::path p = fs::path(run_dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

// The colours of the runs in order.
std::string colour(std::size_t i) {
  static constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                             "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  return kColours[i % 8];
}

}  // namespace

std::vector<std::string> overlay_labels(const std::vector<std::string>& run_dirs) {
  std::vector<std::optional<Scenario>> scenarios;
  for (const std::string& d : run_dirs) scenarios.push_back(read_run_scenario(d));
  // The keys on which some run differs from the first parsable one.
  std::vector<std::string> keys;
  const Scenario* base = nullptr;
  for (const auto& s : scenarios) {
    if (s && base == nullptr) base = &*s;
  }
  if (base != nullptr) {
    for (const auto& s : scenarios) {
      if (!s) continue;
      for (const auto& diff : {scenario_difference_between(*s, *base), scenario_difference_between(*base, *s)}) {
        for (const KeyDifference& d : diff) {
          if (std::find(keys.begin(), keys.end(), d.key) == keys.end()) keys.push_back(d.key);
        }
      }
    }
  }
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < run_dirs.size(); ++i) {
    if (!scenarios[i] || keys.empty()) {
      labels.push_back(folder_name(run_dirs[i]));
      continue;
    }
    std::string label;
    std::size_t shown = 0;
    for (const KeyInfo& k : describe_keys(*scenarios[i])) {
      if (std::find(keys.begin(), keys.end(), k.key) == keys.end()) continue;
      if (++shown > 4) {
        label += ", ...";
        break;
      }
      label += (label.empty() ? "" : ", ") + k.key + " = " + unquoted(k.value);
    }
    labels.push_back(label.empty() ? folder_name(run_dirs[i]) : label);
  }
  // Two runs with the same label (identical scenarios): tell them apart by folder.
  for (std::size_t i = 0; i < labels.size(); ++i) {
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      if (labels[i] == labels[j]) {
        labels[i] = folder_name(run_dirs[i]);
        labels[j] = folder_name(run_dirs[j]);
      }
    }
  }
  return labels;
}

OverlayResult write_run_overlay(const OverlayOptions& o) {
  if (o.run_dirs.empty()) throw InputError("plot: give at least one run folder");
  if (!o.labels.empty() && o.labels.size() != o.run_dirs.size()) {
    throw InputError("--labels: " + std::to_string(o.labels.size()) + " labels for " +
                     std::to_string(o.run_dirs.size()) + " runs");
  }
  std::vector<Trajectory> runs;
  for (const std::string& d : o.run_dirs) {
    const std::string path = run_file_path(d, RunFile::kTrajectory);
    if (!fs::is_regular_file(path)) {
      throw InputError(d + ": no " + std::string(run_file_name(RunFile::kTrajectory)) + " (not a run folder)");
    }
    runs.push_back(read_trajectory_csv(path));
  }
  OverlayResult result;
  result.labels = o.labels.empty() ? overlay_labels(o.run_dirs) : o.labels;
  std::vector<Figure> figures;
  for (const std::string& signal : o.signals) {
    Figure f;
    f.name = "overlay_" + signal;
    f.title = gnuplot_plain(signal) + "(t) of " + std::to_string(o.run_dirs.size()) + " saved runs";
    PlotPanel p;
    p.xlabel = "time t [s]";
    p.ylabel = gnuplot_plain(signal);
    p.settings = {"set grid", "set key outside bottom center horizontal maxrows 4"};
    bool known = false;
    double t_end = 0.0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::optional<std::span<const double>> column = runs[i].column_named(signal);
      if (!column) continue;
      known = true;
      bool any = false;
      for (double v : *column) any = any || !std::isnan(v);
      if (!any) continue;  // e.g. x on a plant without a cart
      const std::string path = fs::absolute(run_file_path(o.run_dirs[i], RunFile::kTrajectory)).string();
      const auto& time = runs[i].column(Column::kT);
      if (!time.empty()) t_end = std::max(t_end, time.back());
      p.series.push_back({path,
                          std::to_string(csv_column(path, Column::kT)) + ":" + std::to_string(csv_column(path, signal)),
                          gnuplot_plain(result.labels[i]), "lines lw 2 lc rgb '" + colour(i) + "'"});
    }
    if (!known) {
      throw InputError("--signals " + signal + ": not a column of the runs' trajectory.csv (e.g. theta, theta_dot, x, "
                       "x_dot, u, delta)");
    }
    if (p.series.empty()) continue;
    if (t_end > 0.0) p.settings.push_back("set xrange [0:" + std::to_string(t_end) + "]");
    f.height = 600 + 20 * static_cast<int>((p.series.size() + 3) / 4);
    f.panels.push_back(p);
    figures.push_back(f);
  }
  fs::create_directories(o.out);
  const Gnuplot gnuplot;
  for (const Figure& f : figures) result.drawn.push_back(gnuplot.draw(o.out, f));
  result.gnuplot_missing = !gnuplot.available();
  return result;
}

}  // namespace cartpole::analysis
