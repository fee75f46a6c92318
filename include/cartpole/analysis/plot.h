#pragma once
// gnuplot figures: a Figure describes panels of line series read from CSV
// files; gnuplot_script() turns it into a script and Gnuplot::draw() writes
// the script as <dir>/<name>.gp and renders <dir>/<name>.png, <name>.svg and
// <name>.pdf with the gnuplot program: one picture through gnuplot's own
// pngcairo, svg and pdfcairo terminals, in one gnuplot process (the script
// loops over the formats). The PDF is the PNG's size at 72 points an inch,
// so text and lines keep the PNG's proportions.
//
// The script is meant to be kept and restyled: it reads the data files by
// paths relative to its own folder, and writes <name>.png, .svg, .pdf unless
// the variables `outfile`, `svgfile`, `pdffile` are set (`formats`, default
// 'png svg pdf', picks which), so `cd <dir> && gnuplot <name>.gp` redraws the
// figure. draw() runs gnuplot with an argument vector (base/child_process.h, no
// shell) in <dir>, with each output named '<name>.<ext>.tmp', and renames
// them into place only when gnuplot succeeded: a reader never sees half a
// figure.
//
// Text is gnuplot's enhanced text (θ_{ref}, 10^{%T}); text that comes from
// data (a controller, a scenario key, a status) goes through gnuplot_plain()
// so that `track_limit` does not become "track" with a subscript "l".
// Legends stand right of the data, outside the axes (kLegendColumn).

#include <atomic>
#include <string>
#include <string_view>
#include <vector>

#include "cartpole/sim/trajectory.h"

namespace cartpole::analysis {

// One plotted line: `plot '<file>' using <using_spec> with <style> title '<title>'`.
// Without a file, a legend entry only (`plot NaN with <style> title ...`):
// e.g. a controller whose metric is missing, listed as such.
struct PlotSeries {
  std::string file;        // CSV file, relative to the figure's folder (or absolute); empty: legend only
  std::string using_spec;  // gnuplot `using`, e.g. "1:4" (column numbers are 1-based)
  std::string title;       // legend entry; gnuplot enhanced text ("θ_{ref}")
  std::string style;       // gnuplot `with` clause, e.g. "lines lw 2 lc rgb '#1f77b4'"
};

// One set of axes.
struct PlotPanel {
  std::string title;                  // above the axes (may be empty)
  std::string xlabel;                 // with unit, e.g. "time t [s]"
  std::string ylabel;                 // with unit, e.g. "θ [rad]"
  std::vector<std::string> settings;  // extra gnuplot commands before `plot`
  std::vector<PlotSeries> series;
};

struct Figure {
  std::string name;    // file stem inside the folder: <name>.gp, <name>.png
  std::string title;   // figure title (above the first panel)
  int width = 1000;    // [px]
  int height = 600;    // [px]
  std::vector<PlotPanel> panels;  // stacked top to bottom
  bool csv = true;     // data files are comma-separated with a header line
  bool legend_column = true;  // legends right of the axes (false: the figure places its own, e.g. a colour box)
};

// The gnuplot script of `figure`.
[[nodiscard]] std::string gnuplot_script(const Figure& figure);
// `text` as a single-quoted gnuplot string ('' for a quote inside).
[[nodiscard]] std::string gnuplot_quote(std::string_view text);
// `text` shown as it is in enhanced text: each of _ ^ { } @ & ~ escaped.
[[nodiscard]] std::string gnuplot_plain(std::string_view text);

// The figures' formats, the extensions beside <name>.gp, in the order drawn.
inline constexpr const char* kFigureFormats[] = {"png", "svg", "pdf"};
// Where a legend starts, as a fraction of the figure's width: the axes end
// just left of it (set rmargin at screen), so every panel of a figure keeps
// the same width and no legend covers data.
inline constexpr double kLegendColumn = 0.70;

// 1-based column number of `name` in the header line of a CSV file, for a
// gnuplot `using`. Throws InputError naming the file and the column.
[[nodiscard]] int csv_column(const std::string& csv_path, std::string_view name);
[[nodiscard]] int csv_column(const std::string& csv_path, Column column);

struct DrawResult {
  std::string script;  // path of the .gp file, always written
  std::string png;     // path of the PNG
  std::string svg;     // path of the SVG
  std::string pdf;     // path of the PDF
  bool rendered = false;  // false when gnuplot is not installed
};

// One figure of Gnuplot::draw_all: what draw() returned, or why it failed.
struct DrawOutcome {
  DrawResult result;  // script and png paths even when the figure failed
  std::string error;  // empty when drawn (or when gnuplot is missing)
};

// Finds gnuplot on PATH once; draws figures.
class Gnuplot {
 public:
  Gnuplot();
  [[nodiscard]] bool available() const { return available_; }
  // What to tell the user when gnuplot is missing (one line).
  [[nodiscard]] static std::string missing_message();
  // Writes <dir>/<name>.gp and, if gnuplot is available, <dir>/<name>.png, .svg, .pdf.
  // Throws std::runtime_error with gnuplot's first error line if it fails;
  // once `stop` (may be null) is set, gnuplot is ended and draw() fails.
  DrawResult draw(const std::string& dir, const Figure& figure, const std::atomic<bool>* stop = nullptr) const;
  // Draws every figure as draw() does, `jobs` gnuplot processes at a time
  // (one gnuplot is single-threaded; a comparison has ~26 figures). A
  // failing figure costs only itself: its PNG is absent and its outcome
  // holds the error. Outcomes come in the order of `figures`. Once `stop`
  // is set, the gnuplot processes running are ended and no figure is
  // started (each outcome not drawn holds an error).
  [[nodiscard]] std::vector<DrawOutcome> draw_all(const std::string& dir, const std::vector<Figure>& figures,
                                                  unsigned jobs, const std::atomic<bool>* stop = nullptr) const;

 private:
  bool available_ = false;
};

}  // namespace cartpole::analysis
