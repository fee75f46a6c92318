#pragma once
// Analytic plants integrated with classical RK4 at a fixed step.
//
// PaperPlant: the paper's own simulation, eq. (32) with the paper's b:
//   theta_ddot = f(x) + b_paper(x) u + Delta.       (2 states; no cart)
// ExactPlant: the full rigid-body cart-pole (exact_model.h), 4 states; the
//   disturbance enters as the pole torque that adds exactly Delta to
//   theta_ddot at the current state.

#include "cartpole/model/exact_model.h"
#include "cartpole/model/nominal_model.h"
#include "cartpole/plant/plant.h"
#include "cartpole/plant/plant_entry.h"

namespace cartpole {

class PaperPlant final : public Plant {
 public:
  explicit PaperPlant(const CartPoleParams& params);
  [[nodiscard]] std::string_view name() const override { return "paper"; }
  [[nodiscard]] bool has_cart() const override { return false; }
  void reset(const CartPoleState& initial) override;
  void step(const PlantInput& input, double dt) override;
  [[nodiscard]] CartPoleState state() const override;
  [[nodiscard]] double input_gain(double theta) const override { return model_.b(theta); }

 private:
  NominalModel model_;
  double theta_ = 0.0;
  double theta_dot_ = 0.0;
};

class ExactPlant final : public Plant {
 public:
  // tip_mass [kg]: a point mass at the pole tip, in the equations (exact_model.h).
  ExactPlant(const CartPoleParams& params, const Friction& friction, double tip_mass = 0.0);
  [[nodiscard]] std::string_view name() const override { return "exact"; }
  [[nodiscard]] bool has_cart() const override { return true; }
  void reset(const CartPoleState& initial) override;
  void step(const PlantInput& input, double dt) override;
  [[nodiscard]] CartPoleState state() const override { return state_; }
  [[nodiscard]] double input_gain(double theta) const override { return model_.input_gain(theta); }
  [[nodiscard]] const ExactModel& model() const { return model_; }

 private:
  ExactModel model_;
  CartPoleState state_;
};

// DoubleIntegratorPlant: theta_ddot = u + Delta (f = 0, b = 1), for checking
//   the fixed-time claim where its theory applies cleanly. No cart.
class DoubleIntegratorPlant final : public Plant {
 public:
  [[nodiscard]] std::string_view name() const override { return "double-integrator"; }
  [[nodiscard]] bool has_cart() const override { return false; }
  void reset(const CartPoleState& initial) override;
  void step(const PlantInput& input, double dt) override;
  [[nodiscard]] CartPoleState state() const override;
  [[nodiscard]] double input_gain(double) const override { return 1.0; }

 private:
  double theta_ = 0.0;
  double theta_dot_ = 0.0;
};

// Registry entries: "paper", "exact", "double-integrator".
[[nodiscard]] PlantEntry paper_plant_entry();
[[nodiscard]] PlantEntry exact_plant_entry();
[[nodiscard]] PlantEntry double_integrator_plant_entry();

// One classical RK4 step of the exact model with the generalized force held.
[[nodiscard]] CartPoleState rk4_step(const ExactModel& model, const CartPoleState& s,
                                     const GeneralizedForce& q, double dt);

}  // namespace cartpole
