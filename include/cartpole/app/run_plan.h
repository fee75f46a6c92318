#pragma once
// A scenario compiled for running: validated, its truth resolved from the
// URDF, and everything a run derives from it computed once. compile() is the
// only caller of validate_scenario and resolve_truth on the way to a run;
// every command (run, compare, sweep, audit, linearize, fixed-time) and the
// Python module compile once per variant and run the plan (run_scenario.h).
//
//   Scenario --compile--> RunPlan --run_plan--> RunOutcome --> run folder

#include <string>

#include "cartpole/control/controller_entry.h"
#include "cartpole/plant/truth.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/rollout.h"

namespace cartpole {

struct RunPlan {
  Scenario scenario;       // validated, truth resolved: what runs and what scenario.toml holds
  RolloutConfig rollout;   // the loop's configuration; rollout.nominal is context.model
  // What the controller is checked and built with: the nominal model, built once.
  ControllerContext context{NominalModel{NominalKind::kPaper, CartPoleParams{}}, 0.0, {}};
  TruthSpec plant_truth;   // the truth the plant is built with: the track's end stops included
  std::string toml;        // to_toml(scenario): the run folder's scenario.toml
  std::string hash;        // FNV-1a 64 of toml: summary.json's provenance.scenario_hash
  // The selected components' registry entries (the registry outlives the plan: scenario holds it).
  const ControllerEntry* controller = nullptr;
  const PlantEntry* plant = nullptr;
  const ReferenceEntry* reference = nullptr;
  const DisturbanceEntry* disturbance = nullptr;
};

// Validates `scenario` (messages name `origin`), resolves its truth (reads
// the URDF when a value is left to it) and derives the rest. Throws InputError.
[[nodiscard]] RunPlan compile(const Scenario& scenario, const std::string& origin);
// A variant of a compiled plan (another controller, plant or parameter
// value, made from base.scenario): validated and its truth checked, the URDF
// read again only if the variant names another file.
[[nodiscard]] RunPlan compile(const RunPlan& base, const Scenario& variant, const std::string& origin);

// compile(base, variant, origin) in two halves, for a sweep, which checks
// every variant it will run before the first runs and compiles each when it
// runs, keeping none: check_variant throws what that compile would throw and
// derives nothing; compile_checked compiles a variant check_variant accepted
// without validating it again.
void check_variant(const RunPlan& base, const Scenario& variant, const std::string& origin);
[[nodiscard]] RunPlan compile_checked(const RunPlan& base, const Scenario& variant);

}  // namespace cartpole
