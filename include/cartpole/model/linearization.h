#pragma once
// The 4-state nominal cart-pole, z = (x, x_dot, theta, theta_dot), input u
// (cart force [N]), and its linearization.
//
// Dynamics z_dot = F(z, u):
//   theta_ddot = f(theta, theta_dot) + b(theta) u             (paper eq. 1, 32)
// with f, b taken from the NominalModel, so a "paper" nominal keeps the
// paper's b (1.1x the rigid-body gain) and an "exact" one the true gain. The
// cart follows from the first row of the rigid-body equations M q_ddot + h = Q
// of exact_model.h with the nominal parameters, given that theta_ddot:
//   (m_c+m_p) x_ddot - m_p l cos(theta) theta_ddot + m_p l sin(theta) theta_dot^2 = u
//   x_ddot = (u + m_p l (cos(theta) theta_ddot - sin(theta) theta_dot^2)) / (m_c+m_p)
// For the double-integrator nominal (f = 0, b = 1) there is no cart model:
// x_ddot = 0, so the cart states are uncontrollable in its linearization.
//
// Jacobians A = dF/dz (4x4), B = dF/du (4x1) at (z, u), analytic (below) or
// by central differences of any dynamics function (the same procedure
// measures the Jacobian of the Bullet engine). With
//   D(theta)  = l (4/3 - m_p cos^2(theta) / (m_c+m_p))              (32)
//   D'(theta) = 2 l m_p cos(theta) sin(theta) / (m_c+m_p)
//   N = g sin(theta) - m_p l theta_dot^2 cos(theta) sin(theta) / (m_c+m_p),  f = N / D
//   df/dtheta     = (N' D - N D') / D^2,
//                   N' = g cos(theta) - m_p l theta_dot^2 cos(2 theta) / (m_c+m_p)
//   df/dtheta_dot = -2 m_p l theta_dot cos(theta) sin(theta) / ((m_c+m_p) D)
//   b = k cos(theta) / D (k = 1 paper, 1/(m_c+m_p) exact),
//   db/dtheta     = -k (sin(theta) D + cos(theta) D') / D^2
// and theta_ddot_theta = df/dtheta + u db/dtheta, the rows are
//   A[0] = (0, 1, 0, 0),  A[2] = (0, 0, 0, 1)
//   A[3] = (0, 0, theta_ddot_theta, df/dtheta_dot),            B[3] = b
//   A[1] = (0, 0, m_p l (cos A[3][2] - sin theta_ddot - cos theta_dot^2) / (m_c+m_p),
//                 m_p l (cos A[3][3] - 2 sin theta_dot) / (m_c+m_p)),
//   B[1] = (1 + m_p l cos(theta) b) / (m_c+m_p).
// At upright (z = 0, u = 0) with D0 = l (4/3 - m_p/(m_c+m_p)):
//   A[3][2] = g / D0, B[3] = b(0), A[1][2] = m_p l g / ((m_c+m_p) D0),
//   B[1] = (1 + m_p l b(0)) / (m_c+m_p).
//
// Zero-order hold at period T (u held over the period):
//   exp([[A, B], [0, 0]] T) = [[A_d, B_d], [0, 1]].

#include <complex>
#include <functional>

#include <Eigen/Core>

#include "cartpole/model/nominal_model.h"

namespace cartpole {

// z = (x [m], x_dot [m/s], theta [rad], theta_dot [rad/s]).
using StateVector = Eigen::Vector4d;
// Any dynamics z_dot = F(z, u).
using Dynamics = std::function<StateVector(const StateVector& z, double u)>;

// z_dot = A z + B u (continuous) or z_k+1 = A z_k + B u_k (discrete), about
// the point where it was taken.
struct LinearModel {
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
};

// F(z, u) of the nominal model, as above.
[[nodiscard]] StateVector nominal_derivative(const NominalModel& model, const StateVector& z,
                                             double u);
// Analytic A, B of the nominal model at (z, u).
[[nodiscard]] LinearModel linearize(const NominalModel& model, const StateVector& z, double u);
// A, B by central differences of `dynamics` at (z, u): column j is
// (F(z + h_j e_j, u) - F(z - h_j e_j, u)) / (2 h_j), with h_j = step, and
// B = (F(z, u + step) - F(z, u - step)) / (2 step). Truncation error O(step^2).
[[nodiscard]] LinearModel linearize_numerically(const Dynamics& dynamics, const StateVector& z,
                                                double u, double step);
// Zero-order-hold discretization of a continuous model at period T [s] > 0.
[[nodiscard]] LinearModel discretize_zoh(const LinearModel& continuous, double period);

}  // namespace cartpole
