#include "cartpole/model/exact_model.h"

#include <cmath>

#include <Eigen/LU>

namespace cartpole {

ExactModel::ExactModel(const CartPoleParams& params, const Friction& friction, double tip_mass)
    : params_(params), friction_(friction), pole_{params.pole_mass, params.pole_length, tip_mass} {}

// Each tip term is added to the rod's, so m_t = 0 leaves the rod's bits;
// the cart's entry adds m_t to m_c + m_p.
Eigen::Matrix2d ExactModel::mass_matrix(double theta) const {
  const double coupling = -pole_.first_moment() * std::cos(theta);
  Eigen::Matrix2d m;
  m << params_.total_mass() + pole_.tip_mass, coupling, coupling, pole_.hinge_inertia();
  return m;
}

Eigen::Vector2d ExactModel::bias(const CartPoleState& s) const {
  const double sin_t = std::sin(s.theta);
  const double centrifugal = pole_.first_moment() * sin_t * s.theta_dot * s.theta_dot;
  return {centrifugal, -pole_.gravity_moment(params_.gravity) * sin_t};
}

CartPoleDerivative ExactModel::derivative(const CartPoleState& s,
                                          const GeneralizedForce& q) const {
  const Eigen::Vector2d generalized(q.cart_force - friction_.cart_viscous * s.x_dot,
                                    q.pole_torque - friction_.pivot_viscous * s.theta_dot);
  const Eigen::Vector2d q_ddot = mass_matrix(s.theta).inverse() * (generalized - bias(s));
  return {s.x_dot, q_ddot.x(), s.theta_dot, q_ddot.y()};
}

double ExactModel::pole_torque_for_theta_accel(double theta, double theta_ddot_increment) const {
  const Eigen::Matrix2d m = mass_matrix(theta);
  // (M^-1)_{theta theta} = M_xx / det M.
  const double inv_tt = m(0, 0) / m.determinant();
  return theta_ddot_increment / inv_tt;
}

double ExactModel::input_gain(double theta) const {
  const Eigen::Matrix2d m = mass_matrix(theta);
  // (M^-1)_{theta x} = -M_xtheta / det M.
  return -m(0, 1) / m.determinant();
}

double ExactModel::energy(const CartPoleState& s) const {
  const Eigen::Vector2d q_dot(s.x_dot, s.theta_dot);
  const double kinetic = 0.5 * q_dot.dot(mass_matrix(s.theta) * q_dot);
  return kinetic + pole_.gravity_moment(params_.gravity) * std::cos(s.theta);
}

}  // namespace cartpole
