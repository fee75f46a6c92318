#include "cartpole/app/outside_controllers.h"

#include <memory>
#include <optional>

#include <toml++/toml.h>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/toml_nesting.h"

namespace cartpole {

namespace {

// controller.name of a scenario file's text, when it is a string.
std::optional<std::string> controller_name(std::string_view text, const std::string& origin) {
  check_toml_nesting(text, origin);
  try {
    const toml::table root = toml::parse(text, origin);
    if (const auto name = root.at_path("controller.name").value<std::string>()) return *name;
  } catch (const toml::parse_error&) {
    // parse_scenario reports it.
  }
  return std::nullopt;
}

ControllerEntry stand_in(const std::string& name, const std::string& origin) {
  ControllerEntry e;
  e.name = name;
  e.description = "a controller written in Python (stand-in: it cannot be built from a file)";
  e.make = [name, origin](const ParamSet&, const ControllerContext&) -> std::unique_ptr<Controller> {
    throw InputError(origin + ": controller.name = \"" + name +
                     "\" was an object written in Python; a run folder cannot re-create it (run it again "
                     "from Python)");
  };
  return e;
}

}  // namespace

Scenario with_controllers(const Scenario& scenario, std::vector<ControllerEntry> entries) {
  Registry registry = *scenario.registry;
  Scenario out = scenario;
  for (ControllerEntry& e : entries) {
    out.controller.params.push_back(e.params);
    registry.controllers.add(std::move(e));
  }
  out.registry = std::make_shared<const Registry>(std::move(registry));
  return out;
}

Scenario parse_run_scenario(std::string_view text, const std::string& origin) {
  const std::optional<std::string> name = controller_name(text, origin);
  if (!name || !name->starts_with(kPythonControllerPrefix) ||
      builtin_registry()->controllers.index_of(*name) != ComponentList<ControllerEntry>::npos) {
    return parse_scenario(text, origin, builtin_registry());
  }
  Registry registry = copy_builtin_registry();
  registry.controllers.add(stand_in(*name, origin));
  return parse_scenario(text, origin, std::make_shared<const Registry>(std::move(registry)));
}

}  // namespace cartpole
