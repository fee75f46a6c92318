#include "cartpole/analysis/sweep_row.h"

#include <algorithm>
#include <charconv>

#include "cartpole/analysis/sweep_spec.h"
#include "cartpole/base/errors.h"
#include "cartpole/sim/rollout.h"
#include "cartpole/base/number_format.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole::analysis {

namespace {

constexpr std::string_view kTail[] = {"stopped_at", "duration", "reason"};

std::string optional_field(const std::optional<double>& v) { return v ? format_number(*v) : std::string(); }

// A field is quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c == '\n' || c == '\r' ? ' ' : c;
  }
  return out + "\"";
}

// Splits one CSV line into fields, honouring double quotes.
std::vector<std::string> split_csv(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

double parse_number(const std::string& text, const std::string& where, std::string_view column) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) {
    throw InputError(where + ": column " + std::string(column) + " = '" + text + "' is not a number");
  }
  return v;
}

std::optional<double> parse_optional(const std::string& text, const std::string& where, std::string_view column) {
  if (text.empty()) return std::nullopt;
  return parse_number(text, where, column);
}

}  // namespace

std::vector<std::string> metric_names() {
  std::vector<std::string> names;
  for (const MetricInfo& m : metric_table()) names.emplace_back(m.key);
  return names;
}

std::size_t metric_index(const std::vector<std::string>& names, std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown metric '" + std::string(name) + "'; the metrics are " + list);
}

MetricValues metric_values(const Metrics& metrics) {
  MetricValues values;
  for (const MetricInfo& m : metric_table()) values.push_back(m.value(metrics));
  return values;
}

bool is_sweep_status(std::string_view status) {
  for (RolloutStatus s : {RolloutStatus::kOk, RolloutStatus::kDiverged, RolloutStatus::kTrackLimit,
                          RolloutStatus::kControllerError, RolloutStatus::kFell}) {
    if (status == to_string(s)) return true;
  }
  return status == kInvalidStatus;
}

std::optional<double> SweepRow::capped_settling_time(std::size_t settling) const {
  if (status == kInvalidStatus) return std::nullopt;
  if (status == "ok" && settling < metrics.size() && metrics[settling]) return std::min(*metrics[settling], duration);
  return duration;
}

// Appends ",<field>" (GCC 12 warns falsely on "," + std::string).
static void add_field(std::string& line, std::string_view field) {
  line += ',';
  line += field;
}

std::string sweep_csv_header(const SweepColumns& c) {
  std::string line = "index,controller";
  for (const std::string& k : c.keys) add_field(line, k);
  add_field(line, "status");
  for (const std::string& m : c.metrics) add_field(line, m);
  for (std::string_view t : kTail) add_field(line, t);
  return line;
}

std::string sweep_csv_line(const SweepRow& row) {
  std::string line = std::to_string(row.index);
  add_field(line, csv_field(row.controller));
  for (double v : row.parameters) add_field(line, format_number(v));
  add_field(line, row.status);
  for (const std::optional<double>& v : row.metrics) add_field(line, optional_field(v));
  add_field(line, optional_field(row.stopped_at));
  add_field(line, format_number(row.duration));
  add_field(line, csv_field(row.reason));
  return line;
}

SweepColumns parse_sweep_csv_header(std::string_view line, const std::string& where) {
  const std::vector<std::string> f = split_csv(line);
  const auto status = std::find(f.begin(), f.end(), "status");
  if (f.size() < 6 || f[0] != "index" || f[1] != "controller" || status == f.end() ||
      f.end() - status < 4) {
    throw InputError(where + ": not a sweep.csv header");
  }
  SweepColumns c;
  c.keys.assign(f.begin() + 2, status);
  c.metrics.assign(status + 1, f.end() - 3);
  if (sweep_csv_header(c) != line) throw InputError(where + ": not a sweep.csv header");
  return c;
}

SweepRow parse_sweep_csv_line(std::string_view line, const SweepColumns& c, const std::string& where) {
  const std::vector<std::string> f = split_csv(line);
  const std::size_t expected = 3 + c.keys.size() + c.metrics.size() + 3;
  if (f.size() != expected) {
    throw InputError(where + ": expected " + std::to_string(expected) + " fields, got " + std::to_string(f.size()));
  }
  SweepRow row;
  std::size_t i = 0;
  const std::string& index_text = f[i++];
  const auto r = std::from_chars(index_text.data(), index_text.data() + index_text.size(), row.index);
  if (index_text.empty() || r.ec != std::errc() || r.ptr != index_text.data() + index_text.size()) {
    throw InputError(where + ": index '" + index_text + "' is not a whole number");
  }
  row.controller = f[i++];
  for (const std::string& key : c.keys) row.parameters.push_back(parse_number(f[i++], where, key));
  row.status = f[i++];
  if (!is_sweep_status(row.status)) {
    throw InputError(where + ": status '" + row.status + "' must be ok, fell, diverged, track_limit, controller_error or invalid");
  }
  for (const std::string& m : c.metrics) row.metrics.push_back(parse_optional(f[i++], where, m));
  row.stopped_at = parse_optional(f[i++], where, "stopped_at");
  row.duration = parse_number(f[i++], where, "duration");
  row.reason = f[i++];
  return row;
}

}  // namespace cartpole::analysis
