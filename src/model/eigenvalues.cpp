#include "cartpole/model/eigenvalues.h"

#include <Eigen/Eigenvalues>

namespace cartpole {

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(a, /*computeEigenvectors=*/false).eigenvalues();
}

}  // namespace cartpole
