#pragma once
// AFTSMC-DO: adaptive fixed-time terminal sliding mode control with a
// low-pass disturbance observer (paper Section III).
//
//   e1 = x1 - x_d,  e2 = x2 - x_d_dot                                    (2)
//   s  = e2 + alpha1 e1 + alpha2 sig^{p/q}(e1)                           (17)
//   s_dot = x2_dot - x_d_ddot + alpha1 e2 + alpha2 (p/q)|e1|^{(p-q)/q} e2   (18)
//   sigma = s_dot + k1 sig^{gamma1}(s) + k2 sig^{gamma2}(s)             (19)
//   rho_hat_dot = (rho_max - rho_hat) |sigma| / chi                      (25)
//
// Control law, "corrected" (the default): with
//   u_s = x_d_ddot - alpha1 e2 - alpha2 (p/q)|e1|^{(p-q)/q} e2
//         - k1 sig^{gamma1}(s) - k2 sig^{gamma2}(s)
//   u   = b^-1 (-f + u_s - rho_hat sat(sigma/delta) - Delta_hat)
// the nominal closed loop is
//   s_dot = -k1 sig^{gamma1}(s) - k2 sig^{gamma2}(s) - rho_hat sat(sigma/delta)
//           + (Delta - Delta_hat),
// i.e. sigma = -rho_hat sat(sigma/delta) + Delta_tilde, the relation the proof
// of (29)-(31) needs. Law "printed" is (21)-(22) letter for letter:
//   u = -b^-1 (f + u_s_printed + rho_hat sat(sigma/delta) + Delta_hat), with
//   u_s_printed = x_d_ddot - alpha1 e2 - alpha2 (p/q)|e1|^{(p-q)/q} e2
//                 + k1 sig^{gamma1}(s) + k2 sig^{gamma2}(s)               (22)
// which doubles the feed-forward terms instead of cancelling them
// (docs/paper-notes.md, "Eq. 21-22").
//
// sigma needs x2_dot, which no sensor gives. Two causal estimates
// (sigma_estimator, docs/paper-notes.md, "sigma causally"):
//   implicit (default)  x2_dot from the model, the observer and its error
//                       estimate, under the command sigma selects (solve_sigma)
//   lowpass             s_dot from the measured s: its backward difference
//                       through a first-order low-pass of time constant
//                       sigma_tau, s_dot_hat += T/(sigma_tau + T) (ds/T - s_dot_hat)
//                       (one period late, no model).

#include <array>
#include <string_view>

#include "cartpole/control/controller_entry.h"
#include "cartpole/control/nominal_controller.h"
#include "cartpole/control/disturbance_observer.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole {

enum class AftsmcLaw { kCorrected, kPrinted };
enum class SigmaEstimator { kImplicit, kLowPass };

struct AftsmcDoParams {
  double alpha1 = 3.0;     // (17) [1/s]
  double alpha2 = 2.0;     // (17)
  double p = 3.0;          // (17) exponent numerator, p > q > 0
  double q = 2.0;          // (17) exponent denominator
  double k1 = 5.0;         // (19)
  double k2 = 4.0;         // (19)
  double gamma1 = 0.8;     // (19), 0 < gamma1 < 1
  double gamma2 = 1.3;     // (19), gamma2 > 1
  double tau = 0.02;       // (16) observer time constant [s]         (not in paper)
  double delta = 0.05;     // (21) boundary layer of sat [rad/s^2]    (not in paper)
  double rho_max = 5.0;    // (23) barrier bound [rad/s^2]            (not in paper)
  double chi = 5.0;        // (25) adaptation constant                (not in paper)
  double rho_hat0 = 0.1;   // rho_hat(0) [rad/s^2], < rho_max         (not in paper)
  double b_floor = 0.02;   // |b| floor as a fraction of |b(0)| (regularisation)
  AftsmcLaw law = AftsmcLaw::kCorrected;
  SigmaEstimator sigma_estimator = SigmaEstimator::kImplicit;  // (not in paper)
  double sigma_tau = 0.01;  // lowpass time constant [s]          (not in paper)
};

void describe_params(AftsmcDoParams& p, ParamVisitor& v);

// Tracking errors of (2).
struct TrackingError {
  double e1 = 0.0;  // [rad]
  double e2 = 0.0;  // [rad/s]
};

// s of (17).
[[nodiscard]] double aftsmc_surface(const AftsmcDoParams& p, const TrackingError& e);
// alpha1 e2 + alpha2 (p/q)|e1|^{(p-q)/q} e2: the part of (18) besides x2_dot - x_d_ddot.
[[nodiscard]] double aftsmc_surface_rate_terms(const AftsmcDoParams& p, const TrackingError& e);
// k1 sig^{gamma1}(s) + k2 sig^{gamma2}(s) of (19).
[[nodiscard]] double aftsmc_reaching_terms(const AftsmcDoParams& p, double s);
// The command u for given f, b (already regularised), errors, reference,
// sigma, rho_hat and Delta_hat, by the chosen law (21)-(22).
[[nodiscard]] double aftsmc_command(const AftsmcDoParams& p, double f, double b,
                                    const TrackingError& e, const ReferenceSample& ref,
                                    double sigma, double rho_hat, double delta_hat);
// Solves sigma = a - rho_hat sat(sigma / delta) for sigma (unique: the right
// side is non-increasing in sigma). Used to evaluate (19) under the command it
// determines, so the discrete loop has no one-period sigma -> u -> sigma lag.
[[nodiscard]] double solve_sigma(double a, double rho_hat, double delta);
// One step of (25), integrated exactly over `period` with |sigma| held:
// rho_max - rho_hat decays by exp(-|sigma| T / chi), so rho_hat < rho_max.
[[nodiscard]] double adapt_rho_hat(const AftsmcDoParams& p, double rho_hat, double sigma,
                                   double period);

class AftsmcDoController final : public NominalController {
 public:
  AftsmcDoController(const AftsmcDoParams& params, const NominalModel& model);
  [[nodiscard]] std::string_view name() const override { return "aftsmc-do"; }
  void reset(const Observation& first, const ReferenceSample& reference) override;
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample& reference,
                              double dt) override;
  // s (17), sigma (19), rho_hat (25), delta_hat (16).
  static constexpr std::array<SignalSpec, 4> kSignals{{
      {"s", "rad/s", "sliding surface (17)"},
      {"sigma", "rad/s^2", "sliding manifold (19), as sigma_estimator estimates it"},
      {"rho_hat", "rad/s^2", "adaptive switching gain used in this command (25)"},
      {"delta_hat", "rad/s^2", "disturbance observer estimate (16)"},
  }};
  [[nodiscard]] std::span<const SignalSpec> signals() const override { return kSignals; }
  void telemetry(std::span<double> values) const override;

 private:
  // sigma of (19) by the chosen estimator (header).
  [[nodiscard]] double implicit_sigma(double f, double b, const TrackingError& e, const ReferenceSample& ref,
                                      double s, double delta_hat, double dt) const;
  double lowpass_sigma(double s, double dt);

  AftsmcDoParams params_;
  DisturbanceObserver observer_;
  double rho_hat_ = 0.0;
  double previous_delta_hat_ = 0.0;
  double previous_s_ = 0.0;
  double s_dot_hat_ = 0.0;  // lowpass estimator's state
  bool has_previous_ = false;
  std::array<double, kSignals.size()> telemetry_{};
};

// Registry entry "aftsmc-do".
[[nodiscard]] ControllerEntry aftsmc_do_entry();

}  // namespace cartpole
