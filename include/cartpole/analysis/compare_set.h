#pragma once
// Reads the folder the compare command writes:
//   COMPARE_DIR/compare.json          runs, divergence (see compare.h)
//   COMPARE_DIR/<controller>-<plant>/ trajectory.csv, summary.json, scenario.toml
// Works with whatever controllers and plants are present; a run whose folder
// or trajectory.csv is missing is kept with has_trajectory = false.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cartpole/app/controller_label.h"
#include "cartpole/base/run_folder.h"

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
// Reads RUN_DIR/scenario.toml; defaults when absent or not parsable.
[[nodiscard]] RunScenarioInfo read_run_scenario_info(const std::string& run_dir);

struct CompareRunEntry {
  std::string controller;  // "aftsmc-do", ...
  std::string plant;       // "paper", "exact", "bullet", ...
  std::string dir;         // as in compare.json (relative to COMPARE_DIR unless absolute)
  std::string status;      // "ok", "diverged", ...
  std::optional<double> stopped_at;  // [s], a run that did not last its duration
  nlohmann::ordered_json metrics;  // as in summary.json; null when absent
  std::string run_dir;     // COMPARE_DIR/dir (or dir when absolute)
  bool has_trajectory = false;
  RunScenarioInfo info;    // from run_dir/scenario.toml

  [[nodiscard]] std::string trajectory_path() const { return run_file_path(run_dir, RunFile::kTrajectory); }
};

// One model-vs-engine pair of compare.json "divergence".
struct ComparePair {
  std::string controller;
  std::string reference_plant;  // the model side, e.g. "paper"
  std::string engine_plant;     // e.g. "bullet"
  nlohmann::ordered_json entry; // the divergence object (null when derived)
};

struct CompareSet {
  std::string dir;                       // COMPARE_DIR
  nlohmann::ordered_json document;       // compare.json
  std::vector<std::string> controllers;  // in compare.json order
  std::vector<std::string> plants;
  std::vector<CompareRunEntry> runs;
  std::vector<ComparePair> pairs;        // "divergence", or paper vs bullet when it is absent

  // The run of (controller, plant), or nullptr.
  [[nodiscard]] const CompareRunEntry* find(const std::string& controller, const std::string& plant) const;
};

// Throws InputError naming compare.json when it is missing or malformed.
[[nodiscard]] CompareSet read_compare_set(const std::string& compare_dir);

// A controller's line colour ('#rrggbb'): AFTSMC-DO blue, AFOTVSMC red,
// others from a palette by `order`.
[[nodiscard]] std::string controller_colour(const std::string& controller, std::size_t order);
// "paper model (32)", "Bullet engine", ...: a plant's name for titles.
[[nodiscard]] std::string plant_label(const std::string& plant);

}  // namespace cartpole::analysis
