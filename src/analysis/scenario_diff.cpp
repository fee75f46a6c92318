#include "cartpole/analysis/scenario_diff.h"

#include <map>
#include <set>

namespace cartpole::analysis {

namespace {

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// Prefixes of the component tables that act in `s`: its selected plant,
// reference and disturbance (and controller, when `controllers`).
std::set<std::string> active_tables(const Scenario& s, bool controllers) {
  std::set<std::string> out = {"plant." + s.plant.name + ".", "reference." + s.reference.name + ".",
                               "disturbance." + s.disturbance.name + "."};
  if (controllers) out.insert("controller." + s.controller.name + ".");
  return out;
}

// Prefixes of every registered component table.
std::set<std::string> component_tables(const Scenario& s) {
  std::set<std::string> out;
  const Registry& r = *s.registry;
  for (std::string_view n : r.controllers.names()) out.insert("controller." + std::string(n) + ".");
  for (std::string_view n : r.plants.names()) out.insert("plant." + std::string(n) + ".");
  for (std::string_view n : r.references.names()) out.insert("reference." + std::string(n) + ".");
  for (std::string_view n : r.disturbances.names()) out.insert("disturbance." + std::string(n) + ".");
  return out;
}

// The component table `key` belongs to, or "" for a general key.
std::string table_of(const std::string& key, const std::set<std::string>& tables) {
  for (const std::string& t : tables) {
    if (starts_with(key, t)) return t;
  }
  return {};
}

}  // namespace

std::vector<KeyDifference> scenario_difference(const Scenario& scenario, const Scenario& defaults,
                                               const DiffOptions& options) {
  std::map<std::string, std::string> base;
  for (const KeyInfo& k : describe_keys(defaults)) base[k.key] = k.value;
  const std::set<std::string> tables = component_tables(scenario);
  const std::set<std::string> active = active_tables(scenario, !options.skip_selection);
  std::vector<KeyDifference> out;
  for (const KeyInfo& k : describe_keys(scenario)) {
    if (options.skip_selection && (k.key == "controller.name" || k.key == "sim.plant")) continue;
    const std::string table = table_of(k.key, tables);
    if (!table.empty() && active.count(table) == 0) continue;
    const auto it = base.find(k.key);
    const std::string def = it != base.end() ? it->second : std::string("(none)");
    if (def != k.value) out.push_back(KeyDifference{k.key, k.value, def, k.unit});
  }
  return out;
}

std::vector<KeyDifference> scenario_difference_between(const Scenario& a, const Scenario& b) {
  std::map<std::string, std::string> values_b;
  for (const KeyInfo& k : describe_keys(b)) values_b[k.key] = k.value;
  const std::set<std::string> tables = component_tables(a);
  std::set<std::string> active = active_tables(a, true);
  active.merge(active_tables(b, true));
  std::vector<KeyDifference> out;
  for (const KeyInfo& k : describe_keys(a)) {
    const std::string table = table_of(k.key, tables);
    if (!table.empty() && active.count(table) == 0) continue;
    const auto it = values_b.find(k.key);
    const std::string other = it != values_b.end() ? it->second : std::string("(none)");
    if (other != k.value) out.push_back(KeyDifference{k.key, k.value, other, k.unit});
  }
  return out;
}

}  // namespace cartpole::analysis
