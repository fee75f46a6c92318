#include "cartpole/analysis/compare_set.h"

#include <nlohmann/json.hpp>
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/json_text.h"
#include "cartpole/app/outside_controllers.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"

namespace cartpole::analysis {

namespace {

namespace fs = std::filesystem;

std::string string_or(const nlohmann::ordered_json& j, const char* key, const std::string& fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

std::string reference_display_label(const std::string& label) {
  std::string out = label.empty() ? std::string("theta_d") : label;
  const auto at = out.find("theta");
  if (at != std::string::npos) out.replace(at, 5, "θ");
  return out;
}

RunScenarioInfo read_run_scenario_info(const std::string& run_dir) {
  RunScenarioInfo info;
  const std::string path = run_file_path(run_dir, RunFile::kScenario);
  if (!fs::is_regular_file(path)) return info;
  try {
    const Scenario s = parse_run_scenario(read_file(path), path);
    info.known = true;
    info.reference_label = reference_display_label(s.reference_entry().label);
    info.has_cart = s.plant_entry().has_cart;
    info.disturbance_kind = s.disturbance.name;
    info.u_max = s.actuator.u_max;
    info.track_half_length = s.track.half_length;
  } catch (const InputError&) {
    info.known = false;
  }
  return info;
}

const CompareRunEntry* CompareSet::find(const std::string& controller, const std::string& plant) const {
  for (const CompareRunEntry& r : runs) {
    if (r.controller == controller && r.plant == plant) return &r;
  }
  return nullptr;
}

CompareSet read_compare_set(const std::string& compare_dir) {
  const std::string path = compare_dir + "/compare.json";
  CompareSet set;
  set.dir = compare_dir;
  try {
    set.document = parse_ordered_json(read_file(path));
    for (const auto& run : set.document.at("runs")) {
      CompareRunEntry e;
      e.controller = run.at("controller").get<std::string>();
      e.plant = run.at("plant").get<std::string>();
      e.dir = string_or(run, "dir", e.controller + "-" + e.plant);
      e.status = string_or(run, "status", "unknown");
      if (run.contains("stopped_at") && run["stopped_at"].is_number()) e.stopped_at = run["stopped_at"].get<double>();
      e.metrics = run.contains("metrics") ? run.at("metrics") : nlohmann::ordered_json(nullptr);
      e.run_dir = fs::path(e.dir).is_absolute() ? e.dir : compare_dir + "/" + e.dir;
      e.has_trajectory = fs::is_regular_file(e.trajectory_path());
      e.info = read_run_scenario_info(e.run_dir);
      if (!contains(set.controllers, e.controller)) set.controllers.push_back(e.controller);
      if (!contains(set.plants, e.plant)) set.plants.push_back(e.plant);
      set.runs.push_back(std::move(e));
    }
    // Listed order wins where compare.json gives it.
    if (set.document.contains("controllers")) {
      std::vector<std::string> ordered;
      for (const auto& c : set.document["controllers"]) {
        if (contains(set.controllers, c.get<std::string>())) ordered.push_back(c.get<std::string>());
      }
      for (const std::string& c : set.controllers) if (!contains(ordered, c)) ordered.push_back(c);
      set.controllers = ordered;
    }
    if (set.document.contains("plants")) {
      std::vector<std::string> ordered;
      for (const auto& p : set.document["plants"]) {
        if (contains(set.plants, p.get<std::string>())) ordered.push_back(p.get<std::string>());
      }
      for (const std::string& p : set.plants) if (!contains(ordered, p)) ordered.push_back(p);
      set.plants = ordered;
    }
    if (set.document.contains("divergence") && set.document["divergence"].is_array()) {
      for (const auto& d : set.document["divergence"]) {
        set.pairs.push_back(ComparePair{d.at("controller").get<std::string>(),
                                        d.at("reference_plant").get<std::string>(),
                                        d.at("engine_plant").get<std::string>(), d});
      }
    } else {
      // A compare.json without divergence: every model plant against the
      // ground truth the registry names.
      const Registry& registry = *builtin_registry();
      for (const PlantEntry& engine : registry.plants.entries()) {
        if (!engine.ground_truth) continue;
        for (const std::string& c : set.controllers) {
          for (const std::string& p : set.plants) {
            if (p != engine.name && set.find(c, p) && set.find(c, engine.name)) {
              set.pairs.push_back(ComparePair{c, p, engine.name, nullptr});
            }
          }
        }
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not a compare.json: " + e.what());
  }
  return set;
}

std::string controller_colour(const std::string& controller, std::size_t order) {
  // A registered controller keeps its colour in every figure: the palette
  // entry of its place in the registry; others take theirs in plot order.
  static constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b",
                                             "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#ff7f0e"};
  constexpr std::size_t n = sizeof kPalette / sizeof kPalette[0];
  const std::size_t index = builtin_registry()->controllers.index_of(controller);
  return kPalette[(index != ComponentList<ControllerEntry>::npos ? index : order) % n];
}

std::string plant_label(const std::string& plant) {
  const Registry& registry = *builtin_registry();
  const std::size_t index = registry.plants.index_of(plant);
  return index != ComponentList<PlantEntry>::npos ? registry.plants.entries()[index].label : plant;
}

}  // namespace cartpole::analysis
