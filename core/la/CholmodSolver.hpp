#pragma once
// Sparse Cholesky for symmetric positive definite matrices through CHOLMOD's 64-bit interface
// (cholmod_l_*): supernodal LL' for large fronts, simplicial LDL' (D checked > 0) for small
// ones (CholmodSolver.cpp says where the switch is and why). For SPD systems (structure,
// condensed contact) it needs ~8x fewer flops and ~5x less memory than UMFPACK; with an
// optimized BLAS (OpenBLAS) the supernodal path is 2-10x faster than with the reference BLAS.
//
// Only one triangle is read: the upper one when the pattern has entries above the diagonal
// (stype = 1, the lower entries of a fully stored matrix are ignored, its values are assumed
// symmetric), else the lower one (stype = -1). The upper triangle is CHOLMOD's cheaper input:
// with a fill-reducing permutation it forms tril(A(p,p)) in one transpose instead of two (the
// 3D cantilever at 16k DOFs: 5 % of a Newton step in the second transpose). A's values are
// passed to CHOLMOD in place.
//
// Calling order: factorize(A) [cholmod_l_analyze when A.pattern_id() changed,
// cholmod_l_factorize always], then any number of solve(b, x). A matrix that is not positive
// definite throws LinearSolverError naming the failing column; the analysis is kept, so the
// next factorize() with the same pattern needs no new one.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/la/LinearSolver.hpp"

namespace fsci::core {

class CholmodSolver final : public LinearSolver {
 public:
  explicit CholmodSolver(Ordering ordering = Ordering::automatic);
  ~CholmodSolver() override;
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  void factorize(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "cholmod"; }

  // Triangle used for the current pattern: 1 upper, -1 lower (0 before the first analysis).
  int stype() const { return stype_; }

 private:
  struct Impl;  // CHOLMOD's common, factor and solve workspaces
  std::unique_ptr<Impl> impl_;
  std::uint64_t pattern_id_ = 0;
  std::int64_t n_ = 0;
  double flops_ = 0;  // supernodal: the analysis's flop count (sets the threads); simplicial: 0
  std::vector<std::int64_t> Ap_, Ai_;  // the pattern in SuiteSparse_long
  int stype_ = 0;
  bool factorized_ = false;
};

}  // namespace fsci::core
