#pragma once
// Reference signals x_d(t) with their first and second time derivatives.
//
//   paper:    x_d = 1 + e^-t - 0.25 e^-4t                          (34)
//   constant: x_d = value
//   step:     x_d = before for t < time, after for t >= time
//   sine:     x_d = offset + amplitude sin(omega t)

#include <memory>

namespace cartpole {

struct ReferenceSample {
  double value = 0.0;  // x_d [rad]
  double rate = 0.0;   // x_d_dot [rad/s]
  double accel = 0.0;  // x_d_ddot [rad/s^2]
};

enum class ReferenceKind { kPaper, kConstant, kStep, kSine };

struct ReferenceParams {
  ReferenceKind kind = ReferenceKind::kPaper;
  double value = 0.0;       // constant: x_d [rad]
  double before = 0.0;      // step: x_d for t < step_time [rad]
  double after = 0.5;       // step: x_d for t >= step_time [rad]
  double step_time = 1.0;   // step: switching time [s]
  double offset = 0.0;      // sine: mean [rad]
  double amplitude = 0.2;   // sine: amplitude [rad]
  double omega = 1.0;       // sine: angular frequency [rad/s]
};

// Evaluates the reference at time t [s].
[[nodiscard]] ReferenceSample evaluate_reference(const ReferenceParams& params, double t);

}  // namespace cartpole
