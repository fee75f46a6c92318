#pragma once
// BulletPlant: the cart-pole as a Bullet btMultiBody, the project's ground truth.
//
//   M(q) q_ddot + h(q, q_dot) = Q,  q = (x, theta), solved by Bullet's
//   articulated-body algorithm (not by ExactModel), with per step of dt [s]:
//     Q_x     = F - c_x x_dot                                         [N]
//     Q_theta = Delta / (M^-1)_{theta theta}(theta) - c_theta theta_dot [N m]
//   both evaluated at the step's start state and held over the step; the
//   Q_theta term adds exactly Delta [rad/s^2] to theta_ddot at that state.
//   In:  PlantInput {F = cart_force [N], Delta = pole_disturbance [rad/s^2]}.
//   Out: state() = (x [m], x_dot [m/s], theta [rad], theta_dot [rad/s]) read
//        back from the joints, in the convention of cartpole_params.h.
//
// Engine layout (as assets/cartpole.urdf): world z up, gravity (0, 0, -g);
// fixed base; link 0 = cart, prismatic along +x (joint position = x); link 1
// = pole, revolute about -y (joint position = theta), centre of mass l above
// the pivot at theta = 0. With truth.pole_segments = N > 1 links 1..N are
// the segments of model/flexible_pole.h, each on a revolute joint about -y
// at the far end of the one before; link 1's joint stays theta (the
// encoder), links 2..N carry the bending springs, unmodelled and unobserved.
// No collision shapes unless a constraint or contact needs them (below).
//
// Bullet defaults that would corrupt a ground truth, each switched off here
// and tested in tests/test_bullet_plant.cpp:
//   - link damping 0.04 (linear and angular, applied to every link's
//     spatial velocity inside the articulated-body algorithm) -> 0;
//   - joint velocity clamp at 100 (m/s or rad/s) -> +infinity;
//   - sleeping (canSleep) -> off;
//   - stepSimulation's fixed 1/60 s substep with interpolation -> exactly one
//     internal step of dt (stepSimulation(dt, 0, dt));
//   - Bullet clears joint forces after every step -> re-applied every step().
// Integrators:
//   kRk4   Bullet's classical RK4 (btMultiBody::useRK4Integration): the same
//          stages as rk4_step of the exact equations, so the two agree to
//          rounding (about 1e-12 rad over 10 s at dt = 1e-3). Bullet's RK4
//          branch allocates three scratch arrays per step internally.
//   kEuler Bullet's default: v += dt a(q, v), then q += dt v. First order, and
//          not symplectic here (velocity form with a theta-dependent M), so
//          the energy error drifts with time instead of staying bounded.
// step() itself allocates nothing (without dry friction; with it Bullet's
// constraint solver runs and may use its own scratch).
//
// Dry friction (EngineTruth, docs/truth.md), only when a key is > 0: one
// btMultiBodyJointMotor per joint with target velocity 0 and a maximum
// impulse of friction * dt per step. The solver applies the impulse that
// stops the joint if it is within that bound, else the bound: Coulomb
// friction, exact stiction. The cart's bound is cart_static * dt while
// |x_dot| <= kRestSpeed, cart_coulomb * dt otherwise.
//
// End stops (track.end_stop = "bumper"): EndStopConstraint
// (src/plant/end_stop_constraint.h), Newton impacts of restitution e on the
// cart's joint, solved with the whole body. Pole contact (truth.pole_contact):
// a capsule per segment against a static box whose top is pivot_height below
// the pivot, through Bullet's contact solver (no bounce, friction 0.3).

#include <memory>
#include <string_view>

#include <Eigen/Core>

#include "cartpole/model/exact_model.h"
#include "cartpole/model/flexible_pole.h"
#include "cartpole/plant/bullet_integrator.h"
#include "cartpole/plant/plant.h"
#include "cartpole/plant/truth.h"

namespace cartpole {

class BulletPlant final : public Plant {
 public:
  // Throws std::invalid_argument unless the masses and the pole length are
  // finite and > 0 and gravity is finite (Bullet would silently misbehave).
  // Also throws unless every EngineTruth value is finite and >= 0 and a
  // non-zero cart_static is >= cart_coulomb.
  BulletPlant(const CartPoleParams& truth, const Friction& friction, BulletIntegrator integrator,
              const EngineTruth& engine = {});
  ~BulletPlant() override;
  BulletPlant(const BulletPlant&) = delete;
  BulletPlant& operator=(const BulletPlant&) = delete;
  BulletPlant(BulletPlant&&) noexcept;
  BulletPlant& operator=(BulletPlant&&) noexcept;

  [[nodiscard]] std::string_view name() const override { return "bullet"; }
  [[nodiscard]] bool has_cart() const override { return true; }
  // Sets joint positions and velocities and clears every force Bullet holds.
  void reset(const CartPoleState& initial) override;
  // One Bullet step of dt [s]; throws std::invalid_argument unless dt is
  // finite and larger than Bullet's fuzzy-zero step (DBL_EPSILON s), below
  // which Bullet silently does nothing.
  void step(const PlantInput& input, double dt) override;
  [[nodiscard]] CartPoleState state() const override;
  [[nodiscard]] double input_gain(double theta) const override { return model_.input_gain(theta); }
  [[nodiscard]] bool has_end_stops() const override { return dry_.has_end_stops(); }
  [[nodiscard]] ImpactLog impacts() const override;

  // The same truth as exact equations, for energy and the disturbance torque.
  [[nodiscard]] const ExactModel& model() const { return model_; }
  // Pole tip from Bullet's own forward kinematics, world frame (z up) [m].
  [[nodiscard]] Eigen::Vector3d pole_tip_position() const;
  // The flexible pole's segments, stiffness and damping (rigid: 1 segment).
  [[nodiscard]] const FlexiblePole& pole() const { return pole_; }
  // Relative angle of bending joint `joint` (0 .. segments - 2) [rad];
  // reset() straightens the pole, set_bending_angle() bends it (at rest),
  // for experiments on the bending modes.
  [[nodiscard]] double bending_angle(int joint) const;
  [[nodiscard]] std::size_t bending_joints() const override;
  void bending(std::span<double> angles) const override;
  void set_bending_angle(int joint, double angle);
  // Kinetic energy of the whole body, from Bullet's own link velocities
  // (sum of m v^2/2 + omega^T I omega/2), and the potential energy of the
  // bending springs, k q^2 / 2 summed [J]. Not for the per-step loop.
  [[nodiscard]] double kinetic_energy() const;
  [[nodiscard]] double spring_energy() const;
  // Radius of the pole's collision capsules (truth.pole_contact) [m].
  static constexpr double kPoleRadius = 0.01;
  // Below this cart speed the stiction bound applies [m/s].
  static constexpr double kRestSpeed = 1e-9;

 private:
  struct Engine;  // Bullet objects; keeps Bullet headers out of this header.

  ExactModel model_;
  Friction friction_;
  EngineTruth dry_;
  FlexiblePole pole_;
  double spring_lead_;  // beta of model/flexible_pole.h for the integrator
  std::unique_ptr<Engine> engine_;
};

}  // namespace cartpole
