#pragma once
// What a plant declares about itself for the registry: its name, a one-line
// description, its own parameters ([plant.<name>]), whether it is the
// engine ground truth that comparisons measure against, and its factory.
// Each plant defines its entry in its own file; the registry lists them.

#include <functional>
#include <memory>
#include <string>

#include "cartpole/base/params.h"
#include "cartpole/plant/plant.h"
#include "cartpole/plant/truth.h"

namespace cartpole {

struct PlantEntry {
  std::string name;         // e.g. "bullet"
  std::string description;  // one line
  std::string label;        // for figure legends and reports, e.g. "Bullet engine"
  ParamSet params;          // the defaults; describes every key of [plant.<name>]
  bool has_cart = true;     // false for the 2-state plants (x, x_dot are NaN)
  bool ground_truth = false;  // the engine that model plants are compared against
  // `truth` is resolved (no NaN body values).
  std::function<std::unique_ptr<Plant>(const ParamSet&, const TruthSpec& truth)> make;
};

}  // namespace cartpole
