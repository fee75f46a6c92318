#pragma once
// compare: every (controller, plant) pair of a scenario with the same seed,
// each run in its own sub-folder "<label>-<plant>/", plus compare.json
// and compare.md with the metrics side by side and, per controller, the
// model-vs-engine divergence (max |theta_a - theta_b|, max |x_a - x_b| where
// both plants have a cart, and the metric deltas b - a).

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/claims.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole {

// One controller of a comparison. `label` names its run folders and its
// runs in compare.json (and so in the report and the figures). It is either
// registered (`name`, in the base scenario's registry) or built outside the
// registry (`outside`, e.g. written in Python): its runs are then compiled on
// the base's registry with that entry added (app/outside_controllers.h), so
// that the registered controllers' runs are exactly the CLI's.
struct CompareController {
  std::string label;
  std::string name;
  std::optional<ControllerEntry> outside;
  // A registered controller under its own name, as the CLI lists them.
  explicit CompareController(std::string registered) : label(registered), name(std::move(registered)) {}
  CompareController(std::string label_, std::string name_) : label(std::move(label_)), name(std::move(name_)) {}
  CompareController(std::string label_, ControllerEntry entry)
      : label(std::move(label_)), name(entry.name), outside(std::move(entry)) {}
};

struct CompareSpec {
  std::string scenario_path;                 // for the record
  RunPlan base;                              // the scenario, overrides applied, compiled
  std::vector<CompareController> controllers;
  std::vector<std::string> plants;
  std::string out_dir;
  const std::atomic<bool>* stop = nullptr;  // stop token (may be null)
  // Called after each run with (runs done, runs in all); may be empty.
  std::function<void(std::size_t, std::size_t)> on_run;
  // Seeds per run (seed_statistics.h: seed k adds k to disturbance.seed and
  // sensor.seed; seed k >= 1 runs in seeds/<k>/<label>-<plant>/).
  std::size_t seeds = 1;
  // Judged on the runs (claims.h) into compare.json "claims" and compare.md;
  // none: no claims section.
  std::optional<ClaimSet> claims;
};

// One model-vs-engine pair of compare.json "divergence": the same
// controller on a model plant and on the engine plant.
struct RunDivergence {
  std::string controller;
  std::string reference_plant;  // the model side, e.g. "paper"
  std::string engine_plant;     // e.g. "bullet"
  // max |a - b| over the rows both runs have; none for a column either lacks.
  std::optional<double> max_abs_theta_diff;  // [rad]
  std::optional<double> max_abs_x_diff;      // [m]
  std::optional<double> max_abs_u_diff;      // [N]
  RecordedMetrics metric_deltas;  // engine minus model; none where either has no value
};

struct CompareResult {
  // Controller-major, in spec order. Each run's rows streamed into its
  // folder, so result.trajectory is empty: memory does not grow with the
  // duration.
  std::vector<RunOutcome> runs;
  std::vector<std::string> labels;        // each run's controller label (spec.controllers)
  std::vector<std::string> run_dirs;      // each run's folder, relative to spec.out_dir
  std::vector<RunDivergence> divergence;  // per controller, every other plant against the engine
  // Per run (as runs), its runs of seeds 1 .. spec.seeds - 1 (seed 0 is the
  // run itself; their folders under seeds/<k>/), and every seed's record
  // for the statistics and the claims, seed 0 first.
  std::vector<std::vector<RunOutcome>> seed_runs;
  std::vector<std::vector<ClaimSeed>> seeds;
  std::vector<ClaimOutcome> claims;  // spec.claims judged
  bool all_ok = true;
  bool interrupted = false;  // stopped: compare.json has "status": "interrupted"
};

// Divergence between two runs of the controller `label` on different plants,
// their trajectory.csv files read a block at a time in lockstep.
[[nodiscard]] RunDivergence run_divergence(const std::string& label, const RunOutcome& reference,
                                           const std::string& reference_csv, const RunOutcome& engine,
                                           const std::string& engine_csv);
// Throws InputError, before any folder exists, for what run_compare refuses:
// a label or plant listed twice, none of either, seeds outside [1,
// kMaxSeeds], claims naming a controller label or plant not compared.
void check_compare_spec(const CompareSpec& spec);
// Runs (check_compare_spec first), writes every run folder, compare.json and compare.md (with the
// statistics over seeds and the claims' verdicts where there are any).
[[nodiscard]] CompareResult run_compare(const CompareSpec& spec);
// compare.json's document and compare.md's text of a comparison.
[[nodiscard]] nlohmann::ordered_json compare_json(const CompareSpec& spec, const CompareResult& result);
[[nodiscard]] std::string compare_markdown(const CompareSpec& spec, const CompareResult& result);
// compare.json and compare.md list the settling time first, then the other
// metrics in the table's order.
[[nodiscard]] std::vector<MetricId> compare_metric_order();

}  // namespace cartpole
