#pragma once
// The scenario's key list. visit_scenario() calls the visitor once per key
// with a reference to the field, its allowed range and its unit: the general
// tables here, each component's table from its registry entry. Parsing,
// --set, defaults and output all walk this one list.

#include "cartpole/base/params.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {

void visit_scenario(Scenario& scenario, ParamVisitor& visitor);

}  // namespace cartpole
