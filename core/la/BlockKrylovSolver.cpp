#include "core/la/BlockKrylovSolver.hpp"

#include <cmath>
#include <string>

namespace fsci::core {

BlockKrylovSolver::BlockKrylovSolver(BlockLayout layout, const BlockKrylovParams& params)
    : layout_(std::move(layout)), params_(params) {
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

// Restarted flexible GMRES (right preconditioning with the preconditioned vectors kept, since
// a block Gauss-Seidel sweep with inexact inner solves need not be a fixed linear map).
void BlockKrylovSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (!A_) throw LinearSolverError("block-gmres: solve() before factorize()");
  const SparseMatrixType& A = A_->eigen();
  const int n = layout_.total(), m = params_.restart;
  x.setZero(n);
  const double bnorm = b.norm();
  stats_.last_iterations = 0;
  stats_.last_residual = 0;
  if (bnorm == 0.0) return;
  Eigen::MatrixXd V(n, m + 1), Z(n, m), H = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd cs(m), sn(m), g(m + 1), r = b, z;
  int it = 0;
  double rel = 1.0;
  while (it < params_.max_iterations) {
    double beta = r.norm();
    V.col(0) = r / beta;
    g.setZero();
    g[0] = beta;
    int k = 0;
    for (; k < m && it < params_.max_iterations; ++k, ++it) {
      precondition(V.col(k), z);
      Z.col(k) = z;
      Eigen::VectorXd w = A * z;
      for (int j = 0; j <= k; ++j) {  // modified Gram-Schmidt
        H(j, k) = V.col(j).dot(w);
        w -= H(j, k) * V.col(j);
      }
      H(k + 1, k) = w.norm();
      if (H(k + 1, k) > 0) V.col(k + 1) = w / H(k + 1, k);
      for (int j = 0; j < k; ++j) {  // earlier rotations
        const double t = cs[j] * H(j, k) + sn[j] * H(j + 1, k);
        H(j + 1, k) = -sn[j] * H(j, k) + cs[j] * H(j + 1, k);
        H(j, k) = t;
      }
      const double d = std::hypot(H(k, k), H(k + 1, k));
      cs[k] = d > 0 ? H(k, k) / d : 1.0;
      sn[k] = d > 0 ? H(k + 1, k) / d : 0.0;
      H(k, k) = d;
      H(k + 1, k) = 0;
      g[k + 1] = -sn[k] * g[k];
      g[k] = cs[k] * g[k];
      if (std::abs(g[k + 1]) <= params_.tolerance * bnorm || H(k, k) == 0) {
        ++k;
        ++it;
        break;
      }
    }
    // x += Z y with H(0:k, 0:k) y = g(0:k).
    const Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
    x += Z.leftCols(k) * y;
    r = b - A * x;
    rel = r.norm() / bnorm;
    if (rel <= params_.tolerance) break;
  }
  stats_.last_iterations = it;
  stats_.last_residual = rel;
  total_iterations_ += it;
  if (!(rel <= params_.tolerance))
    throw LinearSolverError("block-gmres: no convergence in " + std::to_string(it) +
                            " iterations (relative residual " + std::to_string(rel) + ")");
}

}  // namespace fsci::core
