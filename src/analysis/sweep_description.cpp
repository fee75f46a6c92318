#include "cartpole/analysis/sweep_description.h"

#include <nlohmann/json.hpp>

namespace cartpole::analysis {

nlohmann::ordered_json to_json(const SweepDescription& sweep) {
  nlohmann::ordered_json j;
  j["scenario"] = sweep.scenario;
  j["overrides"] = sweep.overrides;
  j["plant"] = sweep.plant;
  j["controllers"] = sweep.controllers;
  j["parameters"] = sweep.parameters;
  j["metrics"] = sweep.metrics;
  j["spec"] = to_json(sweep.spec);
  j["points_per_controller"] = sweep.points_per_controller;
  j["rollouts"] = sweep.rollouts;
  j["base_scenario"] = sweep.base_scenario;
  return j;
}

SweepDescription sweep_description_from_json(const nlohmann::ordered_json& j, const std::string& origin) {
  SweepDescription sweep;
  sweep.scenario = j.at("scenario").get<std::string>();
  sweep.overrides = j.at("overrides").get<std::vector<std::string>>();
  sweep.plant = j.at("plant").get<std::string>();
  sweep.controllers = j.at("controllers").get<std::vector<std::string>>();
  sweep.parameters = j.at("parameters").get<std::vector<std::string>>();
  sweep.metrics = j.at("metrics").get<std::vector<std::string>>();
  sweep.spec = sweep_spec_from_json(j.at("spec"), origin);
  sweep.points_per_controller = j.at("points_per_controller").get<std::size_t>();
  sweep.rollouts = j.at("rollouts").get<std::size_t>();
  sweep.base_scenario = j.at("base_scenario").get<std::string>();
  return sweep;
}

}  // namespace cartpole::analysis
