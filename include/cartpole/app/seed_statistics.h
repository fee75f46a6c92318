#pragma once
// Statistics over seeds (compare --seeds N).
//
// Seed k of a scenario adds k to disturbance.seed and to sensor.seed (the
// streams of the disturbance's random terms and of the sensor noise); seed
// 0 is the scenario itself, so --seeds 1 is the comparison as it always was.
// Seed 0's runs stay in COMPARE_DIR/<controller>-<plant>/; seed k >= 1's in
// COMPARE_DIR/seeds/<k>/<controller>-<plant>/, the same layout.
//
// Per run and metric: the mean, the sample standard deviation and the 95 %
// Student-t interval of the mean (base/mean_interval.h) over the seeds. A
// run with a seed that stopped early has no statistics (its metrics would
// mix horizons): the tables say "stopped at t s (reason) on seed k"; a
// metric that has no value on some seeds (never settled) says on how many.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cartpole/app/claims.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {

inline constexpr std::size_t kMaxSeeds = 1000;  // --seeds at most

// Seed k of `scenario`.
[[nodiscard]] Scenario with_seed(Scenario scenario, std::size_t k);
// "seeds/<k>" for k >= 1, "" for seed 0: where seed k's run folders go.
[[nodiscard]] std::string seed_folder(std::size_t k);

// The paragraph above the tables: how many seeds, how seed k is derived,
// what a cell shows.
[[nodiscard]] std::string seed_statistics_note(std::size_t seeds);
// One cell of the tables: "0.412 ± 0.031 (0.39 .. 0.434)", "stopped at
// 0.85 s (track_limit) on seed 3", "none on 2 of 10 seeds" or "—".
[[nodiscard]] std::string seed_statistics_text(const std::vector<ClaimSeed>& seeds, MetricId id);
// report.md's cell: "0.412 ± 0.039", the mean ± half its 95 % interval
// (mean_interval.h), or what seed_statistics_text says instead of numbers.
[[nodiscard]] std::string seed_mean_text(const std::vector<ClaimSeed>& seeds, MetricId id);
// compare.json "statistics" of a run: {key: {n, mean, sd, ci95_lo, ci95_hi}
// or null}.
[[nodiscard]] nlohmann::ordered_json seed_statistics_json(const std::vector<ClaimSeed>& seeds);
// A markdown table, one row per metric (compare_order), one column per run.
[[nodiscard]] std::string seed_statistics_markdown(const std::vector<std::string>& columns,
                                                   const std::vector<std::vector<ClaimSeed>>& runs,
                                                   const std::vector<MetricId>& order);

}  // namespace cartpole
