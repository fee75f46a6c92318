#include "options_note.h"

#include <filesystem>

#include "cartpole/analysis/scenario_diff.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/base/errors.h"

namespace cartpole::cli {

std::string options_note(const std::string& run_dir) {
  const std::string path = (std::filesystem::path(run_dir) / "scenario.toml").string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return {};
  Scenario scenario = default_scenario();
  try {
    scenario = load_builtin_scenario(path);
  } catch (const InputError&) {
    return {};  // the run's own trajectory still renders; only the note is lost
  }
  // The run's scenario.toml holds the truth resolved from the URDF: so must the defaults.
  const Scenario defaults = compile(default_scenario(), "defaults").scenario;
  std::string note;
  for (const analysis::KeyDifference& d : analysis::scenario_difference(scenario, defaults)) {
    const bool shown = d.key.rfind("truth.", 0) == 0 || d.key.rfind("actuator.", 0) == 0 ||
                       d.key.rfind("sensor.", 0) == 0 || d.key.rfind("track.", 0) == 0;
    if (!shown || d.key.rfind("sensor.seed", 0) == 0) continue;
    if (!note.empty()) note += ", ";
    note += d.key + " = " + d.value;
    const std::string unit = d.unit.substr(0, d.unit.find(','));  // "N, 0 = no saturation" -> "N"
    if (!unit.empty()) note += " " + unit;
  }
  return note;
}

}  // namespace cartpole::cli
