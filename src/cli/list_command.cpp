// cartpole list [controllers|plants|references|disturbances] [--json]
// Every registered component with its description, parameters (key,
// default, unit, allowed range) and, for controllers, telemetry signals.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/base/errors.h"
#include "commands.h"

namespace cartpole::cli {

namespace {

nlohmann::ordered_json params_json(const ParamSet& params) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const KeyInfo& k : describe_keys(params)) {
    out.push_back({{"key", k.key}, {"default", k.value}, {"unit", k.unit}, {"allowed", k.allowed}});
  }
  return out;
}

template <class Entry>
nlohmann::ordered_json kind_json(const ComponentList<Entry>& list) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const Entry& e : list.entries()) {
    nlohmann::ordered_json j;
    j["description"] = e.description;
    j["table"] = list.kind() + "." + e.name;
    j["params"] = params_json(e.params);
    if constexpr (requires { e.signals; }) {
      j["signals"] = nlohmann::ordered_json::array();
      for (const SignalSpec& s : e.signals) {
        j["signals"].push_back({{"name", s.name}, {"unit", s.unit}, {"description", s.description}});
      }
    }
    out[e.name] = j;
  }
  return out;
}

void print_kind(const std::string& title, const nlohmann::ordered_json& kind) {
  std::printf("%s:\n", title.c_str());
  for (const auto& [name, e] : kind.items()) {
    std::printf("  %-18s %s\n", name.c_str(), e["description"].get<std::string>().c_str());
    for (const auto& p : e["params"]) {
      std::printf("      %s.%s = %s  [%s]  %s\n", e["table"].get<std::string>().c_str(),
                  p["key"].get<std::string>().c_str(), p["default"].get<std::string>().c_str(),
                  p["unit"].get<std::string>().c_str(), p["allowed"].get<std::string>().c_str());
    }
    if (e.contains("signals") && !e["signals"].empty()) {
      std::string names;
      for (const auto& s : e["signals"]) names += (names.empty() ? "" : ", ") + s["name"].get<std::string>();
      std::printf("      signals: %s\n", names.c_str());
    }
  }
}

}  // namespace

int list_command(const ListOptions& o) {
  const Registry& r = *builtin_registry();
  nlohmann::ordered_json all;
  all["controllers"] = kind_json(r.controllers);
  all["plants"] = kind_json(r.plants);
  all["references"] = kind_json(r.references);
  all["disturbances"] = kind_json(r.disturbances);
  if (!o.kind.empty() && !all.contains(o.kind)) {
    throw InputError("list " + o.kind + ": must be one of \"controllers\", \"plants\", \"references\", "
                     "\"disturbances\"");
  }
  nlohmann::ordered_json shown;
  for (const auto& [kind, entries] : all.items()) {
    if (o.kind.empty() || o.kind == kind) shown[kind] = entries;
  }
  if (o.json) {
    std::printf("%s\n", shown.dump(2).c_str());
    return 0;
  }
  for (const auto& [kind, entries] : shown.items()) print_kind(kind, entries);
  return 0;
}

}  // namespace cartpole::cli
