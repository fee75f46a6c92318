#pragma once
// Discrete-time algebraic Riccati equation (DARE) and the LQR gain.
//
//   P = Q + A'PA - A'PB (R + B'PB)^-1 B'PA                          (DARE)
//   K = (R + B'PB)^-1 B'PA,   u_k = -K z_k minimizes sum z'Qz + u'Ru
//
// Solved by the structured doubling algorithm (SDA; E. K.-W. Chu, H.-Y. Fan,
// W.-W. Lin, "A structure-preserving doubling algorithm for continuous-time
// algebraic Riccati equations", Linear Algebra Appl. 396 (2005), and
// W.-W. Lin, S.-F. Xu, SIAM J. Matrix Anal. Appl. 28 (2006) for the DARE):
// with G = B R^-1 B', A_0 = A, G_0 = G, H_0 = Q and W_k = I + G_k H_k,
//   A_k+1 = A_k W_k^-1 A_k
//   G_k+1 = G_k + A_k W_k^-1 G_k A_k'
//   H_k+1 = H_k + A_k' H_k W_k^-1 A_k
// H_k converges quadratically to the stabilizing P when (A, B) is
// stabilizable and (A, Q^1/2) detectable; after k steps it equals the value
// iteration P_{j+1} = Q + A'P_j A - ... after 2^k steps from P_0 = Q.
//
// Failure is an error (RiccatiError), never a silent gain: no convergence
// within the iteration limit, a non-finite iterate, or a closed loop
// A - BK whose spectral radius is not below 1 (the symptom of a pair that is
// not stabilizable or not detectable, e.g. the double-integrator nominal,
// whose cart states are uncontrollable).

#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace cartpole {

class RiccatiError : public std::runtime_error {
 public:
  explicit RiccatiError(const std::string& message) : std::runtime_error(message) {}
};

struct DareOptions {
  int max_iterations = 100;   // doubling steps (each doubles the horizon)
  double tolerance = 1e-13;   // on ||H_k+1 - H_k||_F / max(1, ||H_k+1||_F)
};

struct DareSolution {
  Eigen::MatrixXd P;       // stabilizing solution, n x n, symmetric
  Eigen::MatrixXd K;       // gain, m x n
  double spectral_radius;  // of A - BK, < 1
  int iterations;          // doubling steps taken
};

// Solves the DARE for A (n x n), B (n x m), Q (n x n, symmetric >= 0) and
// R (m x m, symmetric > 0). Throws RiccatiError as described above.
[[nodiscard]] DareSolution solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                      const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                      const DareOptions& options = {});
// K = (R + B'PB)^-1 B'PA.
[[nodiscard]] Eigen::MatrixXd dare_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                        const Eigen::MatrixXd& R, const Eigen::MatrixXd& P);
// Q + A'PA - A'PB (R + B'PB)^-1 B'PA - P: zero at a solution.
[[nodiscard]] Eigen::MatrixXd dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                            const Eigen::MatrixXd& P);

}  // namespace cartpole
