#include "cartpole/analysis/sweep_plots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "cartpole/analysis/axis_text.h"
#include "cartpole/analysis/compare_set.h"
#include "cartpole/analysis/statistics.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/number_format.h"
#include "cartpole/sim/metric_table.h"
#include "cartpole/sim/rollout.h"

namespace cartpole::analysis {

namespace {

// A scenario key as an axis or legend text: escaped, with its unit.
std::string key_text(const std::string& key) { return gnuplot_plain(key) + key_unit(key); }

// The value a row contributes for `metric`: the capped settling time, or the
// metric of a row that lasted its duration.
std::optional<double> row_value(const SweepRow& row, std::size_t metric, std::size_t settling) {
  if (metric == settling) return row.capped_settling_time(settling);
  if (!lasted_its_duration(row.status) || metric >= row.metrics.size()) return std::nullopt;
  return row.metrics[metric];
}

// " [unit]" of a metric of the table; none for one it does not know (a
// sweep.csv written by another build).
std::string metric_unit(const std::string& metric) {
  const MetricInfo* info = find_metric(metric);
  return info == nullptr ? std::string() : " [" + std::string(info->unit) + "]";
}

struct Output {
  std::vector<std::pair<std::string, std::string>> data;  // file name, content
  std::vector<Figure> figures;
};

// The heat map's figure size and the fraction of it the cells cover.
constexpr int kHeatmapWidth = 900;
constexpr int kHeatmapHeight = 700;
constexpr double kPlotAreaX = 0.68;
constexpr double kPlotAreaY = 0.72;
// Cell labels ("1.25", four characters) only when a font of at least this
// many points fits a cell; the font grows with the cell up to the largest.
constexpr double kMinLabelPoints = 8.0;
constexpr double kMaxLabelPoints = 14.0;
// A glyph is about 0.6 of the font size wide; a point is a pixel here.
constexpr double kGlyphWidth = 0.6;
constexpr double kLabelChars = 4.0;

// The font size [pt] that fits the label in a cell of the grid, or 0.
double label_points(std::size_t nx, std::size_t ny) {
  const double cell_w = kHeatmapWidth * kPlotAreaX / static_cast<double>(nx);
  const double cell_h = kHeatmapHeight * kPlotAreaY / static_cast<double>(ny);
  const double fits = std::min(0.8 * cell_w / (kGlyphWidth * kLabelChars), 0.5 * cell_h);
  return fits >= kMinLabelPoints ? std::min(fits, kMaxLabelPoints) : 0.0;
}

// At most this many tics per axis; more grid values get every k-th one.
constexpr std::size_t kMaxTics = 8;

void add_heatmaps(const SweepTable& table, const SweepSpec& spec, Output& out) {
  if (spec.grid.size() != 2 || spec.grid[0].n < 2 || spec.grid[1].n < 2) return;
  const std::vector<std::string> metrics = table.metrics();
  const std::size_t settling = metric_index(metrics, metric_key(MetricId::kSettlingTime));
  const std::size_t points = spec.points();
  const std::size_t cells = spec.grid_points();
  const double font = label_points(spec.grid[0].n, spec.grid[1].n);
  // Per controller the worst settling time of each cell; one colour range
  // over all of them, so that side by side the same colour is the same time.
  std::vector<std::vector<double>> worst_of(table.controllers().size(),
                                            std::vector<double>(cells, std::numeric_limits<double>::quiet_NaN()));
  double top = 0.0;
  for (const SweepRow& row : table.rows) {
    const std::size_t c = row.index / points;
    if (c >= worst_of.size()) continue;
    const std::size_t cell = (row.index % points) / spec.samples;
    const std::optional<double> v = row.capped_settling_time(settling);
    if (v && !(worst_of[c][cell] >= *v)) worst_of[c][cell] = *v;
    if (v) top = std::max(top, *v);
  }
  const std::string cbrange = "set cbrange [0:" + format_number(top > 0.0 ? top : 1.0) + "]";
  for (std::size_t c = 0; c < table.controllers().size(); ++c) {
    const std::string controller = table.controllers()[c];
    const std::vector<double>& worst = worst_of[c];
    std::string csv = table.keys()[0] + "," + table.keys()[1] + ",worst_settling_time\n";
    for (std::size_t cell = 0; cell < cells; ++cell) {
      const double x = spec.grid[0].value(cell / spec.grid[1].n);
      const double y = spec.grid[1].value(cell % spec.grid[1].n);
      csv += format_number(x) + "," + format_number(y) + "," + (std::isnan(worst[cell]) ? "NaN" : format_number(worst[cell])) + "\n";
    }
    Figure f;
    f.name = "heatmap_settling_time_" + controller;
    f.title = "Settling time over the grid, " + controller_label(controller) +
              (spec.samples > 1 ? " (worst of " + std::to_string(spec.samples) + " samples per cell)" : "");
    f.width = kHeatmapWidth;
    f.height = kHeatmapHeight;
    f.legend_column = false;  // no legend; the colour box stands right of the cells
    PlotPanel p;
    p.xlabel = key_text(spec.grid[0].key);
    p.ylabel = key_text(spec.grid[1].key);
    const double dx = (spec.grid[0].hi - spec.grid[0].lo) / static_cast<double>(spec.grid[0].n - 1);
    const double dy = (spec.grid[1].hi - spec.grid[1].lo) / static_cast<double>(spec.grid[1].n - 1);
    p.settings = {"set view map",
                  "set xrange [" + format_number(spec.grid[0].lo - dx / 2) + ":" + format_number(spec.grid[0].hi + dx / 2) + "]",
                  "set yrange [" + format_number(spec.grid[1].lo - dy / 2) + ":" + format_number(spec.grid[1].hi + dy / 2) + "]",
                  "set cblabel 'settling time [s] (never settled or diverged = duration)'",
                  "set palette defined (0 '#ffffcc', 0.35 '#fed976', 0.6 '#fd8d3c', 0.8 '#e31a1c', 1 '#800026')",
                  cbrange,
                  "set grid front",
                  "unset key"};
    for (std::size_t a = 0; a < 2; ++a) {  // tics on grid values, at most kMaxTics of them
      const std::size_t n = spec.grid[a].n;
      const std::size_t every = (n + kMaxTics - 1) / kMaxTics;
      std::string tics = std::string(a == 0 ? "set xtics (" : "set ytics (");
      for (std::size_t i = 0; i < n; i += every) tics += (i ? ", " : "") + format_number(spec.grid[a].value(i));
      p.settings.push_back(tics + ") font ',12'");
    }
    p.settings.push_back("set xlabel font ',13'");
    p.settings.push_back("set ylabel font ',13'");
    p.series.push_back({f.name + ".csv", "1:2:3", "settling time", "image"});
    if (font > 0.0) {
      // Dark text on the light cells, white on the dark (the upper 40 % of
      // the shared colour range), so every label reads against its cell.
      const std::string split = format_number(0.6 * top);
      const std::string size = "font '," + std::to_string(static_cast<int>(font)) + "'";
      p.series.push_back({f.name + ".csv", "1:2:($3 <= " + split + " ? sprintf('%.3g', $3) : '')", "",
                          "labels " + size + " tc rgb '#202020'"});
      p.series.push_back({f.name + ".csv", "1:2:($3 > " + split + " ? sprintf('%.3g', $3) : '')", "",
                          "labels " + size + " tc rgb '#ffffff'"});
    }
    f.panels.push_back(p);
    out.data.emplace_back(f.name + ".csv", csv);
    out.figures.push_back(f);
  }
}

// Grid cells up to this many get a distribution each; more are pooled.
constexpr std::size_t kMaxCellDistributions = 6;

// One colour per grid cell, in grid order (viridis, dark to light).
std::string series_colour(std::size_t cell) {
  static constexpr const char* kCellPalette[] = {"#440154", "#414487", "#2a788e", "#22a884", "#7ad151", "#c8b000"};
  return kCellPalette[cell % (sizeof kCellPalette / sizeof kCellPalette[0])];
}

// "initial.theta = 0.1, truth.pole_mass = 0.12": the grid values of a cell.
std::string cell_name(const SweepSpec& spec, std::size_t cell) {
  std::string name;
  std::size_t rest = cell;
  std::vector<std::size_t> index(spec.grid.size());
  for (std::size_t a = spec.grid.size(); a-- > 0;) {
    index[a] = rest % spec.grid[a].n;
    rest /= spec.grid[a].n;
  }
  for (std::size_t a = 0; a < spec.grid.size(); ++a) {
    name += (a ? ", " : "") + gnuplot_plain(spec.grid[a].key) + " = " + format_number(spec.grid[a].value(index[a]));
  }
  return name;
}

// With a grid and Monte Carlo samples per point: per controller, the
// empirical CDF of each grid cell's samples, one line each.
void add_cell_distributions(const SweepTable& table, const SweepSpec& spec, const std::string& metric, Output& out) {
  const std::size_t cells = spec.grid_points();
  const std::size_t m = metric_index(table.metrics(), metric);
  const std::size_t settling = metric_index(table.metrics(), metric_key(MetricId::kSettlingTime));
  const std::size_t points = spec.points();
  for (std::size_t c = 0; c < table.controllers().size(); ++c) {
    const std::string controller = table.controllers()[c];
    std::vector<std::vector<double>> values(cells);
    for (const SweepRow& row : table.rows) {
      if (row.index / points != c) continue;
      if (const auto v = row_value(row, m, settling)) values[(row.index % points) / spec.samples].push_back(*v);
    }
    Figure f;
    f.name = "mc_cells_" + metric + "_" + controller;
    f.title = controller_label(controller) + ": " + gnuplot_plain(metric) + ", " + std::to_string(spec.samples) +
              " Monte Carlo samples per grid cell";
    PlotPanel e;
    e.xlabel = gnuplot_plain(metric) + metric_unit(metric);
    e.ylabel = "fraction of the cell's runs ≤ value";
    e.settings = {"set yrange [0:1.02]"};
    for (std::size_t cell = 0; cell < cells; ++cell) {
      std::vector<double>& v = values[cell];
      if (v.empty()) continue;
      std::sort(v.begin(), v.end());
      const std::string name = f.name + "_" + std::to_string(cell) + ".csv";
      std::string cdf = metric + ",fraction\n";
      for (std::size_t i = 0; i < v.size(); ++i) {
        cdf += format_number(v[i]) + "," + format_number(static_cast<double>(i + 1) / static_cast<double>(v.size())) + "\n";
      }
      out.data.emplace_back(name, cdf);
      e.series.push_back({name, "1:2", cell_name(spec, cell), "steps lw 2 lc rgb '" + series_colour(cell) + "'"});
    }
    if (e.series.empty()) continue;
    f.panels.push_back(e);
    out.figures.push_back(f);
  }
}

void add_monte_carlo(const SweepTable& table, const SweepSpec& spec, const std::string& metric, Output& out) {
  if (spec.random.empty()) return;
  const std::vector<std::string> metrics = table.metrics();
  const std::size_t m = metric_index(metrics, metric);
  const std::size_t settling = metric_index(metrics, metric_key(MetricId::kSettlingTime));
  const std::size_t points = spec.points();
  const std::size_t cells = spec.grid_points();
  if (cells > 1 && cells <= kMaxCellDistributions) add_cell_distributions(table, spec, metric, out);
  // The pooled distributions; over several grid cells the titles say so.
  const std::string pooled =
      cells > 1 ? " (pooled over " + std::to_string(cells) + " grid cells" +
                      (cells > kMaxCellDistributions ? "; too many for one distribution each" : "") + ")"
                : "";
  Figure overlay;
  overlay.name = "cdf_" + metric;
  overlay.title = "Empirical CDF of " + gnuplot_plain(metric) + " over " + std::to_string(points) + " sampled scenarios" + pooled;
  PlotPanel all;
  all.xlabel = gnuplot_plain(metric) + metric_unit(metric);
  all.ylabel = "fraction of runs ≤ value";
  all.settings = {"set yrange [0:1.02]"};
  for (std::size_t c = 0; c < table.controllers().size(); ++c) {
    const std::string controller = table.controllers()[c];
    std::vector<double> values;
    for (const SweepRow& row : table.rows) {
      if (row.index / points != c) continue;
      if (const auto v = row_value(row, m, settling)) values.push_back(*v);
    }
    if (values.empty()) continue;
    std::sort(values.begin(), values.end());
    const std::string colour = controller_colour(controller, c);
    const std::string cdf_name = "cdf_" + metric + "_" + controller + ".csv";
    std::string cdf = metric + ",fraction\n";
    for (std::size_t i = 0; i < values.size(); ++i) {
      cdf += format_number(values[i]) + "," + format_number(static_cast<double>(i + 1) / static_cast<double>(values.size())) + "\n";
    }
    out.data.emplace_back(cdf_name, cdf);
    // Histogram: ceil(sqrt(n)) bins clamped to [5, 40] over [min, max].
    const std::size_t bins = std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(std::sqrt(values.size()))), 5, 40);
    const double lo = values.front(), hi = values.back();
    const double width = hi > lo ? (hi - lo) / static_cast<double>(bins) : 1.0;
    std::vector<std::size_t> counts(bins, 0);
    for (double v : values) counts[std::min(bins - 1, static_cast<std::size_t>((v - lo) / width))]++;
    const std::string hist_name = "hist_" + metric + "_" + controller + ".csv";
    std::string hist = "bin_centre,count\n";
    for (std::size_t b = 0; b < bins; ++b) {
      hist += format_number(lo + width * (static_cast<double>(b) + 0.5)) + "," + std::to_string(counts[b]) + "\n";
    }
    out.data.emplace_back(hist_name, hist);

    Figure f;
    f.name = "mc_" + metric + "_" + controller;
    f.title = controller_label(controller) + ": " + gnuplot_plain(metric) + " over " + std::to_string(values.size()) +
              " Monte Carlo runs" + pooled;
    f.height = 800;
    PlotPanel h;
    h.title = "histogram";
    h.xlabel = gnuplot_plain(metric) + metric_unit(metric);
    h.ylabel = "runs";
    h.settings = {"set style fill solid 0.6 border lc rgb '#333333'", "set boxwidth " + format_number(width * 0.9),
                  "set yrange [0:*]"};
    h.series.push_back({hist_name, "1:2", controller_label(controller), "boxes lc rgb '" + colour + "'"});
    PlotPanel e;
    e.title = "empirical CDF";
    e.xlabel = h.xlabel;
    e.ylabel = "fraction of runs ≤ value";
    e.settings = {"set yrange [0:1.02]"};
    e.series.push_back({cdf_name, "1:2", controller_label(controller), "steps lw 2 lc rgb '" + colour + "'"});
    f.panels = {h, e};
    out.figures.push_back(f);
    all.series.push_back({cdf_name, "1:2", controller_label(controller), "steps lw 2 lc rgb '" + colour + "'"});
  }
  if (!all.series.empty()) {
    overlay.panels.push_back(all);
    out.figures.push_back(overlay);
  }
}

// The metric against the one grid axis: per controller the median over the
// point's samples, the p5-p95 band, and the rows that stopped or never
// settled marked.
void add_line_plot(const SweepTable& table, const SweepSpec& spec, const std::string& metric, Output& out) {
  if (spec.grid.size() != 1 || spec.grid[0].n < 2) return;
  const std::vector<std::string> metrics = table.metrics();
  const std::size_t m = metric_index(metrics, metric);
  const std::size_t settling = metric_index(metrics, metric_key(MetricId::kSettlingTime));
  const std::size_t points = spec.points();
  const GridAxis& axis = spec.grid[0];
  Figure f;
  f.name = "line_" + metric;
  f.title = gnuplot_plain(metric) + " against " + gnuplot_plain(axis.key) +
            (spec.samples > 1 ? " (median and p5-p95 of " + std::to_string(spec.samples) + " samples per point)" : "");
  PlotPanel p;
  p.xlabel = key_text(axis.key);
  p.ylabel = gnuplot_plain(metric) + metric_unit(metric) +
             (m == settling ? " (never settled or stopped = duration)" : std::string());
  p.settings = {"set grid"};
  std::vector<PlotSeries> bands, lines, marks, missing;
  for (std::size_t c = 0; c < table.controllers().size(); ++c) {
    const std::string controller = table.controllers()[c];
    const std::string colour = controller_colour(controller, c);
    std::vector<std::vector<double>> values(axis.n);
    std::string failed = axis.key + ",value\n", unsettled = failed;
    std::size_t n_failed = 0, n_unsettled = 0;
    std::vector<std::pair<std::size_t, const SweepRow*>> marked;
    for (const SweepRow& row : table.rows) {
      if (row.index / points != c) continue;
      const std::size_t g = (row.index % points) / spec.samples;
      if (g >= axis.n) continue;
      if (const auto v = row_value(row, m, settling)) values[g].push_back(*v);
      const bool lasted = lasted_its_duration(row.status);
      const bool stopped = !lasted && row.status != kInvalidStatus;
      const bool never = lasted && settling < row.metrics.size() && !row.metrics[settling];
      if (stopped || never) marked.emplace_back(g, &row);
    }
    std::string csv = axis.key + ",median,p5,p95,n\n";
    bool any = false;
    for (std::size_t g = 0; g < axis.n; ++g) {
      csv += format_number(axis.value(g));
      if (values[g].empty()) {
        csv += ",NaN,NaN,NaN,0\n";
        continue;
      }
      any = true;
      csv += "," + format_number(median(values[g])) + "," + format_number(percentile(values[g], 0.05)) + "," +
             format_number(percentile(values[g], 0.95)) + "," + std::to_string(values[g].size()) + "\n";
    }
    for (const auto& [g, row] : marked) {
      std::optional<double> y = row_value(*row, m, settling);
      if (!y && !values[g].empty()) y = median(values[g]);
      if (!y) continue;
      const std::string line = format_number(axis.value(g)) + "," + format_number(*y) + "\n";
      if (lasted_its_duration(row->status)) {
        unsettled += line;
        ++n_unsettled;
      } else {
        failed += line;
        ++n_failed;
      }
    }
    if (!any) {
      // No value at any point (every run stopped, or the controller has no
      // such metric, e.g. no estimate of Δ):
      // listed in the legend as such rather than left out.
      missing.push_back({"", "", gnuplot_plain(controller_label(controller)) + ": no " + gnuplot_plain(metric) +
                                     " in any run",
                         "points pt 2 ps 1.6 lw 2 lc rgb '" + colour + "'"});
      continue;
    }
    const std::string stem = f.name + "_" + controller;
    out.data.emplace_back(stem + ".csv", csv);
    const std::string label = controller_label(controller);
    if (spec.samples > 1) {
      bands.push_back({stem + ".csv", "1:3:4", label + " p5-p95",
                       "filledcurves lc rgb '" + colour + "' fs transparent solid 0.2 noborder"});
    }
    lines.push_back({stem + ".csv", "1:2", label + " median", "linespoints lw 2 pt 7 ps 0.7 lc rgb '" + colour + "'"});
    if (n_failed > 0) {
      out.data.emplace_back(stem + "_stopped.csv", failed);
      marks.push_back({stem + "_stopped.csv", "1:2", label + " diverged/track_limit (" + std::to_string(n_failed) + ")",
                       "points pt 2 ps 1.6 lw 2 lc rgb '" + colour + "'"});
    }
    if (n_unsettled > 0) {
      out.data.emplace_back(stem + "_unsettled.csv", unsettled);
      marks.push_back({stem + "_unsettled.csv", "1:2", label + " never settled (" + std::to_string(n_unsettled) + ")",
                       "points pt 6 ps 1.6 lw 1.5 lc rgb '" + colour + "'"});
    }
  }
  if (lines.empty()) return;
  p.series = bands;
  p.series.insert(p.series.end(), lines.begin(), lines.end());
  p.series.insert(p.series.end(), marks.begin(), marks.end());
  p.series.insert(p.series.end(), missing.begin(), missing.end());
  f.panels.push_back(p);
  out.figures.push_back(f);
}

std::vector<std::string> split_metrics(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty() && std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

SweepPlotsResult write_sweep_plots(const std::string& sweep_dir, const SweepTable& table, const std::string& metric) {
  const SweepSpec spec = table.spec();
  const std::vector<std::string> chosen = split_metrics(metric);
  for (const std::string& m : chosen) (void)metric_index(table.metrics(), m);
  Output out;
  add_heatmaps(table, spec, out);
  for (const std::string& m : chosen) {
    add_monte_carlo(table, spec, m, out);
    add_line_plot(table, spec, m, out);
  }
  SweepPlotsResult result;
  if (out.figures.empty()) return result;
  const std::string dir = sweep_dir + "/plots";
  std::filesystem::create_directories(dir);
  for (const auto& [name, content] : out.data) write_file_atomically(dir + "/" + name, content);
  const Gnuplot gnuplot;
  for (DrawOutcome& o : gnuplot.draw_all(dir, out.figures, std::thread::hardware_concurrency())) {
    if (!o.error.empty()) throw std::runtime_error(o.error);
    result.drawn.push_back(std::move(o.result));
  }
  result.gnuplot_missing = !gnuplot.available();
  return result;
}

}  // namespace cartpole::analysis
