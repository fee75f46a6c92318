#pragma once
// Classic first-order sliding mode control with a boundary layer (Slotine &
// Li, "Applied Nonlinear Control", 1991, Sec. 7.1-7.2; Utkin, "Sliding Modes
// in Control and Optimization", 1992). With the nominal model
// x2_dot = f(x) + b(x) u (eq. 1, 32) and e = theta - theta_d (eq. 2):
//
//   s = e_dot + lambda e                                              (S&L 7.3)
//   u = b^-1 (-f + theta_d_ddot - lambda e_dot - K sat(s / phi))      (S&L 7.19)
//   nominal closed loop (x2_dot = f + b u + Delta):
//     s_dot = -K sat(s / phi) + Delta
// For |Delta| <= D < K, s reaches the layer |s| <= phi in at most
// |s(0)| / (K - D) and stays in it; there |s| <= phi D / K and
// |e| -> <= phi D / (K lambda). A gain error of b (b_nominal = 1.1 b_true for
// the "paper" nominal on a rigid-body plant) enters Delta.
// Sampled at period T, the layer's linear part s_k+1 = (1 - K T / phi) s_k
// alternates in sign when K T / phi > 1 and diverges above 2; check() keeps
// K T / phi <= 0.5.
// b is regularized like the other laws (regularized_gain, sliding_math.h).

#include <array>
#include <string>
#include <string_view>

#include "cartpole/base/params.h"
#include "cartpole/control/controller_entry.h"
#include "cartpole/control/nominal_controller.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole {

// Defaults: K = 20 rad/s^2 against |Delta| + the paper-b mismatch ~ 3.5 on
// the paper's case; phi = 0.1 keeps |e| ~ phi D / (K lambda) ~ 4e-3 rad and
// K T / phi = 0.2 at T = 1 ms; lambda = 5 1/s settles e1(0) = -1.45 rad to
// 0.02 in ~1 s with the pole peaking at 1.37 rad, away from pi/2.
struct SmcParams {
  double lambda = 5.0;    // surface slope [1/s]
  double k = 20.0;        // switching gain K [rad/s^2], > |Delta|
  double phi = 0.1;       // boundary-layer width [rad/s]
  double b_floor = 0.02;  // |b| floor as a fraction of |b(0)|
};

void describe_params(SmcParams& params, ParamVisitor& visitor);

// s = e_dot + lambda e.
[[nodiscard]] double smc_surface(const SmcParams& p, double e, double e_dot);
// u of the law above for given f, b (already regularised), errors and the
// reference acceleration.
[[nodiscard]] double smc_command(const SmcParams& p, double f, double b, double e, double e_dot,
                                 double theta_d_ddot);

class SmcController final : public NominalController {
 public:
  static constexpr std::array<SignalSpec, 1> kSignals{{
      {"s", "rad/s", "sliding surface s = e_dot + lambda e"},
  }};

  SmcController(const SmcParams& params, const NominalModel& model);
  [[nodiscard]] std::string_view name() const override { return "smc"; }
  void reset(const Observation& first, const ReferenceSample& reference) override;
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample& reference,
                              double dt) override;
  [[nodiscard]] std::span<const SignalSpec> signals() const override { return kSignals; }
  void telemetry(std::span<double> values) const override { values[0] = s_; }

 private:
  SmcParams params_;
  double s_ = 0.0;
};

[[nodiscard]] ControllerEntry smc_entry();

}  // namespace cartpole
