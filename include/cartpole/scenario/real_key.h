#pragma once
// A scenario's real-valued keys by name, with their allowed ranges: what
// `cartpole identify` fits (a key's schema range bounds its fit).

#include <string>
#include <string_view>
#include <vector>

#include "cartpole/base/params.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {

struct RealKey {
  std::string key;  // dotted, e.g. "truth.cart_viscous"
  double value = 0.0;
  Range range;
  std::string unit;
};

// The key's current value, range and unit. Throws InputError naming
// `option` when `key` is no real-valued key of the scenario.
[[nodiscard]] RealKey find_real_key(const Scenario& scenario, std::string_view key, const std::string& option);
// Sets a real-valued key (in its range: the caller's duty). Throws like find_real_key.
void set_real_key(Scenario& scenario, std::string_view key, double value);

}  // namespace cartpole
