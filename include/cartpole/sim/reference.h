#pragma once
// Reference signals x_d(t) with their first and second time derivatives, as
// registered components ([reference] kind = "<name>", parameters in
// [reference.<name>]):
//
//   paper:    x_d = 1 + e^-t - 0.25 e^-4t                          (34)
//   constant: x_d = value
//   step:     x_d = before for t < step_time, after for t >= step_time
//   sine:     x_d = offset + amplitude sin(omega t)

#include <functional>
#include <memory>
#include <string>

#include "cartpole/base/params.h"
#include "cartpole/control/controller.h"

namespace cartpole {

class Reference {
 public:
  virtual ~Reference() = default;
  // x_d and its derivatives at time t [s].
  [[nodiscard]] virtual ReferenceSample evaluate(double t) const = 0;
};

struct ReferenceEntry {
  std::string name;         // e.g. "paper"
  std::string description;  // one line
  std::string label;        // for figure legends, e.g. "theta_d (34)"
  ParamSet params;          // the defaults; describes every key of [reference.<name>]
  std::function<std::unique_ptr<Reference>(const ParamSet&)> make;
};

struct ConstantReferenceParams {
  double value = 0.0;  // x_d [rad]
};
struct StepReferenceParams {
  double before = 0.0;     // x_d for t < step_time [rad]
  double after = 0.5;      // x_d for t >= step_time [rad]
  double step_time = 1.0;  // switching time [s]
};
struct SineReferenceParams {
  double offset = 0.0;     // mean [rad]
  double amplitude = 0.2;  // [rad]
  double omega = 1.0;      // angular frequency [rad/s]
};
void describe_params(ConstantReferenceParams& p, ParamVisitor& v);
void describe_params(StepReferenceParams& p, ParamVisitor& v);
void describe_params(SineReferenceParams& p, ParamVisitor& v);

[[nodiscard]] ReferenceEntry paper_reference_entry();
[[nodiscard]] ReferenceEntry constant_reference_entry();
[[nodiscard]] ReferenceEntry step_reference_entry();
[[nodiscard]] ReferenceEntry sine_reference_entry();

}  // namespace cartpole
