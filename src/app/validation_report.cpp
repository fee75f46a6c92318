#include <nlohmann/json.hpp>
#include <cstdio>
#include <sstream>

#include "cartpole/app/validate.h"

namespace cartpole {

bool ValidationReport::passed() const {
  for (const ValidationCheck& c : checks) {
    if (!c.passed()) return false;
  }
  return true;
}

std::string ValidationReport::table() const {
  std::ostringstream md;
  md << "| check | measured | bound | unit | result |\n|---|---|---|---|---|\n";
  char measured[32], bound[32];
  for (const ValidationCheck& c : checks) {
    std::snprintf(measured, sizeof measured, "%.3e", c.measured);
    std::snprintf(bound, sizeof bound, "%.1e", c.bound);
    md << "| " << c.name << " | " << measured << " | " << bound << " | " << c.unit << " | "
       << (c.passed() ? "pass" : "FAIL") << " |\n";
  }
  return md.str();
}

nlohmann::ordered_json ValidationReport::json() const {
  nlohmann::ordered_json j;
  j["passed"] = passed();
  j["checks"] = nlohmann::ordered_json::array();
  for (const ValidationCheck& c : checks) {
    j["checks"].push_back({{"name", c.name}, {"measured", c.measured}, {"bound", c.bound},
                           {"unit", c.unit}, {"passed", c.passed()}});
  }
  return j;
}

}  // namespace cartpole
