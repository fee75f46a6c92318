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

RunScenarioInfo run_scenario_info(const Scenario& s) {
  RunScenarioInfo info;
  info.known = true;
  info.reference_label = reference_display_label(s.reference_entry().label);
  info.has_cart = s.plant_entry().has_cart;
  info.disturbance_kind = s.disturbance.name;
  info.u_max = s.actuator.u_max;
  info.track_half_length = s.track.half_length;
  return info;
}

const CompareRunEntry* CompareSet::find(const std::string& controller, const std::string& plant) const {
  for (const CompareRunEntry& r : runs) {
    if (r.controller == controller && r.plant == plant) return &r;
  }
  return nullptr;
}

std::optional<Scenario> read_run_scenario(const std::string& run_dir) {
  const std::string path = run_file_path(run_dir, RunFile::kScenario);
  if (!fs::is_regular_file(path)) return std::nullopt;
  try {
    return parse_run_scenario(read_file(path), path);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

CompareSet compare_set(const CompareSpec& spec, const CompareResult& result) {
  CompareSet set;
  set.dir = spec.out_dir;
  set.scenario = spec.scenario_path;
  set.seed = spec.base.scenario.disturbance_seed;
  set.seeds = spec.seeds;
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    const RunOutcome& run = result.runs[i];
    CompareRunEntry e;
    e.controller = result.labels[i];
    e.plant = run.scenario.plant.name;
    e.dir = result.run_dirs[i];
    e.status = to_string(run.result.status);
    e.stopped_at = run.result.stopped_at;
    e.has_metrics = true;
    e.metrics = RecordedMetrics(run.metrics);
    e.settle_band = run.scenario.metrics.settle_band;
    e.horizon = run.metrics.horizon;
    e.gains = gain_values(run.gains);
    e.recorded_controller = run.controller;
    e.run_dir = spec.out_dir + "/" + e.dir;
    e.has_trajectory = fs::is_regular_file(e.trajectory_path());
    e.has_scenario_file = true;
    e.scenario = run.scenario;
    e.info = run_scenario_info(run.scenario);
    if (spec.seeds > 1) e.seeds = result.seeds[i];
    if (!contains(set.controllers, e.controller)) set.controllers.push_back(e.controller);
    if (!contains(set.plants, e.plant)) set.plants.push_back(e.plant);
    set.runs.push_back(std::move(e));
  }
  if (spec.claims && !result.interrupted) set.claims = claims_section(*spec.claims, result.claims);
  for (const RunDivergence& d : result.divergence) {
    set.pairs.push_back(ComparePair{d.controller, d.reference_plant, d.engine_plant, d});
  }
  return set;
}

namespace {

std::optional<double> number_or_none(const nlohmann::ordered_json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? std::optional<double>(it->get<double>()) : std::nullopt;
}

RecordedMetrics recorded_metrics(const nlohmann::ordered_json& j) {
  RecordedMetrics values;
  for (const MetricInfo& m : metric_table()) values.set(m.id, number_or_none(j, m.key));
  return values;
}

// What the run's summary.json records of its controller, when it parses:
// "controller" and "gains".
void read_summary_controller(CompareRunEntry& e) {
  const std::string path = run_file_path(e.run_dir, RunFile::kSummary);
  if (!fs::is_regular_file(path)) return;
  const auto summary = parse_ordered_json(read_file(path), OnJsonError::kDiscarded);
  if (summary.is_discarded()) return;
  if (summary.contains("controller") && summary["controller"].is_string()) {
    e.recorded_controller = summary["controller"].get<std::string>();
  }
  if (!summary.contains("gains") || !summary["gains"].is_object()) return;
  std::vector<GainValue> gains;
  for (const auto& [key, value] : summary["gains"].items()) {
    if (value.is_boolean()) {
      gains.push_back({key, value.get<bool>()});
    } else if (value.is_number_unsigned()) {
      gains.push_back({key, value.get<std::uint64_t>()});
    } else if (value.is_number()) {
      gains.push_back({key, value.get<double>()});
    } else if (value.is_string()) {
      gains.push_back({key, value.get<std::string>()});
    }
  }
  e.gains = std::move(gains);
}

}  // namespace

CompareSet read_compare_set(const std::string& compare_dir) {
  const std::string path = compare_dir + "/compare.json";
  CompareSet set;
  set.dir = compare_dir;
  try {
    const nlohmann::ordered_json document = parse_ordered_json(read_file(path));
    set.scenario = string_or(document, "scenario", set.scenario);
    if (document.contains("seed") && document["seed"].is_number_unsigned()) set.seed = document["seed"].get<std::uint64_t>();
    if (document.contains("seeds") && document["seeds"].is_number_unsigned()) set.seeds = document["seeds"].get<std::size_t>();
    for (const auto& run : document.at("runs")) {
      CompareRunEntry e;
      e.controller = run.at("controller").get<std::string>();
      e.plant = run.at("plant").get<std::string>();
      e.dir = string_or(run, "dir", e.controller + "-" + e.plant);
      e.status = string_or(run, "status", "unknown");
      e.stopped_at = number_or_none(run, "stopped_at");
      if (run.contains("metrics") && run["metrics"].is_object()) {
        const auto& m = run["metrics"];
        e.has_metrics = true;
        e.metrics = recorded_metrics(m);
        e.settle_band = number_or_none(m, "settle_band");
        e.horizon = number_or_none(m, "horizon");
      }
      if (run.contains("seeds") && run["seeds"].is_array()) {
        for (const auto& one : run["seeds"]) {
          ClaimSeed seed;
          seed.status = string_or(one, "status", "unknown");
          seed.stopped_at = number_or_none(one, "stopped_at");
          if (one.contains("metrics") && one["metrics"].is_object()) seed.metrics = recorded_metrics(one["metrics"]);
          e.seeds.push_back(std::move(seed));
        }
      }
      e.run_dir = fs::path(e.dir).is_absolute() ? e.dir : compare_dir + "/" + e.dir;
      read_summary_controller(e);
      e.has_trajectory = fs::is_regular_file(e.trajectory_path());
      e.has_scenario_file = fs::is_regular_file(run_file_path(e.run_dir, RunFile::kScenario));
      e.scenario = read_run_scenario(e.run_dir);
      if (e.scenario) e.info = run_scenario_info(*e.scenario);
      if (!contains(set.controllers, e.controller)) set.controllers.push_back(e.controller);
      if (!contains(set.plants, e.plant)) set.plants.push_back(e.plant);
      set.runs.push_back(std::move(e));
    }
    // Listed order wins where compare.json gives it.
    if (document.contains("controllers")) {
      std::vector<std::string> ordered;
      for (const auto& c : document["controllers"]) {
        if (contains(set.controllers, c.get<std::string>())) ordered.push_back(c.get<std::string>());
      }
      for (const std::string& c : set.controllers) if (!contains(ordered, c)) ordered.push_back(c);
      set.controllers = ordered;
    }
    if (document.contains("plants")) {
      std::vector<std::string> ordered;
      for (const auto& p : document["plants"]) {
        if (contains(set.plants, p.get<std::string>())) ordered.push_back(p.get<std::string>());
      }
      for (const std::string& p : set.plants) if (!contains(ordered, p)) ordered.push_back(p);
      set.plants = ordered;
    }
    if (document.contains("claims") && document["claims"].is_object()) set.claims = claims_section(document["claims"]);
    if (document.contains("divergence") && document["divergence"].is_array()) {
      for (const auto& d : document["divergence"]) {
        RunDivergence divergence;
        divergence.controller = d.at("controller").get<std::string>();
        divergence.reference_plant = d.at("reference_plant").get<std::string>();
        divergence.engine_plant = d.at("engine_plant").get<std::string>();
        divergence.max_abs_theta_diff = number_or_none(d, "max_abs_theta_diff");
        divergence.max_abs_x_diff = number_or_none(d, "max_abs_x_diff");
        divergence.max_abs_u_diff = number_or_none(d, "max_abs_u_diff");
        if (d.contains("metric_deltas") && d["metric_deltas"].is_object()) {
          divergence.metric_deltas = recorded_metrics(d["metric_deltas"]);
        }
        set.pairs.push_back(ComparePair{divergence.controller, divergence.reference_plant, divergence.engine_plant,
                                        divergence});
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
              set.pairs.push_back(ComparePair{c, p, engine.name, std::nullopt});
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
