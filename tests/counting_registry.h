#pragma once
// The built-in registry with "counted-lqr": LQR whose cross-key check (run
// by validation) and whose factory (run by every build of the controller)
// count their calls, so that a test can count validations and builds.
#include <memory>
#include <string>

#include "cartpole/app/builtin_registry.h"

namespace cartpole::testing {

struct Counts {
  int checks = 0;  // validations of a scenario that selects counted-lqr
  int builds = 0;  // controllers built: one per run
};

inline std::shared_ptr<const Registry> counting_registry(const std::shared_ptr<Counts>& counts) {
  Registry r = copy_builtin_registry();
  ControllerEntry e = r.controllers.at("lqr", "test");
  e.name = "counted-lqr";
  e.check = [counts, inner = e.check](const ParamSet& p, const ControllerContext& c, const std::string& prefix) {
    ++counts->checks;
    return inner(p, c, prefix);
  };
  e.make = [counts, inner = e.make](const ParamSet& p, const ControllerContext& c) {
    ++counts->builds;
    return inner(p, c);
  };
  r.controllers.add(std::move(e));
  return std::make_shared<const Registry>(std::move(r));
}

}  // namespace cartpole::testing
