#pragma once
// Eigenvalues of a real square matrix, in one translation unit: Eigen's
// EigenSolver (Hessenberg reduction, real Schur form) costs ~15 s of
// compile time in every file that instantiates it.

#include <Eigen/Core>

namespace cartpole {

// The eigenvalues of `a` (n x n, n >= 1), in EigenSolver's order.
[[nodiscard]] Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a);

}  // namespace cartpole
