#pragma once
// PID on the pole angle with the nominal model's feed-forward (computed
// torque; e.g. Spong, Hutchinson, Vidyasagar, "Robot Modeling and Control",
// 2006, Sec. 8.3). With the nominal model x2_dot = f(x) + b(x) u (eq. 1, 32):
//
//   e     = theta - theta_d',   e_dot = theta_dot - theta_d_dot       (cf. eq. 2)
//   u     = b^-1 (-f + theta_d_ddot - kp e - kd e_dot - ki I),   I = int e dt
//   nominal closed loop (x2_dot = f + b u + Delta):
//     e_ddot + kd e_dot + kp e + ki I = Delta,
//   i.e. e''' + kd e'' + kp e' + ki e = Delta_dot, stable iff kp, kd > 0 and
//   0 <= ki < kp kd (Routh-Hurwitz); check() enforces it. A constant Delta
//   leaves e -> 0 when ki > 0.
// b is regularized as in the other laws: |b| is raised to at least
// b_floor |b(0)| (regularized_gain, sliding_math.h).
//
// Anti-windup by conditional integration (Astrom & Hagglund, "Advanced PID
// Control", ISA 2006, Sec. 3.5): the integral is frozen in a period when
//   |e| >= integral_band (a large error, e.g. the paper's initial
//       theta - x_d = -1.45 rad, would otherwise charge I during the approach
//       and throw the pole past pi/2, where b = 0 and the regularized command
//       traps it; integral_band = 0 disables this condition), or
//   u_limit > 0 and the command is clamped to [-u_limit, u_limit] and
//       integrating e would drive it further into the limit, (-ki e / b) u > 0.
// I is integrated by forward Euler, I_k+1 = I_k + e_k T, and u_k uses I_k.
// u_limit = 0: no clamp.

// Optional outer cart loop (kx, kx_dot; 0 = off). It shifts the angle
// reference by a small angle,
//   theta_d' = theta_d + clamp(kx x + kx_dot x_dot, -shift_limit, shift_limit).
// Sign, from the upright linearization (linearization.h): holding the pole at
// a constant theta = delta needs theta_ddot = 0, i.e. u = -A[3][2] delta / B[3],
// and then x_ddot = (A[1][2] - B[1] A[3][2] / B[3]) delta = -A[3][2] / ((m_c+m_p) B[3]) delta,
// which is -g delta for the exact gain (-g delta / (m_c+m_p) for the paper's b):
// a pole leaning to theta > 0 (tip toward -x) is held by a cart accelerating
// toward -x. So with the inner loop settled, x_ddot ~ -g (kx x + kx_dot x_dot):
// kx, kx_dot > 0 bring the cart back, with natural frequency sqrt(g kx) and
// damping ratio kx_dot sqrt(g / (4 kx)). Keep sqrt(g kx) well below the inner
// loop's bandwidth (~sqrt(kp)). On plants without a cart (obs.x is NaN) the
// shift is 0.

#include <array>
#include <string>
#include <string_view>

#include "cartpole/base/params.h"
#include "cartpole/control/controller_entry.h"
#include "cartpole/control/nominal_controller.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole {

struct PidParams {
  // Defaults: e'' + kd e' + kp e = 0 has poles -5 and -60 [1/s]; the slow
  // one sets the approach (like smc's lambda = 5: on the paper's case the
  // pole peaks at 1.46 rad, below pi/2), the fast one the stiffness against
  // the paper-b mismatch (0.1/1.1) f ~ 2.3 rad/s^2. With ki the other roots
  // of s^3 + 65 s^2 + 300 s + 500 are -2.42 +- 1.56j (and -60.2).
  double kp = 300.0;            // proportional [1/s^2]
  double ki = 500.0;            // integral [1/s^3], < kp kd
  double kd = 65.0;             // derivative [1/s]
  double integral_band = 0.05;  // integrate only while |e| < integral_band [rad]; 0 = always
  double u_limit = 0.0;         // anti-windup clamp |u| <= u_limit [N]; 0 = none
  double kx = 0.0;              // outer loop on x [rad/m]; 0 = off
  double kx_dot = 0.0;          // outer loop on x_dot [rad s/m]; 0 = off
  double shift_limit = 0.1;     // largest |theta_d' - theta_d| [rad]
  double b_floor = 0.02;        // |b| floor as a fraction of |b(0)|
};

void describe_params(PidParams& params, ParamVisitor& visitor);

// u of the law above for given f, b (already regularised), errors, the
// reference acceleration and the integral I.
[[nodiscard]] double pid_command(const PidParams& p, double f, double b, double e, double e_dot,
                                 double theta_d_ddot, double integral);

class PidController final : public NominalController {
 public:
  static constexpr std::array<SignalSpec, 2> kSignals{{
      {"integral", "rad s", "I = int (theta - theta_d') dt used by this command"},
      {"theta_shift", "rad", "theta_d' - theta_d from the outer cart loop"},
  }};

  PidController(const PidParams& params, const NominalModel& model);
  [[nodiscard]] std::string_view name() const override { return "pid"; }
  void reset(const Observation& first, const ReferenceSample& reference) override;
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample& reference,
                              double dt) override;
  [[nodiscard]] std::span<const SignalSpec> signals() const override { return kSignals; }
  void telemetry(std::span<double> values) const override;

 private:
  PidParams params_;
  double integral_ = 0.0;
  double integral_used_ = 0.0;
  double theta_shift_ = 0.0;
};

[[nodiscard]] ControllerEntry pid_entry();

}  // namespace cartpole
