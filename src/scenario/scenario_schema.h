#pragma once
// The scenario's key list. visit_scenario() calls the visitor once per key
// with a reference to the field, its allowed range and its unit; parsing,
// --set, defaults and output all walk this one list.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "cartpole/scenario/scenario.h"

namespace cartpole {

// An interval of allowed values, e.g. (0, 1) or [0, inf).
struct Range {
  double lo;
  double hi;
  bool lo_open;
  bool hi_open;
  bool allow_nan = false;  // NaN means "take from elsewhere" (truth from the URDF)

  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string describe() const;
};

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  virtual void real(const std::string& key, double& value, const Range& range,
                    std::string_view unit) = 0;
  virtual void integer(const std::string& key, std::uint64_t& value) = 0;
  // `index` selects one of `names`.
  virtual void choice(const std::string& key, int& index,
                      std::initializer_list<std::string_view> names) = 0;
  virtual void text(const std::string& key, std::string& value) = 0;
};

void visit_scenario(Scenario& scenario, FieldVisitor& visitor);

}  // namespace cartpole
