#pragma once
// Restarted GMRES with a right preconditioner that is a factorized LinearSolver (its solve() is
// M^-1): the Krylov solve of inexact Newton, where M is the factorization of an earlier tangent.
// Right preconditioning keeps the residual GMRES minimizes the true one, |b - A x|, so the
// forcing-term test |b - A x| <= rtol |b| is exact, not a preconditioned estimate.
//
// Calling order: construct once (the Krylov basis is allocated on the first solve and kept);
// per Newton iteration M.factorize(...) when the preconditioner is renewed (the caller's
// business) and solve(A, M, b, x, rtol, max_iterations). A must be stored in full (both
// triangles), as the fields assemble it. x starts from zero.
#include <Eigen/Dense>

#include "core/la/LinearSolver.hpp"
#include "core/la/SparseMatrix.hpp"

namespace fsci::core {

struct GmresResult {
  int iterations = 0;              // matrix-vector products (= preconditioner solves)
  double relative_residual = 1.0;  // |b - A x| / |b| at the end
  bool converged = false;          // relative_residual <= rtol
};

class PreconditionedGmres {
 public:
  explicit PreconditionedGmres(int restart = 30) : restart_(restart) {}
  GmresResult solve(const SparseMatrix& A, LinearSolver& M, const Eigen::VectorXd& b,
                    Eigen::VectorXd& x, double rtol, int max_iterations);

 private:
  int restart_;
  Eigen::MatrixXd V_;  // Krylov basis, n x (restart + 1)
  Eigen::MatrixXd H_;  // Hessenberg matrix, (restart + 1) x restart
  Eigen::VectorXd cs_, sn_, g_, v_, w_, z_, r_;
};

}  // namespace fsci::core
