#include "cartpole/analysis/plot.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "cartpole/analysis/parallel.h"
#include "cartpole/analysis/progress.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/child_process.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"
#include "cartpole/base/program_path.h"

namespace cartpole::analysis {

namespace {

namespace fs = std::filesystem;

struct ProcessResult {
  int exit_code = -1;
  std::string err;
};

// How often a wait for gnuplot looks at the stop token [ms].
constexpr int kStopPollMs = 50;

// Runs argv[0] (searched on PATH) in `dir` with stdin and stdout on
// /dev/null, capturing stderr; it dies with this process. Once `stop` (may
// be null) is set, the program is sent SIGTERM and waited for.
ProcessResult run_program(const std::vector<std::string>& args, const std::string& dir,
                          const std::atomic<bool>* stop) {
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  ChildSpec spec;  // base/child_process.h
  spec.argv = args;
  spec.cwd = dir;
  spec.stdio[2] = ChildFd::of(pipe_fds[1]);
  pid_t pid = 0;
  const int spawn_error = start_child(spec, pid);
  close(pipe_fds[1]);
  ProcessResult result;
  if (spawn_error != 0) {
    close(pipe_fds[0]);
    throw std::runtime_error("cannot run " + args[0] + ": " + std::strerror(spawn_error));
  }
  char buffer[4096];
  for (;;) {
    if (stop != nullptr && stop->load()) {
      kill(pid, SIGTERM);  // its stderr then ends, and the loop with it
      stop = nullptr;
    }
    pollfd readable{pipe_fds[0], POLLIN, 0};
    const int ready = poll(&readable, 1, kStopPollMs);
    if (ready == 0 || (ready < 0 && errno == EINTR)) continue;
    const ssize_t n = ready < 0 ? -1 : read(pipe_fds[0], buffer, sizeof buffer);
    if (n > 0) result.err.append(buffer, static_cast<std::size_t>(n));
    if (n == 0 || (n < 0 && errno != EINTR)) break;
  }
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

// The first line of gnuplot's stderr that says something.
std::string first_error_line(const std::string& err) {
  std::size_t start = 0;
  std::string fallback;
  while (start < err.size()) {
    std::size_t end = err.find('\n', start);
    if (end == std::string::npos) end = err.size();
    std::string line = err.substr(start, end - start);
    if (line.find_first_not_of(" \t^") != std::string::npos) {
      if (fallback.empty()) fallback = line;
      if (line.find("rror") != std::string::npos || line.find(": ") != std::string::npos) return line;
    }
    start = end + 1;
  }
  return fallback.empty() ? "no message" : fallback;
}

// Where `figure`'s script and pictures go in `dir`; not rendered yet.
DrawResult paths_of(const std::string& dir, const Figure& figure) {
  DrawResult result;
  result.script = dir + "/" + figure.name + ".gp";
  result.png = dir + "/" + figure.name + ".png";
  result.svg = dir + "/" + figure.name + ".svg";
  result.pdf = dir + "/" + figure.name + ".pdf";
  return result;
}

// The variable of the script that names the output of `format`.
std::string output_variable(std::string_view format) {
  return format == "png" ? "outfile" : std::string(format) + "file";
}

}  // namespace

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

std::string gnuplot_plain(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') out += '\\';
    out += c;
  }
  return out;
}

std::string gnuplot_script(const Figure& f) {
  const std::string w = std::to_string(f.width), h = std::to_string(f.height);
  const std::string look = " enhanced font 'DejaVu Sans,12' linewidth 1.2";
  std::string s;
  s += "# " + f.name + ".gp, written by cartpole. Redraw: cd to this folder, then gnuplot " + f.name + ".gp\n";
  s += "# Data files are read as they are; restyle freely. One picture, in each of `formats`.\n";
  for (const char* format : kFigureFormats) {
    const std::string var = output_variable(format);
    s += "if (!exists(\"" + var + "\")) " + var + " = " + gnuplot_quote(f.name + "." + format) + "\n";
  }
  s += "if (!exists(\"formats\")) formats = 'png svg pdf'\n";
  s += "do for [format in formats] {\n";
  s += "reset\n";
  s += "if (format eq 'png') { set terminal pngcairo size " + w + "," + h + look + "; set output outfile }\n";
  s += "if (format eq 'svg') { set terminal svg size " + w + "," + h + " dynamic" + look +
       " background rgb 'white'; set output svgfile }\n";
  // pdfcairo sizes are inches: the PNG's pixels at 72 an inch keep its proportions.
  s += "if (format eq 'pdf') { set terminal pdfcairo size " + w + "/72.0," + h + "/72.0" + look +
       "; set output pdffile }\n";
  if (f.csv) {
    s += "set datafile separator ','\n";
    s += "set datafile columnheaders\n";
  }
  s += "set grid lc rgb '#d9d9d9' lw 1\n";
  if (f.legend_column) {
    const std::string column = format_number(kLegendColumn);
    s += "set rmargin at screen " + column + "\n";
    s += "set key at screen " + format_number(kLegendColumn + 0.015) + ", graph 1 left top Left reverse samplen 1.5 font ',10'\n";
  } else {
    s += "set key top right opaque box lc rgb '#bbbbbb'\n";
  }
  s += "set tics nomirror out\n";
  s += "set border 3 lw 1\n";
  const bool multi = f.panels.size() > 1;
  if (multi) {
    s += "set multiplot layout " + std::to_string(f.panels.size()) + ",1";
    if (!f.title.empty()) s += " title " + gnuplot_quote(f.title) + " font ',14'";
    s += "\nset lmargin 14\n";  // the same left margin lines up the panels' time axes
  }
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    const PlotPanel& panel = f.panels[p];
    s += "\n# panel " + std::to_string(p + 1) + "\n";
    s += "unset logscale\nset autoscale\n";
    const std::string title = panel.title.empty() && !multi ? f.title : panel.title;
    s += "set title " + gnuplot_quote(title) + (title == f.title ? " font ',14'" : "") + "\n";
    s += "set xlabel " + gnuplot_quote(panel.xlabel) + "\n";
    s += "set ylabel " + gnuplot_quote(panel.ylabel) + "\n";
    for (const std::string& setting : panel.settings) s += setting + "\n";
    s += "plot";
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const PlotSeries& series = panel.series[i];
      s += i == 0 ? " " : ", \\\n     ";
      if (series.file.empty()) {
        s += "NaN with " + series.style + " title " + gnuplot_quote(series.title);
        continue;
      }
      s += gnuplot_quote(series.file) + " using " + series.using_spec + " with " + series.style + " title " +
           gnuplot_quote(series.title);
    }
    if (panel.series.empty()) s += " NaN notitle";
    s += "\n";
  }
  if (multi) s += "unset multiplot\n";
  s += "unset output\n";
  s += "}\n";
  return s;
}

int csv_column(const std::string& csv_path, std::string_view name) {
  std::ifstream in(csv_path);
  std::string header;
  if (!in || !std::getline(in, header)) throw InputError(csv_path + ": cannot read the header line");
  if (!header.empty() && header.back() == '\r') header.pop_back();
  int column = 1;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = header.find(',', start);
    if (header.substr(start, comma == std::string::npos ? std::string::npos : comma - start) == name) return column;
    if (comma == std::string::npos) break;
    start = comma + 1;
    ++column;
  }
  throw InputError(csv_path + ": no column '" + std::string(name) + "' in the header");
}

int csv_column(const std::string& csv_path, Column column) {
  return csv_column(csv_path, kBaseColumnNames[static_cast<std::size_t>(column)]);
}

Gnuplot::Gnuplot() : available_(program_exists("gnuplot")) {}

std::string Gnuplot::missing_message() {
  return "gnuplot is not on PATH, so no PNG was drawn; the gnuplot scripts (*.gp) were written: "
         "install it with `apt-get install gnuplot-nox` and run them, or rerun this command";
}

DrawResult Gnuplot::draw(const std::string& dir, const Figure& figure, const std::atomic<bool>* stop) const {
  fs::create_directories(dir);
  DrawResult result = paths_of(dir, figure);
  write_file_atomically(result.script, gnuplot_script(figure));
  if (!available_) return result;
  std::vector<std::string> args = {"gnuplot"};
  std::vector<std::pair<std::string, std::string>> outputs;  // temporary, final
  for (const char* format : kFigureFormats) {
    const std::string tmp_name = figure.name + "." + format + ".tmp";
    args.insert(args.end(), {"-e", output_variable(format) + "=" + gnuplot_quote(tmp_name)});
    outputs.emplace_back(dir + "/" + tmp_name, dir + "/" + figure.name + "." + format);
  }
  args.push_back(figure.name + ".gp");
  const ProcessResult run = run_program(args, dir, stop);
  bool complete = run.exit_code == 0;
  for (const auto& [tmp, final_path] : outputs) complete = complete && fs::exists(tmp) && fs::file_size(tmp) > 0;
  if (!complete) {
    std::error_code ignored;
    for (const auto& [tmp, final_path] : outputs) fs::remove(tmp, ignored);
    throw std::runtime_error("gnuplot failed on " + result.script + " (exit " + std::to_string(run.exit_code) +
                             "): " + first_error_line(run.err));
  }
  for (const auto& [tmp, final_path] : outputs) fs::rename(tmp, final_path);
  result.rendered = true;
  return result;
}

std::vector<DrawOutcome> Gnuplot::draw_all(const std::string& dir, const std::vector<Figure>& figures,
                                           unsigned jobs, const std::atomic<bool>* stop) const {
  std::vector<DrawOutcome> outcomes(figures.size());
  ProgressLine quiet("figures", figures.size(), false);
  // Each task catches its figure's error, so run_parallel never skips one.
  run_parallel(figures.size(), jobs, [&](std::size_t i) {
    DrawOutcome& o = outcomes[i];
    if (stop != nullptr && stop->load()) {
      o.result = paths_of(dir, figures[i]);
      o.error = "not drawn: interrupted";
      return;
    }
    try {
      o.result = draw(dir, figures[i], stop);
    } catch (const std::exception& e) {
      o.result = paths_of(dir, figures[i]);
      std::error_code ignored;
      for (const std::string* stale : {&o.result.png, &o.result.svg, &o.result.pdf}) {
        fs::remove(*stale, ignored);  // no stale picture of an earlier run
      }
      o.error = e.what();
    }
  }, quiet);
  return outcomes;
}

}  // namespace cartpole::analysis
