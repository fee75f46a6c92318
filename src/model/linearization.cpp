#include "cartpole/model/linearization.h"

#include <cmath>

#include <unsupported/Eigen/MatrixFunctions>

namespace cartpole {

StateVector nominal_derivative(const NominalModel& model, const StateVector& z, double u) {
  const double theta = z(2);
  const double theta_dot = z(3);
  const double theta_ddot = model.f(theta, theta_dot) + model.b(theta) * u;  // (1), (32)
  double x_ddot = 0.0;  // double-integrator: no cart model
  if (model.kind() != NominalKind::kDoubleIntegrator) {
    const CartPoleParams& p = model.params();
    const double mpl = p.pole_mass * p.half_length();
    // First row of M q_ddot + h = Q (exact_model.h) solved for x_ddot.
    x_ddot = (u + mpl * (std::cos(theta) * theta_ddot -
                         std::sin(theta) * theta_dot * theta_dot)) /
             p.total_mass();
  }
  return {z(1), x_ddot, theta_dot, theta_ddot};
}

LinearModel linearize(const NominalModel& model, const StateVector& z, double u) {
  LinearModel lin{Eigen::Matrix4d::Zero(), Eigen::Vector4d::Zero()};
  lin.A(0, 1) = 1.0;
  lin.A(2, 3) = 1.0;
  if (model.kind() == NominalKind::kDoubleIntegrator) {
    lin.B(3) = 1.0;  // theta_ddot = u; x_ddot = 0
    return lin;
  }
  const CartPoleParams& p = model.params();
  const double theta = z(2);
  const double theta_dot = z(3);
  const double s = std::sin(theta);
  const double c = std::cos(theta);
  const double l = p.half_length();
  const double mp = p.pole_mass;
  const double m = p.total_mass();
  const double d = l * (4.0 / 3.0 - mp * c * c / m);                    // D
  const double d_prime = 2.0 * l * mp * c * s / m;                      // D'
  const double n = p.gravity * s - mp * l * theta_dot * theta_dot * c * s / m;  // N
  const double n_prime = p.gravity * c - mp * l * theta_dot * theta_dot * std::cos(2.0 * theta) / m;
  const double k = model.kind() == NominalKind::kPaper ? 1.0 : 1.0 / m;
  const double b = k * c / d;
  const double df_dtheta = (n_prime * d - n * d_prime) / (d * d);
  const double df_dtheta_dot = -2.0 * mp * l * theta_dot * c * s / (m * d);
  const double db_dtheta = -k * (s * d + c * d_prime) / (d * d);
  const double theta_ddot = n / d + b * u;

  lin.A(3, 2) = df_dtheta + u * db_dtheta;
  lin.A(3, 3) = df_dtheta_dot;
  lin.B(3) = b;
  lin.A(1, 2) = mp * l * (c * lin.A(3, 2) - s * theta_ddot - c * theta_dot * theta_dot) / m;
  lin.A(1, 3) = mp * l * (c * lin.A(3, 3) - 2.0 * s * theta_dot) / m;
  lin.B(1) = (1.0 + mp * l * c * b) / m;
  return lin;
}

LinearModel linearize_numerically(const Dynamics& dynamics, const StateVector& z, double u,
                                  double step) {
  LinearModel lin;
  for (int j = 0; j < 4; ++j) {
    StateVector plus = z;
    StateVector minus = z;
    plus(j) += step;
    minus(j) -= step;
    lin.A.col(j) = (dynamics(plus, u) - dynamics(minus, u)) / (2.0 * step);
  }
  lin.B = (dynamics(z, u + step) - dynamics(z, u - step)) / (2.0 * step);
  return lin;
}

LinearModel discretize_zoh(const LinearModel& continuous, double period) {
  Eigen::Matrix<double, 5, 5> augmented = Eigen::Matrix<double, 5, 5>::Zero();
  augmented.topLeftCorner<4, 4>() = continuous.A * period;
  augmented.topRightCorner<4, 1>() = continuous.B * period;
  const Eigen::Matrix<double, 5, 5> phi = augmented.exp();
  return {phi.topLeftCorner<4, 4>(), phi.topRightCorner<4, 1>()};
}

}  // namespace cartpole
