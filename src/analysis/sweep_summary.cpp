#include "cartpole/analysis/sweep_summary.h"

#include <nlohmann/json.hpp>
#include <algorithm>

#include "cartpole/analysis/statistics.h"
#include "cartpole/sim/metric_table.h"
#include "cartpole/sim/rollout.h"

namespace cartpole::analysis {

namespace {

// The worst value: the largest of a lower-is-better metric, else the smallest.
nlohmann::ordered_json stats_of(const std::vector<double>& values, const std::string& name) {
  nlohmann::ordered_json j;
  j["n"] = values.size();
  if (values.empty()) {
    j["median"] = nullptr;
    j["p95"] = nullptr;
    j["worst"] = nullptr;
  } else {
    j["median"] = median(values);
    j["p95"] = percentile(values, 0.95);
    const MetricInfo* info = find_metric(name);
    j["worst"] = info == nullptr || info->lower_is_better ? *std::max_element(values.begin(), values.end())
                                                          : *std::min_element(values.begin(), values.end());
  }
  return j;
}

}  // namespace

nlohmann::ordered_json summarize_controller(const std::vector<SweepRow>& rows, const std::vector<std::string>& names,
                                            const std::string& controller) {
  std::size_t count = 0, ok = 0, fell = 0, diverged = 0, track_limit = 0, invalid = 0, never_settled = 0;
  const std::size_t settling = metric_index(names, metric_key(MetricId::kSettlingTime));
  std::vector<std::vector<double>> values(names.size());
  for (const SweepRow& row : rows) {
    if (row.controller != controller) continue;
    ++count;
    if (row.status == "ok") ++ok;
    if (row.status == "fell") ++fell;
    if (row.status == "diverged") ++diverged;
    if (row.status == "track_limit") ++track_limit;
    if (row.status == kInvalidStatus) ++invalid;
    if (row.status == "ok" && !row.metrics[settling]) ++never_settled;
    if (const auto t = row.capped_settling_time(settling)) values[settling].push_back(*t);
    // A fallen run lasted its duration: its metrics are those of a completed run.
    if (!lasted_its_duration(row.status)) continue;
    for (std::size_t m = 0; m < names.size() && m < row.metrics.size(); ++m) {
      if (m != settling && row.metrics[m]) values[m].push_back(*row.metrics[m]);
    }
  }
  nlohmann::ordered_json j;
  j["count"] = count;
  j["ok"] = ok;
  j["fell"] = fell;
  j["diverged"] = diverged;
  j["track_limit"] = track_limit;
  j["invalid"] = invalid;
  const auto rate = [count](std::size_t n) {
    return count == 0 ? nlohmann::ordered_json(nullptr)
                      : nlohmann::ordered_json(static_cast<double>(n) / static_cast<double>(count));
  };
  j["completed_rate"] = rate(ok + fell);
  j["settled_rate"] = rate(ok - never_settled);
  j["success_rate"] = rate(ok + fell);  // the old name of completed_rate, kept for one release
  j["never_settled"] = never_settled;
  j["settling_time_cvar_0.9"] = values[settling].empty() ? nlohmann::ordered_json(nullptr)
                                                          : nlohmann::ordered_json(cvar_upper(values[settling], 0.9));
  nlohmann::ordered_json metrics;
  for (std::size_t m = 0; m < names.size(); ++m) metrics[names[m]] = stats_of(values[m], names[m]);
  j["metrics"] = metrics;
  return j;
}

nlohmann::ordered_json summarize_sweep(const std::vector<SweepRow>& rows, const std::vector<std::string>& metrics,
                                       const std::vector<std::string>& controllers) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const std::string& c : controllers) j[c] = summarize_controller(rows, metrics, c);
  return j;
}

nlohmann::ordered_json sweep_definitions() {
  return {
      {"index", "rollout i = c * points + p: controller c (spec order), point p = g * samples + k "
                "(grid point g, last axis fastest; random sample k)"},
      {"random", "sample k draws from mt19937_64 seeded splitmix64(seed + 0x9E3779B97F4A7C15 (k + 1)), "
                 "uniform = top 53 bits, normal = Box-Muller; the same draws for every grid point and controller"},
      {"status", "ok; fell (the rollout lasted its duration with the pole lost by its task's measure); "
                 "diverged (the rollout stopped: state not finite or |u| too large, see stopped_at); "
                 "track_limit (the rollout stopped: the cart left the track, see stopped_at); "
                 "controller_error (the controller threw, see reason); invalid (values rejected by the schema)"},
      {"completed_rate", "(ok + fell) / count: the rollout ran its whole duration"},
      {"settled_rate", "(ok rows whose |e1| entered the settle band for good) / count"},
      {"success_rate", "deprecated alias of completed_rate, removed in the next release"},
      {"median", "type-7 percentile at 0.5 (linear interpolation between closest ranks)"},
      {"p95", "type-7 percentile at 0.95"},
      {"worst", "maximum of a lower-is-better metric, minimum of the others (metric_table lower_is_better)"},
      {metric_key(MetricId::kSettlingTime), "over every valid row; never settled or stopped counts as "
                        "the run's duration"},
      {"other metrics", "over ok and fell rows (those that lasted their duration)"},
      {"settling_time_cvar_0.9", "mean of the worst 10 % of capped settling times (Rockafellar-Uryasev CVaR)"},
  };
}

}  // namespace cartpole::analysis
