#include "cartpole/sim/recording.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"

namespace cartpole {

namespace {

constexpr Range kNonZero{-kInfinity, kInfinity, true, true};

std::string where(const std::string& origin, std::size_t line) { return origin + ":" + std::to_string(line); }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  while (true) {
    const std::size_t comma = line.find(',');
    cells.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return cells;
    line.remove_prefix(comma + 1);
  }
}

// One mapped column: its index in the header and the key that names it.
struct Column {
  std::string_view key;   // e.g. "theta_column"
  std::string name;       // e.g. "angle"
  std::size_t index = 0;  // in the header
};

std::optional<Column> find_column(const std::vector<std::string_view>& header, std::string_view key,
                                  const std::string& name, const std::string& origin, std::size_t line,
                                  bool optional) {
  if (name.empty()) {
    if (optional) return std::nullopt;
    throw InputError(where(origin, line) + ": " + std::string(key) + " is empty; it must name a column");
  }
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return Column{key, name, i};
  }
  std::string have;
  for (std::string_view h : header) have += (have.empty() ? "" : ", ") + std::string(h);
  throw InputError(where(origin, line) + ": no column '" + name + "' (" + std::string(key) +
                   "); the header has: " + have);
}

double number(std::string_view cell, const Column& c, const std::string& origin, std::size_t line) {
  double value = 0.0;
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (first != last && *first == '+') ++first;
  const auto r = std::from_chars(first, last, value);
  if (cell.empty() || r.ec != std::errc() || r.ptr != last || !std::isfinite(value)) {
    throw InputError(where(origin, line) + ": column " + std::to_string(c.index + 1) + " '" + c.name +
                     "' is not a finite number: '" + std::string(cell) + "'");
  }
  return value;
}

// Central differences (one-sided at the ends) of `v` over `t`.
std::vector<double> differentiate(const std::vector<double>& t, const std::vector<double>& v) {
  const std::size_t n = t.size();
  std::vector<double> d(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1;
    const std::size_t b = k + 1 == n ? k : k + 1;
    d[k] = (v[b] - v[a]) / (t[b] - t[a]);
  }
  return d;
}

}  // namespace

void describe_params(RecordingFormat& f, ParamVisitor& v) {
  v.text("time_column", f.time_column);
  v.text("x_column", f.x_column);
  v.text("x_dot_column", f.x_dot_column);
  v.text("theta_column", f.theta_column);
  v.text("theta_dot_column", f.theta_dot_column);
  v.text("command_column", f.command_column);
  v.real("time_scale", f.time_scale, kPositive, "s per unit of the time column");
  v.real("x_scale", f.x_scale, kNonZero, "m per unit, negative when the column's x points left");
  v.real("theta_scale", f.theta_scale, kNonZero, "rad per unit, negative when the column's angle is clockwise");
  v.real("theta_zero", f.theta_zero, kAnyReal, "the angle column's value at upright, its units");
  v.real("command_scale", f.command_scale, kNonZero, "N per unit of the command column");
  v.real("max_gap", f.max_gap, kPositive, "s, the longest allowed interval between rows");
}

double wrap_angle(double theta) {
  const double two_pi = 2.0 * std::numbers::pi;
  double w = std::remainder(theta, two_pi);  // [-pi, pi]
  if (w <= -std::numbers::pi) w += two_pi;
  return w;
}

Recording read_recording(const std::string& path, const RecordingFormat& format) {
  return parse_recording(read_file(path, kMaxDataInputBytes), path, format);
}

Recording parse_recording(std::string_view text, const std::string& origin, const RecordingFormat& f) {
  Recording rec;
  rec.path = origin;
  std::vector<Column> columns;  // t, x, theta, command, then the rates given
  std::optional<Column> x_dot;
  std::optional<Column> theta_dot;
  std::size_t cells = 0;
  std::vector<double> x_raw;
  std::vector<double> theta_raw;
  std::vector<double> x_dot_raw;
  std::vector<double> theta_dot_raw;
  std::size_t line_number = 0;
  bool have_header = false;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = trim(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    ++line_number;
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> row = split(line);
    if (!have_header) {
      have_header = true;
      cells = row.size();
      columns.push_back(*find_column(row, "time_column", f.time_column, origin, line_number, false));
      columns.push_back(*find_column(row, "x_column", f.x_column, origin, line_number, false));
      columns.push_back(*find_column(row, "theta_column", f.theta_column, origin, line_number, false));
      columns.push_back(*find_column(row, "command_column", f.command_column, origin, line_number, false));
      x_dot = find_column(row, "x_dot_column", f.x_dot_column, origin, line_number, true);
      theta_dot = find_column(row, "theta_dot_column", f.theta_dot_column, origin, line_number, true);
      continue;
    }
    if (row.size() != cells) {
      throw InputError(where(origin, line_number) + ": " + std::to_string(row.size()) + " cells, the header has " +
                       std::to_string(cells));
    }
    const double t = f.time_scale * number(row[columns[0].index], columns[0], origin, line_number);
    if (!rec.t.empty()) {
      const double gap = t - rec.t.back();
      if (!(gap > 0.0)) {
        throw InputError(where(origin, line_number) + ": column " + std::to_string(columns[0].index + 1) + " '" +
                         columns[0].name + "': time " + format_number(t) + " s does not increase (previous row: " +
                         format_number(rec.t.back()) + " s)");
      }
      if (gap > f.max_gap) {
        throw InputError(where(origin, line_number) + ": column " + std::to_string(columns[0].index + 1) + " '" +
                         columns[0].name + "': a gap of " + format_printf("%.6g", gap) +
                         " s after the previous row is longer than max_gap = " + format_number(f.max_gap) + " s");
      }
    }
    rec.t.push_back(t);
    x_raw.push_back(f.x_scale * number(row[columns[1].index], columns[1], origin, line_number));
    theta_raw.push_back(f.theta_scale * (number(row[columns[2].index], columns[2], origin, line_number) - f.theta_zero));
    rec.command.push_back(f.command_scale * number(row[columns[3].index], columns[3], origin, line_number));
    if (x_dot) x_dot_raw.push_back(f.x_scale * number(row[x_dot->index], *x_dot, origin, line_number));
    if (theta_dot) {
      theta_dot_raw.push_back(f.theta_scale * number(row[theta_dot->index], *theta_dot, origin, line_number));
    }
    rec.line.push_back(line_number);
  }
  if (!have_header) throw InputError(origin + ": no header line (only comments or nothing)");
  if (rec.t.size() < 2) {
    throw InputError(origin + ": " + std::to_string(rec.t.size()) + " data rows; a recording needs at least 2");
  }
  if (!x_dot) x_dot_raw = differentiate(rec.t, x_raw);
  if (!theta_dot) {
    // Differentiate the unwrapped angle: a wrap between two rows is no jump.
    std::vector<double> unwrapped = theta_raw;
    for (std::size_t k = 1; k < unwrapped.size(); ++k) {
      unwrapped[k] = unwrapped[k - 1] + wrap_angle(theta_raw[k] - theta_raw[k - 1]);
    }
    theta_dot_raw = differentiate(rec.t, unwrapped);
  }
  rec.state.resize(rec.t.size());
  for (std::size_t k = 0; k < rec.t.size(); ++k) {
    rec.state[k] = CartPoleState{x_raw[k], x_dot_raw[k], wrap_angle(theta_raw[k]), theta_dot_raw[k]};
  }
  return rec;
}

}  // namespace cartpole
