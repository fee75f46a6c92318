#pragma once
// The metrics of one run, each declared once: its key (summary.json's
// "metrics" object, a sweep.csv column, compare.json, --metric NAME), its
// unit, what it means, whether lower is better, how it is computed and when
// it has a value. Everything that names a metric reads this table: the run
// summary, sweeps and their plots, compare's tables, the report, the paper's
// claims, the audit and the Python module (cartpole_smc.metric_table()).
// Adding a metric is one entry here and its computation in metrics.cpp.

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "cartpole/sim/metrics.h"

namespace cartpole {

// One per entry of metric_table(), in its order.
enum class MetricId : std::size_t {
  kIae,
  kIse,
  kItae,
  kSettlingTime,
  kRmsE1Tail,
  kMaxAbsE1Tail,
  kMaxAbsU,
  kUEnergy,
  kUTotalVariation,
  kDeltaRmsError,
  kLumpedDeltaRmsError,
  kMaxAbsX,
  kFinalAbsX,
  kTrackMargin,
  kEndStopImpacts,
  kMaxImpactSpeed,
  kTimeToFall,
  kUprightFraction,
};

struct MetricInfo {
  MetricId id;
  const char* key;        // e.g. settling_time
  const char* unit;       // e.g. s
  const char* meaning;    // one line
  bool lower_is_better;
  const char* computed;   // how, from the trajectory (metrics.h)
  const char* applies;    // when it has a value (else null / an empty field)
  // The value of a run's metrics; empty where the metric does not apply.
  std::optional<double> (*value)(const Metrics&);
};

// Every metric, in summary.json order.
[[nodiscard]] std::span<const MetricInfo> metric_table();
[[nodiscard]] const MetricInfo& metric_info(MetricId id);
// The key of a metric.
[[nodiscard]] inline const char* metric_key(MetricId id) { return metric_info(id).key; }
// The entry with this key, or null.
[[nodiscard]] const MetricInfo* find_metric(std::string_view key);

// A run's metrics as summary.json's "metrics" object records them, one per
// entry of the table: a finite value or none (JSON null: a metric that does
// not apply, a tail never reached, a value that was not finite). What
// compare, the report, the claims and the audit read, whether the run is in
// memory or its folder was read back.
class RecordedMetrics {
 public:
  RecordedMetrics();  // every metric none
  explicit RecordedMetrics(const Metrics& metrics);
  [[nodiscard]] std::optional<double> operator[](MetricId id) const { return values_[static_cast<std::size_t>(id)]; }
  void set(MetricId id, std::optional<double> value);

 private:
  std::vector<std::optional<double>> values_;
};

}  // namespace cartpole
