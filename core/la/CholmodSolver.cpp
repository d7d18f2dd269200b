#include "core/la/CholmodSolver.hpp"

#include <cholmod.h>

#include <chrono>
#include <string>
#include <type_traits>

#include "core/la/OpenMpRegions.hpp"
#include "core/la/ThreadPools.hpp"

namespace fsci::core {

static_assert(std::is_same_v<SuiteSparse_long, std::int64_t>,
              "SuiteSparse_long must be std::int64_t on this platform");

namespace {

const char* cholmod_reason(int status) {
  switch (status) {
    case CHOLMOD_NOT_INSTALLED:
      return "method not installed";
    case CHOLMOD_OUT_OF_MEMORY:
      return "out of memory";
    case CHOLMOD_TOO_LARGE:
      return "integer overflow (problem too large)";
    case CHOLMOD_INVALID:
      return "invalid input";
    case CHOLMOD_GPU_PROBLEM:
      return "GPU error";
    case CHOLMOD_NOT_POSDEF:
      return "matrix not positive definite";
    case CHOLMOD_DSMALL:
      return "tiny diagonal entry in the factor";
    default:
      return "unknown status";
  }
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void set_ordering(cholmod_common& c, Ordering o) {
  auto one = [&c](int method) {
    c.nmethods = 1;
    c.method[0].ordering = method;
  };
  switch (o) {
    case Ordering::automatic:
      // AMD and CHOLMOD's nested dissection, the one with the smaller factor kept. CHOLMOD's
      // own default (AMD, METIS only when AMD's fill is large) kept AMD on the 3D cantilever at
      // 16k DOFs: 2.2e9 flops per factorization against NESDIS's 1.6e9, 23 % more time
      // (bench/results/structure-3d-step-profile.md). Costs one more analysis per pattern.
      c.nmethods = 2;
      c.method[0].ordering = CHOLMOD_AMD;
      c.method[1].ordering = CHOLMOD_NESDIS;
      break;
    case Ordering::amd:
      one(CHOLMOD_AMD);
      break;
    case Ordering::metis:
      one(CHOLMOD_METIS);
      break;
    case Ordering::nesdis:
      one(CHOLMOD_NESDIS);
      break;
    case Ordering::best:
      c.nmethods = CHOLMOD_MAXMETHODS;
      break;
    case Ordering::natural:
      one(CHOLMOD_NATURAL);
      break;
  }
}

const char* cholmod_ordering_word(int ordering) {
  switch (ordering) {
    case CHOLMOD_NATURAL:
    case CHOLMOD_POSTORDERED:
      return "natural";
    case CHOLMOD_GIVEN:
      return "given";
    case CHOLMOD_AMD:
      return "amd";
    case CHOLMOD_METIS:
      return "metis";
    case CHOLMOD_NESDIS:
      return "nesdis";
    case CHOLMOD_COLAMD:
      return "colamd";
    default:
      return "other";
  }
}

[[noreturn]] void fail(const char* what, int status) {
  throw LinearSolverError(std::string("CHOLMOD ") + what + ": " + cholmod_reason(status) +
                          " (status " + std::to_string(status) + ")");
}

}  // namespace

struct CholmodSolver::Impl {
  cholmod_common common;
  cholmod_factor* L = nullptr;
  // solve2 keeps the solution and its workspaces allocated between calls.
  cholmod_dense* X = nullptr;
  cholmod_dense* Y = nullptr;
  cholmod_dense* E = nullptr;

  explicit Impl(Ordering ordering) {
    cholmod_l_start(&common);
    set_ordering(common, ordering);
    // Supernodal only where the fronts are large enough (flops / nnz(L) >= 120, e.g. 3D
    // meshes above ~1500 DOFs). Debian's CHOLMOD opens OpenMP regions with a hard-coded 4
    // threads (CHOLMOD_OMP_NUM_THREADS) in every supernode, which on 2 shared cores costs more
    // in futex wake-ups than BLAS-3 saves on 2D meshes up to ~1e4 DOFs. Measured with
    // bench_structure: Cook's Q1 64x64 (8320 equations, fl/lnz = 93) 29 ms per Newton
    // iteration simplicial against 42 ms supernodal; hex8 box with 3528 equations
    // (fl/lnz = 250) 0.11 s per factorization simplicial against 0.07 s supernodal. (Measured
    // before ThreadPools.hpp capped those regions; the switch was not re-measured since.)
    common.supernodal = CHOLMOD_AUTO;
    common.supernodal_switch = 120;
    common.print = 0;  // failures are reported by exceptions, not printed
  }
  ~Impl() {
    free_factor();
    if (X) cholmod_l_free_dense(&X, &common);
    if (Y) cholmod_l_free_dense(&Y, &common);
    if (E) cholmod_l_free_dense(&E, &common);
    cholmod_l_finish(&common);
  }
  void free_factor() {
    if (L) cholmod_l_free_factor(&L, &common);
    L = nullptr;
  }
};

CholmodSolver::CholmodSolver(Ordering ordering) : impl_(std::make_unique<Impl>(ordering)) {}
CholmodSolver::~CholmodSolver() = default;

void CholmodSolver::factorize(const SparseMatrix& A) {
  const SparseMatrixType& M = A.eigen();
  if (M.rows() == 0 || M.rows() != M.cols() || !M.isCompressed())
    throw LinearSolverError("CHOLMOD: the matrix must be square, non-empty and compressed");
  factorized_ = false;
  cholmod_common& c = impl_->common;

  const bool new_pattern = A.pattern_id() == 0 || A.pattern_id() != pattern_id_ || M.rows() != n_ ||
                           M.nonZeros() != static_cast<Eigen::Index>(Ai_.size());
  if (new_pattern || !impl_->L) {
    impl_->free_factor();
    pattern_id_ = 0;
    n_ = M.rows();
    Ap_.assign(M.outerIndexPtr(), M.outerIndexPtr() + n_ + 1);
    Ai_.assign(M.innerIndexPtr(), M.innerIndexPtr() + M.nonZeros());
    bool has_upper = false;
    for (std::int64_t j = 0; j < n_ && !has_upper; ++j)
      for (std::int64_t k = Ap_[j]; k < Ap_[j + 1]; ++k)
        if (Ai_[k] < j) {
          has_upper = true;
          break;
        }
    stype_ = has_upper ? 1 : -1;
  }

  // A view of A: CHOLMOD reads p, i and x and does not write them.
  cholmod_sparse S{};
  S.nrow = S.ncol = static_cast<size_t>(n_);
  S.nzmax = Ai_.size();
  S.p = Ap_.data();
  S.i = Ai_.data();
  S.x = const_cast<double*>(M.valuePtr());
  S.stype = stype_;
  S.itype = CHOLMOD_LONG;
  S.xtype = CHOLMOD_REAL;
  S.dtype = CHOLMOD_DOUBLE;
  S.sorted = 1;
  S.packed = 1;

  if (!impl_->L) {
    const auto t0 = std::chrono::steady_clock::now();
    impl_->L = cholmod_l_analyze(&S, &c);
    if (!impl_->L) fail("analysis", c.status);
    pattern_id_ = A.pattern_id();
    // Only the supernodal path calls the BLAS; its flop count sets the threads (ThreadPools.hpp).
    flops_ = impl_->L->is_super ? c.fl : 0.0;
    stats_.factor_flops = c.fl;
    stats_.factor_nonzeros = c.lnz;
    stats_.ordering_used = cholmod_ordering_word(impl_->L->ordering);
    stats_.symbolic_seconds += seconds_since(t0);
    ++stats_.symbolic_count;
  }

  set_threads_for_factorization(flops_, "cholmod");
  const int omp_threads = thread_plan().openmp;
  const auto t0 = std::chrono::steady_clock::now();
  int ok = 0;
  {
    // One OpenMP thread: CHOLMOD's parallel regions run on this thread (OpenMpRegions.hpp).
    const InlineOpenMpRegions inline_regions(omp_threads <= 1);
    ok = cholmod_l_factorize(&S, impl_->L, &c);
  }
  stats_.numeric_seconds += seconds_since(t0);
  if (!ok || c.status < CHOLMOD_OK) fail("factorization", c.status);
  if (c.status == CHOLMOD_NOT_POSDEF || impl_->L->minor < static_cast<size_t>(n_)) {
    throw LinearSolverError("CHOLMOD factorization: matrix not positive definite (pivot " +
                            std::to_string(impl_->L->minor) + " of " + std::to_string(n_) +
                            " in elimination order is not positive)");
  }
  const cholmod_factor* L = impl_->L;
  if (!L->is_super && !L->is_ll) {
    // Simplicial LDL' succeeds on indefinite matrices (it stops only at a zero pivot); keep
    // the positive-definiteness contract of the supernodal LL' by checking D.
    const auto* Lp = static_cast<const std::int64_t*>(L->p);
    const auto* Lx = static_cast<const double*>(L->x);
    for (std::int64_t j = 0; j < n_; ++j)
      if (!(Lx[Lp[j]] > 0.0))
        throw LinearSolverError("CHOLMOD factorization: matrix not positive definite (pivot " +
                                std::to_string(j) + " of " + std::to_string(n_) +
                                " in elimination order is not positive)");
  }
  factorized_ = true;
  ++stats_.numeric_count;
}

void CholmodSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (!factorized_) throw LinearSolverError("CHOLMOD: solve() without a successful factorize()");
  if (b.size() != n_) throw LinearSolverError("CHOLMOD: right-hand side has the wrong size");
  cholmod_dense B{};
  B.nrow = static_cast<size_t>(n_);
  B.ncol = 1;
  B.nzmax = B.d = static_cast<size_t>(n_);
  B.x = const_cast<double*>(b.data());  // read only
  B.xtype = CHOLMOD_REAL;
  B.dtype = CHOLMOD_DOUBLE;
  cholmod_common& c = impl_->common;
  const auto t0 = std::chrono::steady_clock::now();
  if (!cholmod_l_solve2(CHOLMOD_A, impl_->L, &B, nullptr, &impl_->X, nullptr, &impl_->Y, &impl_->E,
                        &c))
    fail("solve", c.status);
  // The result lives in X; b is fully read by now, so b and x may be the same vector.
  x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(impl_->X->x), n_);
  stats_.solve_seconds += seconds_since(t0);
}

}  // namespace fsci::core
