#include "cartpole/analysis/axis_text.h"

#include "cartpole/app/builtin_registry.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole::analysis {

std::string key_unit(const std::string& key) {
  for (const KeyInfo& info : describe_keys(default_scenario())) {
    if (info.key != key) continue;
    const std::string unit = info.unit.substr(0, info.unit.find(','));
    if (unit.empty() || unit == "-" || unit == "—") return {};
    return " [" + unit + "]";
  }
  return {};
}

}  // namespace cartpole::analysis
