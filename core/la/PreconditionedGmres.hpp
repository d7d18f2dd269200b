#pragma once
// Restarted flexible GMRES with a right preconditioner z = M^-1 v: the Krylov solve of inexact
// Newton (M: the factorization of an earlier tangent, a LinearSolver) and of the block-
// preconditioned monolithic systems (M: a block Jacobi or Gauss-Seidel sweep,
// BlockKrylovSolver). The preconditioned vectors are kept (flexible GMRES), so M need not be the
// same linear map in every iteration, and the update x = Z y costs no extra preconditioner solve.
// Right preconditioning keeps the residual GMRES minimizes the true one, |b - A x|, so the test
// |b - A x| <= rtol |b| is exact, not a preconditioned estimate (it is recomputed after every
// restart cycle).
//
// Calling order: construct once (the Krylov basis is allocated on the first solve and kept while
// the size holds); per solve, solve(A, M, b, x, rtol, max_iterations). x starts from zero. A
// must be stored in full (both triangles), as the fields assemble it.
#include <Eigen/Dense>
#include <functional>

#include "core/la/LinearSolver.hpp"
#include "core/la/SparseMatrix.hpp"

namespace fsci::core {

struct GmresResult {
  int iterations = 0;              // matrix-vector products (= preconditioner applications)
  double relative_residual = 1.0;  // |b - A x| / |b| at the end
  bool converged = false;          // relative_residual <= rtol
};

class PreconditionedGmres {
 public:
  // z = M^-1 r (z is resized by the callee).
  using Preconditioner = std::function<void(const Eigen::VectorXd& r, Eigen::VectorXd& z)>;

  explicit PreconditionedGmres(int restart = 30) : restart_(restart) {}
  GmresResult solve(const SparseMatrix& A, const Preconditioner& M, const Eigen::VectorXd& b,
                    Eigen::VectorXd& x, double rtol, int max_iterations);
  // M: a factorized LinearSolver.
  GmresResult solve(const SparseMatrix& A, LinearSolver& M, const Eigen::VectorXd& b,
                    Eigen::VectorXd& x, double rtol, int max_iterations) {
    return solve(
        A, [&M](const Eigen::VectorXd& r, Eigen::VectorXd& z) { M.solve(r, z); }, b, x, rtol,
        max_iterations);
  }

 private:
  int restart_;
  Eigen::MatrixXd V_;  // Krylov basis, n x (restart + 1)
  Eigen::MatrixXd Z_;  // preconditioned basis M^-1 v_j, n x restart
  Eigen::MatrixXd H_;  // Hessenberg matrix, (restart + 1) x restart
  Eigen::VectorXd cs_, sn_, g_, v_, w_, z_, r_;
};

}  // namespace fsci::core
