#pragma once
// EndStopConstraint: the two ends of the rail as a unilateral constraint on
// the cart's prismatic joint, solved by Bullet's multibody constraint solver
// with the rest of the body (so an impact also kicks the pole, through the
// articulated body's inverse inertia).
//
// Bullet's own btMultiBodyJointLimitConstraint is inelastic, and contact
// restitution mixes its speculative gap into the rebound speed (read in
// btMultiBodyConstraintSolver.cpp); this one applies Newton's impact law on
// the joint. Per step of dt, for each end (gap g >= 0 while on the rail,
// approach speed v_n = -dg/dt):
//   g - v_n dt < 0 or g < 0   the stop is touched this step: one row;
//   first touching step, v_n > kMinImpactSpeed: an impact; the row asks
//     dg/dt = e v_n after the step (e = restitution) and is logged;
//   otherwise (resting against the stop, or a slow touch): inelastic, the
//     row asks dg/dt = kPushOut max(0, -g) / dt (pushes out what the step
//     went past the stop, no bounce).
// The row's impulse is >= 0 (the stop pushes, never pulls). With Bullet's
// RK4 the step's positions are integrated before constraints, so the cart
// passes the stop by at most v_n dt before it rebounds.

#include <cstddef>

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace cartpole {

class EndStopConstraint final : public btMultiBodyConstraint {
 public:
  // The stops sit at joint positions -half_length and +half_length of `link`.
  EndStopConstraint(btMultiBody* body, int link, double half_length, double restitution);

  // Slower touches are resting contact: no bounce, not counted [m/s]. As
  // Bullet's own restitution threshold (btContactSolverInfo's
  // m_restitutionVelocityThreshold, 0.2 m/s): below it a cart pushed into
  // the stop would chatter, each step's push feeding the next bounce.
  static constexpr double kMinImpactSpeed = 0.2;
  // Fraction of a penetration removed per step while resting.
  static constexpr double kPushOut = 0.2;

  void finalizeMultiDof() override;
  [[nodiscard]] int getIslandIdA() const override;
  [[nodiscard]] int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw* /*drawer*/) override {}

  // Forgets contacts and impacts (on the plant's reset).
  void reset();
  [[nodiscard]] std::size_t impacts() const { return impacts_; }
  [[nodiscard]] double max_impact_speed() const { return max_impact_speed_; }

 private:
  double half_length_;
  double restitution_;
  bool touching_[2] = {false, false};  // lower, upper
  std::size_t impacts_ = 0;
  double max_impact_speed_ = 0.0;
};

}  // namespace cartpole
