#include "cartpole/plant/truth_rules.h"

#include "cartpole/base/number_format.h"
#include "cartpole/base/params.h"

namespace cartpole {

namespace {

// "" when `value` is in `range`, else "<key> = <value>: must be <range>".
std::string outside(const char* key, double value, const Range& range) {
  if (range.contains(value)) return "";
  return std::string(key) + " = " + format_toml_float(value) + ": must be " + range.describe();
}

}  // namespace

std::string broken_truth_rule(const CartPoleParams& p, const EngineTruth& e) {
  const struct {
    const char* key;
    double value;
    const Range& range;
  } ranges[] = {
      {"truth.cart_mass", p.cart_mass, kPositive},
      {"truth.pole_mass", p.pole_mass, kPositive},
      {"truth.pole_length", p.pole_length, kPositive},
      {"truth.gravity", p.gravity, kAnyReal},
      {"truth.tip_mass", e.tip_mass, kNonNegative},
      {"truth.cart_coulomb", e.cart_coulomb, kNonNegative},
      {"truth.cart_static", e.cart_static, kNonNegative},
      {"truth.pivot_coulomb", e.pivot_coulomb, kNonNegative},
      {"truth.pole_damping_ratio", e.pole_damping_ratio, kUnitClosed},
      {"track.half_length", e.end_stop_half_length, kNonNegative},
      {"track.restitution", e.restitution, kUnitClosed},
      {"truth.pivot_height", e.pivot_height, kPositive},
  };
  for (const auto& r : ranges) {
    if (std::string broken = outside(r.key, r.value, r.range); !broken.empty()) return broken;
  }
  if (e.cart_static > 0.0 && e.cart_static < e.cart_coulomb) {
    return "truth.cart_static = " + format_toml_float(e.cart_static) + " N must be 0 or >= truth.cart_coulomb = " +
           format_toml_float(e.cart_coulomb) + " N";
  }
  if (e.pole_segments < 1) return "truth.pole_segments = 0 must be at least 1 (1 = a rigid pole)";
  if (e.is_flexible() && !(e.pole_bending_hz > 0.0 && e.pole_bending_hz < kInfinity)) {
    return "truth.pole_bending_hz = " + format_toml_float(e.pole_bending_hz) +
           " must be > 0 when truth.pole_segments = " + std::to_string(e.pole_segments) + " > 1";
  }
  return "";
}

}  // namespace cartpole
