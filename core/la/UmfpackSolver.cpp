#include "core/la/UmfpackSolver.hpp"

#include <umfpack.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <type_traits>

#include "core/la/ThreadPools.hpp"

namespace fsci::core {

// The 64-bit index arrays are handed to UMFPACK as they are.
static_assert(std::is_same_v<SuiteSparse_long, std::int64_t>,
              "SuiteSparse_long must be std::int64_t on this platform");

namespace {

const char* umfpack_reason(SuiteSparse_long status) {
  switch (status) {
    case UMFPACK_WARNING_singular_matrix:
      return "singular matrix";
    case UMFPACK_WARNING_determinant_underflow:
      return "determinant underflow";
    case UMFPACK_WARNING_determinant_overflow:
      return "determinant overflow";
    case UMFPACK_ERROR_out_of_memory:
      return "out of memory";
    case UMFPACK_ERROR_invalid_Numeric_object:
      return "invalid Numeric object";
    case UMFPACK_ERROR_invalid_Symbolic_object:
      return "invalid Symbolic object";
    case UMFPACK_ERROR_argument_missing:
      return "argument missing";
    case UMFPACK_ERROR_n_nonpositive:
      return "matrix dimension not positive";
    case UMFPACK_ERROR_invalid_matrix:
      return "invalid matrix (column pointers or row indices)";
    case UMFPACK_ERROR_different_pattern:
      return "pattern differs from the symbolic analysis";
    case UMFPACK_ERROR_invalid_system:
      return "invalid system";
    case UMFPACK_ERROR_invalid_permutation:
      return "invalid permutation";
    case UMFPACK_ERROR_ordering_failed:
      return "ordering failed";
    case UMFPACK_ERROR_internal_error:
      return "internal error";
    default:
      return "unknown status";
  }
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// UMFPACK_ORDERING for an ordering. CHOLMOD's nested dissection (nesdis) is not one of
// UMFPACK's: METIS's is the nearest, so a scene whose solver the field chooses keeps working.
double umfpack_ordering(Ordering o) {
  switch (o) {
    case Ordering::automatic:
    case Ordering::amd:
      return UMFPACK_ORDERING_AMD;
    case Ordering::metis:
    case Ordering::nesdis:
      return UMFPACK_ORDERING_METIS;
    case Ordering::best:
      return UMFPACK_ORDERING_BEST;
    case Ordering::natural:
      break;
  }
  return UMFPACK_ORDERING_NONE;
}

const char* umfpack_ordering_word(double used) {
  const int u = static_cast<int>(used);
  return u == UMFPACK_ORDERING_AMD       ? "amd"
         : u == UMFPACK_ORDERING_METIS   ? "metis"
         : u == UMFPACK_ORDERING_NONE    ? "natural"
         : u == UMFPACK_ORDERING_CHOLMOD ? "cholmod"
                                         : "other";
}

[[noreturn]] void fail(const char* what, SuiteSparse_long status) {
  throw LinearSolverError(std::string("UMFPACK ") + what + ": " + umfpack_reason(status) +
                          " (status " + std::to_string(status) + ")");
}

}  // namespace

UmfpackSolver::UmfpackSolver(Ordering ordering) : control_(UMFPACK_CONTROL), info_(UMFPACK_INFO) {
  umfpack_dl_defaults(control_.data());
  // AMD is UMFPACK's default ("auto"): with the symmetric strategy below it orders A + A'.
  control_[UMFPACK_ORDERING] = umfpack_ordering(ordering);
  control_[UMFPACK_PRL] = 0;  // failures are reported by exceptions, not printed
  // Finite-element patterns are structurally symmetric (built from the cell connectivity), but
  // the automatic choice falls back to the unsymmetric strategy (COLAMD) when more than 10 % of
  // the diagonal is zero, as in Taylor-Hood saddle-point systems. The symmetric strategy (AMD
  // on A + A^T, diagonal pivots preferred) needs 3.6x fewer flops and 2x less fill there (DFG
  // 2D-1 Q2/Q1, 11k equations: numeric 41 ms instead of 77 ms) and its factors are accurate
  // enough that iterative refinement (one more solve and residual per solve, 2.8 -> 15 ms) buys
  // nothing: relative residual 1e-14 without it (bench/bench_fluid_dfg --umfpack-study).
  control_[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  control_[UMFPACK_IRSTEP] = 0;
}

UmfpackSolver::~UmfpackSolver() {
  free_numeric();
  free_symbolic();
}

void UmfpackSolver::free_numeric() {
  if (numeric_) umfpack_dl_free_numeric(&numeric_);
  numeric_ = nullptr;
}

void UmfpackSolver::free_symbolic() {
  if (symbolic_) umfpack_dl_free_symbolic(&symbolic_);
  symbolic_ = nullptr;
}

void UmfpackSolver::factorize(const SparseMatrix& A) {
  const SparseMatrixType& M = A.eigen();
  if (M.rows() == 0 || M.rows() != M.cols() || !M.isCompressed())
    throw LinearSolverError("UMFPACK: the matrix must be square, non-empty and compressed");
  free_numeric();

  // pattern_id 0 means the pattern was not built by set_pattern(): nothing to trust, analyze.
  const bool new_pattern = A.pattern_id() == 0 || A.pattern_id() != pattern_id_ || M.rows() != n_ ||
                           M.nonZeros() != static_cast<Eigen::Index>(Ai_.size());
  if (new_pattern || !symbolic_) {
    free_symbolic();
    pattern_id_ = 0;
    n_ = M.rows();
    Ap_.assign(M.outerIndexPtr(), M.outerIndexPtr() + n_ + 1);
    Ai_.assign(M.innerIndexPtr(), M.innerIndexPtr() + M.nonZeros());
    Wi_.resize(static_cast<size_t>(n_));
    W_.resize(static_cast<size_t>(5 * n_));  // 5 n: with iterative refinement
    // Values are not passed: the analysis then depends on the pattern only, as its reuse assumes.
    const auto t0 = std::chrono::steady_clock::now();
    const SuiteSparse_long status = umfpack_dl_symbolic(n_, n_, Ap_.data(), Ai_.data(), nullptr,
                                                        &symbolic_, control_.data(), info_.data());
    if (status != UMFPACK_OK) {
      free_symbolic();
      fail("symbolic analysis", status);
    }
    pattern_id_ = A.pattern_id();
    // The flops that set the threads (ThreadPools.hpp): with the symmetric strategy the AMD
    // analysis's count, which the numeric factorization meets within 1 % on DFG 2D-1; the
    // general estimate is an upper bound 100x too high there.
    flops_ = info_[UMFPACK_STRATEGY_USED] == UMFPACK_STRATEGY_SYMMETRIC
                 ? info_[UMFPACK_SYMMETRIC_FLOPS]
                 : info_[UMFPACK_FLOPS_ESTIMATE];
    stats_.factor_flops = flops_;
    stats_.factor_nonzeros = info_[UMFPACK_LNZ_ESTIMATE] + info_[UMFPACK_UNZ_ESTIMATE];
    stats_.ordering_used = umfpack_ordering_word(info_[UMFPACK_ORDERING_USED]);
    stats_.symbolic_seconds += seconds_since(t0);
    ++stats_.symbolic_count;
  }

  set_threads_for_factorization(flops_, "umfpack");
  const auto t0 = std::chrono::steady_clock::now();
  Ax_.assign(M.valuePtr(), M.valuePtr() + M.nonZeros());
  const SuiteSparse_long status = umfpack_dl_numeric(Ap_.data(), Ai_.data(), Ax_.data(), symbolic_,
                                                     &numeric_, control_.data(), info_.data());
  // A singular matrix is only a warning for UMFPACK; for a solver it is a failure.
  if (status != UMFPACK_OK) {
    free_numeric();
    fail("numeric factorization", status);
  }
  if (info_[UMFPACK_FLOPS] > 0) flops_ = info_[UMFPACK_FLOPS];  // measured: for the next ones
  stats_.numeric_seconds += seconds_since(t0);
  ++stats_.numeric_count;
}

void UmfpackSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (!numeric_) throw LinearSolverError("UMFPACK: solve() without a successful factorize()");
  if (b.size() != n_) throw LinearSolverError("UMFPACK: right-hand side has the wrong size");
  const double* rhs = b.data();
  if (&b == &x) {  // refinement reads B after X is written
    rhs_ = b;
    rhs = rhs_.data();
  }
  x.resize(n_);
  const auto t0 = std::chrono::steady_clock::now();
  const SuiteSparse_long status =
      umfpack_dl_wsolve(UMFPACK_A, Ap_.data(), Ai_.data(), Ax_.data(), x.data(), rhs, numeric_,
                        control_.data(), info_.data(), Wi_.data(), W_.data());
  if (status != UMFPACK_OK) fail("solve", status);
  stats_.solve_seconds += seconds_since(t0);
}

}  // namespace fsci::core
