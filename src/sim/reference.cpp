#include "cartpole/sim/reference.h"

#include <cmath>

namespace cartpole {

ReferenceSample evaluate_reference(const ReferenceParams& p, double t) {
  switch (p.kind) {
    case ReferenceKind::kPaper: {
      // (34) and its derivatives.
      const double e1 = std::exp(-t);
      const double e4 = std::exp(-4.0 * t);
      return {1.0 + e1 - 0.25 * e4, -e1 + e4, e1 - 4.0 * e4};
    }
    case ReferenceKind::kConstant:
      return {p.value, 0.0, 0.0};
    case ReferenceKind::kStep:
      return {t < p.step_time ? p.before : p.after, 0.0, 0.0};
    case ReferenceKind::kSine: {
      const double w = p.omega;
      return {p.offset + p.amplitude * std::sin(w * t), p.amplitude * w * std::cos(w * t),
              -p.amplitude * w * w * std::sin(w * t)};
    }
  }
  return {};
}

}  // namespace cartpole
