#pragma once
// Sparse LU for general (nonsymmetric) matrices through UMFPACK's 64-bit interface
// (umfpack_dl_*): the `int` interface fails "out of memory" once its workspace bound passes 2^31,
// which 3D problems beyond ~1e5 DOFs reach.
//
// Calling order: factorize(A) [symbolic analysis when A.pattern_id() changed, numeric always],
// then any number of solve(b, x). The index arrays are converted to 64 bit once per pattern and
// A's values are copied at factorize(), so solve() (which may refine against A; off by default)
// depends on nothing the caller may change or free afterwards. Workspaces are kept across calls.
#include <cstdint>
#include <vector>

#include "core/la/LinearSolver.hpp"

namespace fsci::core {

class UmfpackSolver final : public LinearSolver {
 public:
  explicit UmfpackSolver(Ordering ordering = Ordering::automatic);
  ~UmfpackSolver() override;
  UmfpackSolver(const UmfpackSolver&) = delete;
  UmfpackSolver& operator=(const UmfpackSolver&) = delete;

  void factorize(const SparseMatrix& A) override;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "umfpack"; }

 private:
  void free_numeric();
  void free_symbolic();

  std::vector<double> control_;  // UMFPACK_CONTROL entries
  std::vector<double> info_;     // UMFPACK_INFO entries of the last call
  std::uint64_t pattern_id_ = 0;
  std::int64_t n_ = 0;
  double flops_ = 0;  // the symbolic analysis's flop estimate (sets the threads, ThreadPools.hpp)
  std::vector<std::int64_t> Ap_, Ai_;  // the pattern in SuiteSparse_long
  std::vector<double> Ax_;             // values of the factorized matrix (for refinement)
  std::vector<std::int64_t> Wi_;       // umfpack_dl_wsolve workspaces: no allocation per solve
  std::vector<double> W_;
  Eigen::VectorXd rhs_;  // copy of b when the caller passes b and x as the same vector
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
};

}  // namespace fsci::core
