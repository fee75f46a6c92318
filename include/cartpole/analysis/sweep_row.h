#pragma once
// One rollout of a sweep as a row of sweep.csv:
//   index, controller, <parameter keys...>, status, <metrics...>, stopped_at, duration, reason
// status is a rollout status (to_string(RolloutStatus): "ok"; "diverged" or
// "track_limit", the rollout stopped itself, see stopped_at and reason) or
// "invalid" (a parameter value was outside its key's range in the scenario
// schema; reason says why, no metrics). A missing value is an empty field.
// Numbers are written as the shortest decimal that parses back to the same
// double, so a row read back equals the row written, bit for bit.
//
// The metrics are those of the metric table (sim/metric_table.h), in its
// order: summary.json's, without settle_band and horizon (settings, not
// results); all are "lower is better".

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cartpole/sim/metrics.h"

namespace cartpole::analysis {

// The metric keys of this build (the metric table's).
[[nodiscard]] std::vector<std::string> metric_names();
// Index of `name` in `names`; throws InputError listing them if absent.
[[nodiscard]] std::size_t metric_index(const std::vector<std::string>& names, std::string_view name);

// The status of a row whose values the schema rejected.
inline constexpr std::string_view kInvalidStatus = "invalid";
// Whether `status` is one a sweep.csv row may have: a rollout status or "invalid".
[[nodiscard]] bool is_sweep_status(std::string_view status);

using MetricValues = std::vector<std::optional<double>>;
// A run's metrics in the table's order (empty where one does not apply).
[[nodiscard]] MetricValues metric_values(const Metrics& metrics);

struct SweepRow {
  std::size_t index = 0;           // rollout index in the whole (unsharded) sweep
  std::string controller;          // "aftsmc-do", ...
  std::vector<double> parameters;  // in the sweep's key order
  std::string status;              // ok | diverged | track_limit | invalid
  MetricValues metrics;            // in the sweep's metric order; empty values for invalid rows
  std::optional<double> stopped_at;  // [s], diverged and track_limit rows
  double duration = 0.0;           // planned run length sim.duration [s]
  std::string reason;              // why it stopped or was invalid

  // Settling time (metrics[settling]) with "never settled" and a stopped run
  // (diverged, track_limit) counted as the run's duration [s]; empty for
  // invalid rows.
  [[nodiscard]] std::optional<double> capped_settling_time(std::size_t settling) const;
};

// Column layout of a sweep.csv.
struct SweepColumns {
  std::vector<std::string> keys;     // parameter keys
  std::vector<std::string> metrics;  // metric names
};

// The header line (no newline).
[[nodiscard]] std::string sweep_csv_header(const SweepColumns& columns);
// One CSV line (no newline).
[[nodiscard]] std::string sweep_csv_line(const SweepRow& row);
// Parses a header line; throws InputError naming `where` if it is not one.
[[nodiscard]] SweepColumns parse_sweep_csv_header(std::string_view line, const std::string& where);
// Parses a line written by sweep_csv_line. Throws InputError naming `where` (file:line).
[[nodiscard]] SweepRow parse_sweep_csv_line(std::string_view line, const SweepColumns& columns,
                                            const std::string& where);

}  // namespace cartpole::analysis
