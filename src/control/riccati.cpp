#include "cartpole/control/riccati.h"

#include <algorithm>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "cartpole/base/number_format.h"
#include "cartpole/model/eigenvalues.h"

namespace cartpole {

Eigen::MatrixXd dare_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                          const Eigen::MatrixXd& R, const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd btp = B.transpose() * P;
  return (R + btp * B).partialPivLu().solve(btp * A);
}

Eigen::MatrixXd dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                              const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                              const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd atpb = A.transpose() * P * B;
  return Q + A.transpose() * P * A - atpb * dare_gain(A, B, R, P) - P;
}

DareSolution solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                        const DareOptions& options) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd a = A;
  Eigen::MatrixXd g = B * R.llt().solve(B.transpose());  // G = B R^-1 B'
  Eigen::MatrixXd h = Q;
  for (int k = 1; k <= options.max_iterations; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> w(identity + g * h);  // W_k
    const Eigen::MatrixXd w_inv_a = w.solve(a);                       // W^-1 A_k
    const Eigen::MatrixXd w_inv_g = w.solve(g);                       // W^-1 G_k
    Eigen::MatrixXd h_next = h + a.transpose() * h * w_inv_a;
    g = g + a * w_inv_g * a.transpose();
    a = a * w_inv_a;
    h_next = 0.5 * (h_next + h_next.transpose());  // keep symmetry against rounding
    g = 0.5 * (g + g.transpose());
    if (!h_next.allFinite()) {
      throw RiccatiError("DARE: iterate not finite after " + std::to_string(k) +
                         " doubling steps ((A, B) not stabilizable?)");
    }
    const double change = (h_next - h).norm() / std::max(1.0, h_next.norm());
    h = h_next;
    if (change <= options.tolerance) {
      const Eigen::MatrixXd K = dare_gain(A, B, R, h);
      const double radius =
          eigenvalues(A - B * K).cwiseAbs().maxCoeff();  // closed-loop spectral radius
      if (!(radius < 1.0)) {
        throw RiccatiError("DARE: closed-loop spectral radius " + format_number(radius) +
                           " is not below 1 ((A, B) not stabilizable or (A, Q) not detectable)");
      }
      return {h, K, radius, k};
    }
  }
  throw RiccatiError("DARE: no convergence in " + std::to_string(options.max_iterations) +
                     " doubling steps");
}

}  // namespace cartpole
