#include "cartpole/scenario/real_key.h"

#include <optional>

#include "cartpole/base/errors.h"
#include "scenario_schema.h"

namespace cartpole {

namespace {

// Finds one real key; sets it when `assign` holds a value.
class RealKeyVisitor final : public ParamVisitor {
 public:
  RealKeyVisitor(std::string_view key, std::optional<double> assign) : key_(key), assign_(assign) {}
  std::optional<RealKey> found;
  void real(const std::string& k, double& v, const Range& range, std::string_view unit) override {
    if (k != key_) return;
    if (assign_) v = *assign_;
    found = RealKey{k, v, range, std::string(unit)};
  }
  void integer(const std::string&, std::uint64_t&, std::uint64_t, std::uint64_t) override {}
  void choice(const std::string&, int&, const std::vector<std::string_view>&) override {}
  void text(const std::string&, std::string&) override {}
  void boolean(const std::string&, bool&) override {}

 private:
  std::string_view key_;
  std::optional<double> assign_;
};

RealKey visit_key(Scenario& scenario, std::string_view key, std::optional<double> assign, const std::string& option) {
  RealKeyVisitor v(key, assign);
  visit_scenario(scenario, v);
  if (!v.found) {
    throw InputError(option + " " + std::string(key) +
                     ": not a real-valued scenario key; allowed: e.g. truth.cart_viscous, actuator.gain "
                     "(`cartpole list` and docs/recordings.md)");
  }
  return *v.found;
}

}  // namespace

RealKey find_real_key(const Scenario& scenario, std::string_view key, const std::string& option) {
  Scenario copy = scenario;
  return visit_key(copy, key, std::nullopt, option);
}

void set_real_key(Scenario& scenario, std::string_view key, double value) {
  (void)visit_key(scenario, key, value, "set_real_key");
}

}  // namespace cartpole
