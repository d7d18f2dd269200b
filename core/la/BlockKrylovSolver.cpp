#include "core/la/BlockKrylovSolver.hpp"

#include <cmath>
#include <string>

namespace fsci::core {

BlockKrylovSolver::BlockKrylovSolver(BlockLayout layout, const BlockKrylovParams& params)
    : layout_(std::move(layout)), params_(params), gmres_(params.restart) {
  const LinearSolverKind k = params_.block_solver;
  if (k != LinearSolverKind::umfpack && k != LinearSolverKind::klu &&
      k != LinearSolverKind::cholmod && k != LinearSolverKind::sparse_lu)
    throw std::invalid_argument(std::string("block-gmres: the blocks need a direct solver, not ") +
                                linear_solver_name(k));
  if (params_.restart < 1 || params_.max_iterations < 1)
    throw std::invalid_argument("block-gmres: restart and max_iterations must be positive");
  diag_.resize(layout_.num_blocks());
  for (int i = 0; i < layout_.num_blocks(); ++i) {
    LinearSolverParams p;
    p.kind = k;
    solvers_.push_back(make_linear_solver(p));
    diag_[i].set_label(layout_.name(i) + " block");
  }
}

void BlockKrylovSolver::factorize(const SparseMatrix& A) {
  if (A.rows() != layout_.total() || A.cols() != layout_.total())
    throw LinearSolverError("block-gmres: matrix " + std::to_string(A.rows()) + " x " +
                            std::to_string(A.cols()) + " does not match the layout (" +
                            std::to_string(layout_.total()) + ")");
  const bool new_pattern = A.pattern_id() != pattern_id_ || !A_;
  A_ = &A;
  for (int i = 0; i < layout_.num_blocks(); ++i) {
    const int o = layout_.offset(i), n = layout_.size(i);
    const SparseMatrixType Aii = A.eigen().block(o, o, n, n);
    // The block's own pattern changes only with the global one: its id, and so the block
    // solver's symbolic analysis, is kept otherwise.
    if (new_pattern || diag_[i].nonzeros() != Aii.nonZeros()) diag_[i].set_pattern(Aii);
    std::copy(Aii.valuePtr(), Aii.valuePtr() + Aii.nonZeros(), diag_[i].values());
    diag_[i].set_symmetric(A.symmetric());
    try {
      solvers_[i]->factorize(diag_[i]);
    } catch (const LinearSolverError& e) {
      throw LinearSolverError("block-gmres: block '" + layout_.name(i) + "': " + e.what());
    }
  }
  if (new_pattern) ++stats_.symbolic_count;
  pattern_id_ = A.pattern_id();
  ++stats_.numeric_count;
}

void BlockKrylovSolver::precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
  z.setZero(r.size());
  const bool gs = params_.preconditioner == BlockPreconditionerKind::gauss_seidel;
  if (gs) w_.setZero(r.size());  // w = sum_j A(:, j) z_j over the blocks done so far
  for (int i = 0; i < layout_.num_blocks(); ++i) {
    const int o = layout_.offset(i), n = layout_.size(i);
    rhs_ = r.segment(o, n);
    if (gs) rhs_ -= w_.segment(o, n);
    solvers_[i]->solve(rhs_, zi_);
    z.segment(o, n) = zi_;
    if (gs && i + 1 < layout_.num_blocks()) w_ += A_->eigen().middleCols(o, n) * zi_;
  }
}

// Flexible GMRES (core/la/PreconditionedGmres.hpp) preconditioned by the block sweep.
void BlockKrylovSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (!A_) throw LinearSolverError("block-gmres: solve() before factorize()");
  const GmresResult res = gmres_.solve(
      *A_, [this](const Eigen::VectorXd& r, Eigen::VectorXd& z) { precondition(r, z); }, b, x,
      params_.tolerance, params_.max_iterations);
  stats_.last_iterations = res.iterations;
  stats_.last_residual = res.relative_residual;
  total_iterations_ += res.iterations;
  if (!res.converged)
    throw LinearSolverError("block-gmres: no convergence in " + std::to_string(res.iterations) +
                            " iterations (relative residual " +
                            std::to_string(res.relative_residual) + ")");
}

}  // namespace fsci::core
