#pragma once
// Exact rigid-body cart-pole (uniform rod), generalized coordinates
// q = (x, theta), from the Lagrangian
//   T = 1/2 (m_c+m_p) x_dot^2 - m_p l cos(theta) x_dot theta_dot
//       + 1/2 (4/3) m_p l^2 theta_dot^2,        V = m_p g l cos(theta),
// giving   M(q) q_ddot + h(q, q_dot) = Q   with
//   M = [ m_c+m_p          -m_p l cos(theta) ]    h = [ m_p l sin(theta) theta_dot^2 ]
//       [ -m_p l cos(theta)  (4/3) m_p l^2   ]        [ -m_p g l sin(theta)          ]
//   Q = (F - c_x x_dot, tau - c_theta theta_dot)   (viscous friction optional).
// Eliminating x_ddot yields theta_ddot = f(x) + b_true(x) F with f equal to the
// paper's f of eq. (32) and b_true = b_paper / (m_c + m_p).
//
// With a point mass m_t at the tip (truth.tip_mass, engine truth), the pole
// is a rigid body (model/pole_body.h) of mass M = m_p + m_t, first moment
// about the pivot S = m_p l + m_t 2l and pivot inertia J = (4/3) m_p l^2 + m_t (2l)^2:
//   M = [ m_c+M         -S cos(theta) ]    h = [ S sin(theta) theta_dot^2 ]
//       [ -S cos(theta)   J           ]        [ -S g sin(theta)          ]
// (m_t = 0 gives the rod's expressions bit for bit.)

#include <Eigen/Core>

#include "cartpole/model/cartpole_params.h"
#include "cartpole/model/pole_body.h"

namespace cartpole {

// Full state of the cart-pole.
struct CartPoleState {
  double x = 0.0;          // cart position [m]
  double x_dot = 0.0;      // cart velocity [m/s]
  double theta = 0.0;      // pole angle from upright [rad]
  double theta_dot = 0.0;  // pole angular velocity [rad/s]
};

// Time derivative of CartPoleState.
struct CartPoleDerivative {
  double x_dot = 0.0;
  double x_ddot = 0.0;
  double theta_dot = 0.0;
  double theta_ddot = 0.0;
};

// Generalized forces acting on the cart-pole besides gravity.
struct GeneralizedForce {
  double cart_force = 0.0;   // F on the prismatic joint [N]
  double pole_torque = 0.0;  // tau on the revolute joint [N m]
};

struct Friction {
  double cart_viscous = 0.0;   // c_x [N s/m]
  double pivot_viscous = 0.0;  // c_theta [N m s/rad]
};

class ExactModel {
 public:
  explicit ExactModel(const CartPoleParams& params, const Friction& friction = {}, double tip_mass = 0.0);

  [[nodiscard]] const CartPoleParams& params() const { return params_; }
  // m_t [kg]; 0 = the uniform rod alone.
  [[nodiscard]] double tip_mass() const { return pole_.tip_mass; }
  // The pole with its tip mass: M [kg], S [kg m], J about the pivot [kg m^2].
  [[nodiscard]] const PoleBody& pole() const { return pole_; }

  // Joint-space inertia M(theta) [kg, kg m, kg m^2].
  [[nodiscard]] Eigen::Matrix2d mass_matrix(double theta) const;
  // Coriolis, centrifugal and gravity terms h(q, q_dot).
  [[nodiscard]] Eigen::Vector2d bias(const CartPoleState& s) const;
  // q_ddot = M^-1 (Q - h), friction included.
  [[nodiscard]] CartPoleDerivative derivative(const CartPoleState& s,
                                              const GeneralizedForce& q) const;
  // Pole torque that adds exactly `theta_ddot_increment` [rad/s^2] to
  // theta_ddot at angle theta: tau = delta / (M^-1)_{theta theta}.
  [[nodiscard]] double pole_torque_for_theta_accel(double theta,
                                                   double theta_ddot_increment) const;
  // True input gain d(theta_ddot)/dF [rad/(s^2 N)].
  [[nodiscard]] double input_gain(double theta) const;
  // Kinetic plus potential energy, pivot height as zero [J].
  [[nodiscard]] double energy(const CartPoleState& s) const;

 private:
  CartPoleParams params_;
  Friction friction_;
  PoleBody pole_;
};

}  // namespace cartpole
