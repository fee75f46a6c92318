#pragma once
// Statistics of a sweep per controller: the "controllers" object of sweep.json.
//
// For each controller: count, ok, diverged, track_limit, invalid,
// completed_rate = ok / count (a stopped run, diverged or track_limit, fails;
// success_rate is its old name, kept for one release), settled_rate = ok rows
// that settled / count,
// never_settled (ok rows that never entered the settle band), and for each
// metric {n, median, p95, worst} (statistics.h: p95 is the type-7 95th
// percentile, worst the maximum, all metrics being "lower is better"):
//   - settling_time over ok, diverged and track_limit rows, a run that never
//     settles or stops counting as its duration (SweepRow::capped_settling_time);
//   - every other metric over ok rows that have it.
// settling_time_cvar_0.9: CVaR_0.9 of that capped settling time (the mean of
// the worst 10 % of runs). Statistics of an empty set are null.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cartpole/analysis/sweep_row.h"

namespace cartpole::analysis {

// `metrics` names the rows' metric values (it must contain settling_time).
[[nodiscard]] nlohmann::ordered_json summarize_controller(const std::vector<SweepRow>& rows,
                                                          const std::vector<std::string>& metrics,
                                                          const std::string& controller);
// One entry per controller, in the given order.
[[nodiscard]] nlohmann::ordered_json summarize_sweep(const std::vector<SweepRow>& rows,
                                                     const std::vector<std::string>& metrics,
                                                     const std::vector<std::string>& controllers);
// The definitions above, as text for sweep.json.
[[nodiscard]] nlohmann::ordered_json sweep_definitions();

}  // namespace cartpole::analysis
