#pragma once
// AFOTVSMC: adaptive full-order time-varying sliding mode control (paper
// Section II, after reference [22]).
//
//   s = e2 + lambda_dot + k (e1 + lambda)                                  (3)
//   sigma = s_dot + c1 G(s) atan(s) + c2 G(s) sig^eta(atan(s)),  G = 1 + s^2 (5)
//   u = -b^-1 (u_eq + u_sw)                                                (6)
//   u_eq = f + lambda_ddot + k (e2 + lambda_dot) - x_d_ddot
//          + c1 G(s) atan(s) + c2 G(s) sig^eta(atan(s))                    (7)
//   u_sw_dot = (a + rho_hat) sign(sigma)                                   (8)
//   rho_hat_dot = 0 if |sigma| <= nu, |sigma| / chi otherwise              (9)
//
// lambda(t) (4), which the paper leaves to [22], is the quartic on [0, t_f]
//   lambda = (1 - t/t_f)^3 (A + B t/t_f),  A = -e1(0),  B = 3A - t_f e2(0),
// zero for t > t_f: lambda(0) = -e1(0), lambda_dot(0) = -e2(0) so s(0) = 0
// (no reaching phase), and lambda, lambda_dot, lambda_ddot vanish at t_f.
// Under (6)-(8) the nominal closed loop is sigma = Delta - u_sw, hence
// sigma_dot = -(a + rho_hat) sign(sigma) + Delta_dot (the paper's (12) drops
// the derivative on Delta). sigma needs x2_dot: it is taken causally as the
// backward difference of the measured theta_dot over the last control period.

#include <array>
#include <string_view>

#include "cartpole/control/controller_entry.h"
#include "cartpole/control/nominal_controller.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole {

struct AfotvsmcParams {
  double k = 3.0;          // (3) [1/s]                                  (not in paper)
  double c1 = 5.0;         // (5)                                        (not in paper)
  double c2 = 4.0;         // (5)                                        (not in paper)
  double eta = 0.8;        // (5), 0 < eta < 1                           (not in paper)
  double a = 50.0;         // (8) [rad/s^3]                              (not in paper)
  double chi = 2.0;        // (9)                                        (not in paper)
  double nu = 0.05;        // (9) dead zone [rad/s^2]                    (not in paper)
  double t_f = 1.0;        // (4) end of lambda [s]                      (not in paper)
  double rho_hat0 = 0.1;   // rho_hat(0) [rad/s^3]                       (not in paper)
  double b_floor = 0.02;   // |b| floor as a fraction of |b(0)| (regularisation)
};

void describe_params(AfotvsmcParams& p, ParamVisitor& v);

// lambda(t) of (4) with its first two derivatives.
struct Lambda {
  double value = 0.0;
  double rate = 0.0;
  double accel = 0.0;
};

// The quartic lambda above for initial errors e1(0), e2(0).
[[nodiscard]] Lambda afotvsmc_lambda(double t, double t_f, double e1_0, double e2_0);

class AfotvsmcController final : public NominalController {
 public:
  AfotvsmcController(const AfotvsmcParams& params, const NominalModel& model);
  [[nodiscard]] std::string_view name() const override { return "afotvsmc"; }
  void reset(const Observation& first, const ReferenceSample& reference) override;
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample& reference,
                              double dt) override;
  // s (3), sigma (5), rho_hat (9).
  static constexpr std::array<SignalSpec, 3> kSignals{{
      {"s", "rad/s", "time-varying sliding surface (3)"},
      {"sigma", "rad/s^2", "full-order sliding manifold (5)"},
      {"rho_hat", "rad/s^3", "adaptive switching gain (9)"},
  }};
  [[nodiscard]] std::span<const SignalSpec> signals() const override { return kSignals; }
  void telemetry(std::span<double> values) const override;

 private:
  AfotvsmcParams params_;
  double t0_ = 0.0;
  double e1_0_ = 0.0;
  double e2_0_ = 0.0;
  double u_sw_ = 0.0;
  double rho_hat_ = 0.0;
  double previous_theta_dot_ = 0.0;
  bool has_previous_ = false;
  std::array<double, kSignals.size()> telemetry_{};
};

// Registry entry "afotvsmc".
[[nodiscard]] ControllerEntry afotvsmc_entry();

}  // namespace cartpole
