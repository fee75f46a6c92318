#pragma once
// A comparison as the figures, the report and the renderer take it: built
// from the runs in memory by the compare command (compare_set), or read back
// from the folder it wrote (read_compare_set, for `cartpole plot` and the
// report of an existing folder):
//   COMPARE_DIR/compare.json          runs, divergence (see compare.h)
//   COMPARE_DIR/<controller>-<plant>/ trajectory.csv, summary.json, scenario.toml
// Works with whatever controllers and plants are present; a run whose folder
// or trajectory.csv is missing is kept with has_trajectory = false. The
// trajectories stay on disk (the figures read them a block at a time).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/app/claims_output.h"
#include "cartpole/app/compare.h"
#include "cartpole/app/controller_label.h"
#include "cartpole/app/run_output.h"
#include "cartpole/base/run_folder.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole::analysis {

// What a run's scenario.toml says about how to draw it (parsed against the
// built-in registry; the defaults below when it is absent or does not parse).
struct RunScenarioInfo {
  bool known = false;                    // scenario.toml parsed
  std::string reference_label = "θ_d";   // "θ_d (34)" for the paper's reference (ReferenceEntry::label)
  std::string disturbance_kind = "paper";  // disturbance.kind: "(33)" labels only for "paper"
  bool has_cart = true;                  // the plant has a cart (PlantEntry::has_cart)
  double u_max = 0.0;                    // actuator.u_max [N]; 0 = no saturation
  double track_half_length = 0.0;        // track.half_length [m]; 0 = endless
};

// The figure label of a reference label: "theta_d (34)" -> "θ_d (34)".
[[nodiscard]] std::string reference_display_label(const std::string& label);
// What a run's scenario says about how to draw it.
[[nodiscard]] RunScenarioInfo run_scenario_info(const Scenario& scenario);
// RUN_DIR/scenario.toml parsed against the built-in registry; none when it
// is absent or does not parse.
[[nodiscard]] std::optional<Scenario> read_run_scenario(const std::string& run_dir);

struct CompareRunEntry {
  std::string controller;  // "aftsmc-do", ...
  std::string plant;       // "paper", "exact", "bullet", ...
  std::string dir;         // as in compare.json (relative to COMPARE_DIR unless absolute)
  std::string status;      // "ok", "diverged", ...
  std::optional<double> stopped_at;  // [s], a run that did not last its duration
  bool has_metrics = false;          // compare.json records its metrics
  RecordedMetrics metrics;              // summary.json's "metrics"
  std::optional<double> settle_band;  // [rad], the setting beside them
  std::optional<double> horizon;      // [s]
  // The controller's parameters as summary.json records them; none when its
  // summary.json is absent or has no "gains".
  std::optional<std::vector<GainValue>> gains;
  // The controller summary.json names ("controller": the registered name, which
  // the label may differ from, or "python:<Class>"); none without one.
  std::optional<std::string> recorded_controller;
  std::string run_dir;     // COMPARE_DIR/dir (or dir when absolute)
  bool has_trajectory = false;
  bool has_scenario_file = false;  // run_dir/scenario.toml exists
  std::optional<Scenario> scenario;  // as run; none when scenario.toml is absent or does not parse
  RunScenarioInfo info;    // from the scenario; the defaults without one
  // Every seed's record, seed 0 (this run) first, when the comparison ran
  // more than one seed (compare.json "seeds"); else empty.
  std::vector<ClaimSeed> seeds;

  [[nodiscard]] std::string trajectory_path() const { return run_file_path(run_dir, RunFile::kTrajectory); }
};

// One model-vs-engine pair of compare.json "divergence".
struct ComparePair {
  std::string controller;
  std::string reference_plant;  // the model side, e.g. "paper"
  std::string engine_plant;     // e.g. "bullet"
  std::optional<RunDivergence> divergence;  // none for a pair derived where compare.json lists none
};

struct CompareSet {
  std::string dir;                       // COMPARE_DIR
  std::string scenario = "(unnamed scenario)";  // compare.json "scenario": the scenario file compared
  std::optional<std::uint64_t> seed;     // compare.json "seed"
  std::size_t seeds = 1;                 // seeds per run (compare --seeds)
  std::optional<ClaimsSection> claims;   // compare.json "claims": the claims judged; none without
  std::vector<std::string> controllers;  // in compare.json order
  std::vector<std::string> plants;
  std::vector<CompareRunEntry> runs;
  std::vector<ComparePair> pairs;        // "divergence", or paper vs bullet when it is absent

  // The run of (controller, plant), or nullptr.
  [[nodiscard]] const CompareRunEntry* find(const std::string& controller, const std::string& plant) const;
};

// The set of a comparison just run (its folder spec.out_dir written).
[[nodiscard]] CompareSet compare_set(const CompareSpec& spec, const CompareResult& result);
// The set of a compare folder on disk. Throws InputError naming compare.json
// when it is missing or malformed.
[[nodiscard]] CompareSet read_compare_set(const std::string& compare_dir);

// A controller's line colour ('#rrggbb'): AFTSMC-DO blue, AFOTVSMC red,
// others from a palette by `order`.
[[nodiscard]] std::string controller_colour(const std::string& controller, std::size_t order);
// "paper model (32)", "Bullet engine", ...: a plant's name for titles.
[[nodiscard]] std::string plant_label(const std::string& plant);

}  // namespace cartpole::analysis
