#pragma once
// Sparse LU through KLU's 64-bit interface (klu_l_*): block triangular form plus left-looking
// LU without BLAS. It suits matrices with little fill (circuit-like, 1D/2D, small blocks);
// for 3D FE matrices UMFPACK or CHOLMOD are much faster.
//
// Calling order: factorize(A) [klu_l_analyze when A.pattern_id() changed, klu_l_factor always,
// with fresh pivoting], then any number of solve(b, x). A singular matrix throws
// LinearSolverError naming the first singular column.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/la/LinearSolver.hpp"

namespace fsci::core {

class KluSolver final : public LinearSolver {
 public:
  KluSolver();
  ~KluSolver() override;
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;

  void factorize(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "klu"; }

 private:
  struct Impl;  // KLU's common, symbolic and numeric objects
  std::unique_ptr<Impl> impl_;
  std::uint64_t pattern_id_ = 0;
  std::int64_t n_ = 0;
  std::vector<std::int64_t> Ap_, Ai_;  // the pattern in SuiteSparse_long
};

}  // namespace fsci::core
