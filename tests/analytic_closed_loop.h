#pragma once
// A closed loop for controller tests: the rigid-body cart-pole
// (ExactModel::derivative) integrated by RK4, one step per control period
// with the force held (zero-order hold), the disturbance entering as the pole
// torque that adds exactly Delta to theta_ddot (as ExactPlant does). Returns
// what the tests judge: settling time, tail error, cart excursion.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "cartpole/control/controller.h"
#include "cartpole/model/exact_model.h"
#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/reference.h"

namespace cartpole::test {

struct LoopSetup {
  CartPoleParams truth;                 // the plant's parameters
  CartPoleState initial;                // z(0)
  ReferenceEntry reference = paper_reference_entry();         // theta_d(t), eq. (34) by default
  ParamSet reference_params;                                   // its parameters
  DisturbanceEntry disturbance = paper_disturbance_entry();   // Delta, eq. (33) by default
  ParamSet disturbance_params = ParamSet(PaperDisturbanceParams{});
  std::uint64_t seed = 0;                                      // of rand(1)
  double period = 1e-3;                 // control period T [s]
  double duration = 10.0;               // [s]
  double band = 0.02;                   // settling band on |e1| [rad]
  double tail_from = 5.0;               // start of the tail window [s]
};

struct LoopOutcome {
  double settling_time = NAN;  // first t after which |e1| < band at every sample [s]
  double max_abs_e1_tail = 0.0;     // max |theta - theta_d| for t >= tail_from [rad]
  double max_abs_theta_tail = 0.0;  // max |theta| for t >= tail_from [rad]
  double max_abs_theta = 0.0;       // max |theta| over the run [rad]
  double max_abs_x = 0.0;           // max |x| over the run [m]
  double max_abs_u = 0.0;           // max |u| over the run [N]
  double final_x = 0.0;             // x at the end [m]
  bool finite = true;               // no NaN or inf in the state
};

inline CartPoleState add(const CartPoleState& s, const CartPoleDerivative& d, double h) {
  return {s.x + h * d.x_dot, s.x_dot + h * d.x_ddot, s.theta + h * d.theta_dot,
          s.theta_dot + h * d.theta_ddot};
}

inline LoopOutcome run_loop(const LoopSetup& setup, Controller& controller) {
  const ExactModel plant(setup.truth);
  const std::unique_ptr<Reference> reference = setup.reference.make(setup.reference_params);
  const std::unique_ptr<Disturbance> disturbance_ptr = setup.disturbance.make(setup.disturbance_params, setup.seed);
  Disturbance& disturbance = *disturbance_ptr;
  CartPoleState z = setup.initial;
  const auto steps = static_cast<std::size_t>(std::llround(setup.duration / setup.period));
  const double T = setup.period;
  LoopOutcome out;
  double last_outside = -T;  // time of the last sample with |e1| >= band
  controller.reset({0.0, z.x, z.x_dot, z.theta, z.theta_dot},
                   reference->evaluate(0.0));
  for (std::size_t k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * T;
    const ReferenceSample ref = reference->evaluate(t);
    const double e1 = z.theta - ref.value;
    if (std::abs(e1) >= setup.band) last_outside = t;
    if (t >= setup.tail_from) {
      out.max_abs_e1_tail = std::max(out.max_abs_e1_tail, std::abs(e1));
      out.max_abs_theta_tail = std::max(out.max_abs_theta_tail, std::abs(z.theta));
    }
    out.max_abs_theta = std::max(out.max_abs_theta, std::abs(z.theta));
    out.max_abs_x = std::max(out.max_abs_x, std::abs(z.x));

    const double u = controller.update({t, z.x, z.x_dot, z.theta, z.theta_dot}, ref, T);
    out.max_abs_u = std::max(out.max_abs_u, std::abs(u));
    disturbance.begin_control_period();
    const auto derivative = [&](const CartPoleState& s, double time) {
      const double delta = disturbance.evaluate(s.theta, s.theta_dot, time);
      return plant.derivative(s, {u, plant.pole_torque_for_theta_accel(s.theta, delta)});
    };
    const CartPoleDerivative k1 = derivative(z, t);  // classical RK4
    const CartPoleDerivative k2 = derivative(add(z, k1, T / 2), t + T / 2);
    const CartPoleDerivative k3 = derivative(add(z, k2, T / 2), t + T / 2);
    const CartPoleDerivative k4 = derivative(add(z, k3, T), t + T);
    z = {z.x + T / 6 * (k1.x_dot + 2 * k2.x_dot + 2 * k3.x_dot + k4.x_dot),
         z.x_dot + T / 6 * (k1.x_ddot + 2 * k2.x_ddot + 2 * k3.x_ddot + k4.x_ddot),
         z.theta + T / 6 * (k1.theta_dot + 2 * k2.theta_dot + 2 * k3.theta_dot + k4.theta_dot),
         z.theta_dot + T / 6 * (k1.theta_ddot + 2 * k2.theta_ddot + 2 * k3.theta_ddot + k4.theta_ddot)};
    if (!std::isfinite(z.x + z.x_dot + z.theta + z.theta_dot)) {
      out.finite = false;
      return out;
    }
  }
  out.settling_time = last_outside + T;
  out.final_x = z.x;
  return out;
}

// The paper's tracking case: x_d of eq. (34) from theta(0) = 0.3,
// theta_dot(0) = -0.2, Delta of eq. (33) with seed `seed`, the paper's
// cart-pole as the truth.
inline LoopSetup paper_tracking_case(std::uint64_t seed) {
  LoopSetup s;
  s.initial.theta = 0.3;
  s.initial.theta_dot = -0.2;
  s.seed = seed;
  return s;
}

}  // namespace cartpole::test
