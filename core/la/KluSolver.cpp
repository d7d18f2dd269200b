#include "core/la/KluSolver.hpp"

#include <klu.h>

#include <string>
#include <type_traits>

namespace fsci::core {

static_assert(std::is_same_v<SuiteSparse_long, std::int64_t>,
              "SuiteSparse_long must be std::int64_t on this platform");

namespace {

const char* klu_reason(SuiteSparse_long status) {
  switch (status) {
    case KLU_SINGULAR:
      return "singular matrix";
    case KLU_OUT_OF_MEMORY:
      return "out of memory";
    case KLU_INVALID:
      return "invalid input";
    case KLU_TOO_LARGE:
      return "integer overflow (problem too large)";
    default:
      return "unknown status";
  }
}

}  // namespace

struct KluSolver::Impl {
  klu_l_common common;
  klu_l_symbolic* symbolic = nullptr;
  klu_l_numeric* numeric = nullptr;

  Impl() { klu_l_defaults(&common); }
  ~Impl() {
    free_numeric();
    free_symbolic();
  }
  void free_numeric() {
    if (numeric) klu_l_free_numeric(&numeric, &common);
    numeric = nullptr;
  }
  void free_symbolic() {
    if (symbolic) klu_l_free_symbolic(&symbolic, &common);
    symbolic = nullptr;
  }
  [[noreturn]] void fail(const char* what) const {
    std::string msg = std::string("KLU ") + what + ": " + klu_reason(common.status) + " (status " +
                      std::to_string(common.status) + ")";
    if (common.status == KLU_SINGULAR)
      msg += ", first singular column " + std::to_string(common.singular_col);
    throw LinearSolverError(msg);
  }
};

KluSolver::KluSolver() : impl_(std::make_unique<Impl>()) {}
KluSolver::~KluSolver() = default;

void KluSolver::factorize(const SparseMatrix& A) {
  const SparseMatrixType& M = A.eigen();
  if (M.rows() == 0 || M.rows() != M.cols() || !M.isCompressed())
    throw LinearSolverError("KLU: the matrix must be square, non-empty and compressed");
  Impl& k = *impl_;
  k.free_numeric();

  const bool new_pattern = A.pattern_id() == 0 || A.pattern_id() != pattern_id_ || M.rows() != n_ ||
                           M.nonZeros() != static_cast<Eigen::Index>(Ai_.size());
  if (new_pattern || !k.symbolic) {
    k.free_symbolic();
    pattern_id_ = 0;
    n_ = M.rows();
    Ap_.assign(M.outerIndexPtr(), M.outerIndexPtr() + n_ + 1);
    Ai_.assign(M.innerIndexPtr(), M.innerIndexPtr() + M.nonZeros());
    k.symbolic = klu_l_analyze(n_, Ap_.data(), Ai_.data(), &k.common);
    if (!k.symbolic) k.fail("analysis");
    pattern_id_ = A.pattern_id();
    ++stats_.symbolic_count;
  }

  // KLU reads the values and does not write them.
  k.numeric = klu_l_factor(Ap_.data(), Ai_.data(), const_cast<double*>(M.valuePtr()), k.symbolic,
                           &k.common);
  if (!k.numeric || k.common.status != KLU_OK) {
    k.free_numeric();
    k.fail("factorization");
  }
  ++stats_.numeric_count;
}

void KluSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  Impl& k = *impl_;
  if (!k.numeric) throw LinearSolverError("KLU: solve() without a successful factorize()");
  if (b.size() != n_) throw LinearSolverError("KLU: right-hand side has the wrong size");
  x = b;  // KLU solves in place
  if (!klu_l_solve(k.symbolic, k.numeric, n_, 1, x.data(), &k.common)) k.fail("solve");
}

}  // namespace fsci::core
