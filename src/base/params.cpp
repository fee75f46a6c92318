#include "cartpole/base/params.h"

#include <cmath>

#include "cartpole/base/number_format.h"

namespace cartpole {

bool Range::contains(double v) const {
  if (std::isnan(v)) return allow_nan;
  if (std::isinf(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe() const {
  std::string out = "a finite number in ";
  out += lo_open ? '(' : '[';
  out += format_number(lo);
  out += ", ";
  out += format_number(hi);
  out += hi_open ? ')' : ']';
  if (allow_nan) out += ", or nan to take it from the URDF";
  return out;
}

}  // namespace cartpole
