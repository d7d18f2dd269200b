#pragma once
// Block-preconditioned Krylov solver for block systems (BlockSystem.hpp), the option for
// monolithic systems too large for one factorization: flexible GMRES (PreconditionedGmres.hpp)
// on the whole matrix, preconditioned block by block. Each diagonal block A_ii is factorized by a direct solver of
// its own (symbolic analysis kept while the global pattern does not change); one application of
// the preconditioner is
//   block Jacobi:        z_i = A_ii^-1 r_i
//   block Gauss-Seidel:  z_i = A_ii^-1 (r_i - sum_{j<i} A_ij z_j)   (blocks in layout order)
// Gauss-Seidel is exact for a block lower-triangular matrix (one-way coupling), so the Krylov
// iterations then only see the upper (back) coupling.
//
// Calling order (per Newton iteration, as every LinearSolver):
//   BlockKrylovSolver s(layout, params);   // layout: BlockMatrix::row_layout()
//   s.factorize(A.matrix());               // extracts and factorizes the diagonal blocks
//   s.solve(b, x);                         // x: the start vector's size is ignored (zero start)
// Failures (a singular block, no convergence) throw LinearSolverError naming the block.
#include <memory>
#include <vector>

#include "core/la/BlockSystem.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/la/PreconditionedGmres.hpp"

namespace fsci::core {

enum class BlockPreconditionerKind { jacobi, gauss_seidel };

struct BlockKrylovParams {
  BlockPreconditionerKind preconditioner = BlockPreconditionerKind::gauss_seidel;
  LinearSolverKind block_solver = LinearSolverKind::umfpack;  // direct: umfpack, klu, cholmod
  double tolerance = 1e-10;  // on the true relative residual ||b - A x|| / ||b||
  int max_iterations = 500;
  int restart = 50;
};

class BlockKrylovSolver final : public LinearSolver {
 public:
  BlockKrylovSolver(BlockLayout layout, const BlockKrylovParams& params);
  void factorize(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "block-gmres"; }
  // The solver of diagonal block i (its stats count the block's analyses and factorizations).
  const LinearSolver& block_solver(int i) const { return *solvers_[i]; }
  // GMRES iterations of all solves so far (a caller's count over a Newton step is a difference).
  long total_iterations() const { return total_iterations_; }

 private:
  BlockLayout layout_;
  BlockKrylovParams params_;
  const SparseMatrix* A_ = nullptr;
  std::uint64_t pattern_id_ = 0;
  std::vector<SparseMatrix> diag_;  // A_ii with their own pattern (ids kept across iterations)
  std::vector<std::unique_ptr<LinearSolver>> solvers_;
  Eigen::VectorXd w_, rhs_, zi_;  // preconditioner work vectors
  PreconditionedGmres gmres_;
  long total_iterations_ = 0;

  void precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z);
};

}  // namespace fsci::core
