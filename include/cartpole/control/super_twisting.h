#pragma once
// Super-twisting sliding mode control (A. Levant, "Sliding order and sliding
// accuracy in sliding mode control", Int. J. Control 58(6), 1993; Lyapunov
// proof in J. A. Moreno, M. Osorio, "Strict Lyapunov functions for the
// super-twisting algorithm", IEEE TAC 57(4), 2012). On the surface of
// the first-order law (smc.h), with the nominal model x2_dot = f + b u
// (eq. 1, 32) and e = theta - theta_d (eq. 2):
//
//   s = e_dot + lambda e
//   u = b^-1 (-f + theta_d_ddot - lambda e_dot + v)
//   v = -k1 |s|^{1/2} sign(s) + w,    w_dot = -k2 sign(s)
//   nominal closed loop (x2_dot = f + b u + Delta):
//     s_dot = -k1 |s|^{1/2} sign(s) + w + Delta
// With |Delta_dot| <= L, s = s_dot = 0 is reached in finite time and kept
// (a second-order sliding mode) when
//   k2 > L,   k1^2 >= 4 L (k2 + L) / (k2 - L)      (sufficient; Levant 1998,
//   "Robust exact differentiation via sliding mode technique", Automatica 34(3))
// and in practice already for Levant's recommended k1 = 1.5 sqrt(L),
// k2 = 1.1 L (Levant 2003, "Higher-order sliding modes, differentiation and
// output-feedback control", Int. J. Control 76(9)); Moreno-Osorio prove
// finite-time convergence with a strict quadratic Lyapunov function in
// (|s|^{1/2} sign(s), w + Delta).
// Unlike the boundary-layer law the control is continuous without a layer:
// w integrates the discontinuous sign and absorbs a Lipschitz Delta.
// Sampled at period T (u held): v_k uses w_k and w_k+1 = w_k - k2 sign(s_k) T
// (forward Euler), which keeps |s| = O(T^2) for a Lipschitz Delta (Levant
// 2003). A Delta with jumps, such as eq. (33)'s per-period rand(1), is not
// Lipschitz; its zero-mean part is rejected only on average.
// b is regularized like the other laws (regularized_gain, sliding_math.h).

#include <array>
#include <string>
#include <string_view>

#include "cartpole/base/params.h"
#include "cartpole/control/controller_entry.h"
#include "cartpole/control/nominal_controller.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole {

struct SuperTwistingParams {
  // Defaults meet the sufficient condition for L = 10 rad/s^3 (k2 = 2 L,
  // k1^2 = 144 >= 4 L (k2 + L)/(k2 - L) = 120). Levant's 1.5 sqrt(L), 1.1 L
  // for the same L (4.7, 11) also converges but winds w up during the
  // approach from the paper's e1(0) = -1.45 rad: the pole peaks at 1.54 rad,
  // next to pi/2, and settles in 1.9 s instead of 0.9 s.
  double lambda = 5.0;    // surface slope [1/s]
  double k1 = 12.0;       // [rad^1/2 / s^3/2]
  double k2 = 20.0;       // [rad/s^3], > L = max |d Delta/dt|
  double b_floor = 0.02;  // |b| floor as a fraction of |b(0)|
};

void describe_params(SuperTwistingParams& params, ParamVisitor& visitor);

// u of the law above for given f, b (already regularised), errors, the
// reference acceleration and the integral state w.
[[nodiscard]] double super_twisting_command(const SuperTwistingParams& p, double f, double b,
                                            double e, double e_dot, double theta_d_ddot,
                                            double w);

class SuperTwistingController final : public NominalController {
 public:
  static constexpr std::array<SignalSpec, 2> kSignals{{
      {"s", "rad/s", "sliding surface s = e_dot + lambda e"},
      {"w", "rad/s^2", "super-twisting integral term, w_dot = -k2 sign(s), used by this command"},
  }};

  SuperTwistingController(const SuperTwistingParams& params, const NominalModel& model);
  [[nodiscard]] std::string_view name() const override { return "super-twisting"; }
  void reset(const Observation& first, const ReferenceSample& reference) override;
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample& reference,
                              double dt) override;
  [[nodiscard]] std::span<const SignalSpec> signals() const override { return kSignals; }
  void telemetry(std::span<double> values) const override;

 private:
  SuperTwistingParams params_;
  double w_ = 0.0;
  double s_ = 0.0;
  double w_used_ = 0.0;
};

[[nodiscard]] ControllerEntry super_twisting_entry();

}  // namespace cartpole
