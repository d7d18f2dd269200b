#include "core/la/EigenSolvers.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <unsupported/Eigen/IterativeSolvers>

namespace fsci::core {

namespace {

void check_matrix(const SparseMatrixType& M, const char* who) {
  if (M.rows() == 0 || M.rows() != M.cols() || !M.isCompressed())
    throw LinearSolverError(std::string(who) +
                            ": the matrix must be square, non-empty and compressed");
}

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

// Records the pattern a solver was analyzed for. pattern_id 0 means the pattern was not built
// by set_pattern(): nothing to trust, analyze every time.
struct PatternKey {
  std::uint64_t id = 0;
  Eigen::Index n = -1;
  Eigen::Index nnz = -1;

  bool matches(const SparseMatrix& A) const {
    return A.pattern_id() != 0 && A.pattern_id() == id && A.eigen().rows() == n &&
           A.eigen().nonZeros() == nnz;
  }
  void set(const SparseMatrix& A) {
    id = A.pattern_id();
    n = A.eigen().rows();
    nnz = A.eigen().nonZeros();
  }
  void clear() { *this = PatternKey{}; }
};

// Every stored (i, j) has a stored (j, i): CG multiplies with the stored matrix as it is.
bool structurally_symmetric(const SparseMatrixType& M) {
  const int* outer = M.outerIndexPtr();
  const int* inner = M.innerIndexPtr();
  for (Eigen::Index j = 0; j < M.cols(); ++j) {
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      if (i == j) continue;
      const int* b = inner + outer[i];
      const int* e = inner + outer[i + 1];
      const int* p = std::lower_bound(b, e, static_cast<int>(j));
      if (p == e || *p != j) return false;
    }
  }
  return true;
}

// A Krylov solver with its preconditioner, the matrix it was set up for and its workspaces.
template <class Krylov>
struct KrylovState {
  Krylov krylov;
  LinearSolverParams params;
  const SparseMatrix* A = nullptr;
  PatternKey key;
  bool ready = false;
  Eigen::VectorXd r;    // true residual
  Eigen::VectorXd rhs;  // copy of b when b and x are the same vector

  explicit KrylovState(const LinearSolverParams& p) : params(p) {
    krylov.setTolerance(p.tolerance);
    krylov.setMaxIterations(p.max_iterations);
  }

  void factorize(const SparseMatrix& M, LinearSolverStats& stats, const char* who,
                 bool needs_symmetric_storage) {
    check_matrix(M.eigen(), who);
    ready = false;
    A = nullptr;
    if (!key.matches(M)) {
      key.clear();
      if (needs_symmetric_storage && !structurally_symmetric(M.eigen()))
        throw LinearSolverError(std::string(who) +
                                ": the matrix must be stored in full with a symmetric pattern");
      // compute() = analyzePattern() + factorize(): Eigen's analyzePattern() alone reads
      // IncompleteLUT's status before anything has set it.
      krylov.compute(M.eigen());
      key.set(M);
      r.resize(key.n);
      ++stats.symbolic_count;
    } else {
      krylov.factorize(M.eigen());
    }
    if (krylov.info() != Eigen::Success)
      throw LinearSolverError(std::string(who) +
                              ": preconditioner build failed (zero row, or no positive pivots "
                              "after diagonal shifts)");
    A = &M;
    ready = true;
    ++stats.numeric_count;
  }

  void solve(const Eigen::VectorXd& b_in, Eigen::VectorXd& x, LinearSolverStats& stats,
             const char* who) {
    if (!ready) throw LinearSolverError(std::string(who) + ": solve() without factorize()");
    if (A->pattern_id() != key.id)
      throw LinearSolverError(std::string(who) + ": the matrix pattern changed after factorize()");
    const Eigen::Index n = key.n;
    if (b_in.size() != n)
      throw LinearSolverError(std::string(who) + ": right-hand side has the wrong size");
    const Eigen::VectorXd* b = &b_in;
    if (&b_in == &x) {
      rhs = b_in;
      b = &rhs;
    }
    stats.last_iterations = 0;
    stats.last_residual = 0;
    x.setZero(n);
    const double bnorm = b->norm();
    if (bnorm == 0) return;
    if (!std::isfinite(bnorm))
      throw LinearSolverError(std::string(who) + ": right-hand side is not finite");

    const SparseMatrixType& M = A->eigen();
    int total = 0;
    for (;;) {
      krylov.setMaxIterations(params.max_iterations - total);
      x = krylov.solveWithGuess(*b, x);
      const int done = static_cast<int>(krylov.iterations());
      total += done;
      r.noalias() = M * x;
      r = *b - r;
      const double rel = r.norm() / bnorm;
      stats.last_iterations = total;
      stats.last_residual = rel;
      if (rel <= params.tolerance) return;
      if (!std::isfinite(rel) || krylov.info() == Eigen::NumericalIssue || done == 0 ||
          total >= params.max_iterations)
        throw LinearSolverError(std::string(who) + ": not converged after " +
                                std::to_string(total) + " iterations (relative residual " +
                                sci(rel) + ", tolerance " + sci(params.tolerance) + ")");
    }
  }
};

using Ilut = Eigen::IncompleteLUT<double, int>;
using IncompleteCholesky = Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>;
using Jacobi = Eigen::DiagonalPreconditioner<double>;

}  // namespace

// ---- SparseLU -------------------------------------------------------------------------------

struct SparseLuSolver::Impl {
  Eigen::SparseLU<SparseMatrixType, Eigen::COLAMDOrdering<int>> lu;
  PatternKey key;
  bool ready = false;
  Eigen::VectorXd rhs;
};

SparseLuSolver::SparseLuSolver() : impl_(std::make_unique<Impl>()) {}
SparseLuSolver::~SparseLuSolver() = default;

void SparseLuSolver::factorize(const SparseMatrix& A) {
  check_matrix(A.eigen(), "SparseLU");
  Impl& s = *impl_;
  s.ready = false;
  if (!s.key.matches(A)) {
    s.key.clear();
    s.lu.analyzePattern(A.eigen());
    s.key.set(A);
    ++stats_.symbolic_count;
  }
  s.lu.factorize(A.eigen());
  if (s.lu.info() != Eigen::Success)
    throw LinearSolverError(
        std::string("SparseLU factorization: ") +
        (s.lu.info() == Eigen::NumericalIssue ? "singular matrix" : "invalid input") +
        " (Eigen: " + s.lu.lastErrorMessage() + ", in elimination order)");
  s.ready = true;
  ++stats_.numeric_count;
}

void SparseLuSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  Impl& s = *impl_;
  if (!s.ready) throw LinearSolverError("SparseLU: solve() without a successful factorize()");
  if (b.size() != s.key.n) throw LinearSolverError("SparseLU: right-hand side has the wrong size");
  if (&b == &x) {
    s.rhs = b;
    x = s.lu.solve(s.rhs);
  } else {
    x = s.lu.solve(b);
  }
  if (s.lu.info() != Eigen::Success) throw LinearSolverError("SparseLU: solve failed");
}

// ---- BiCGSTAB + ILUT ------------------------------------------------------------------------

struct BicgstabSolver::Impl : KrylovState<Eigen::BiCGSTAB<SparseMatrixType, Ilut>> {
  using KrylovState::KrylovState;
};

BicgstabSolver::BicgstabSolver(const LinearSolverParams& params)
    : impl_(std::make_unique<Impl>(params)) {
  impl_->krylov.preconditioner().setDroptol(params.ilut_drop_tolerance);
  impl_->krylov.preconditioner().setFillfactor(params.ilut_fill_factor);
}
BicgstabSolver::~BicgstabSolver() = default;

void BicgstabSolver::factorize(const SparseMatrix& A) {
  impl_->factorize(A, stats_, "BiCGSTAB", false);
}
void BicgstabSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  impl_->solve(b, x, stats_, "BiCGSTAB");
}

// ---- GMRES + ILUT ---------------------------------------------------------------------------

struct GmresSolver::Impl : KrylovState<Eigen::GMRES<SparseMatrixType, Ilut>> {
  using KrylovState::KrylovState;
};

GmresSolver::GmresSolver(const LinearSolverParams& params) : impl_(std::make_unique<Impl>(params)) {
  impl_->krylov.set_restart(params.gmres_restart);
  impl_->krylov.preconditioner().setDroptol(params.ilut_drop_tolerance);
  impl_->krylov.preconditioner().setFillfactor(params.ilut_fill_factor);
}
GmresSolver::~GmresSolver() = default;

void GmresSolver::factorize(const SparseMatrix& A) {
  impl_->factorize(A, stats_, "GMRES", false);
}
void GmresSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  impl_->solve(b, x, stats_, "GMRES");
}

// ---- CG -------------------------------------------------------------------------------------

// Lower|Upper: the full stored matrix is applied as it is (no symmetric product from one
// triangle), which is the faster SpMV.
struct CgSolver::Impl {
  KrylovState<
      Eigen::ConjugateGradient<SparseMatrixType, Eigen::Lower | Eigen::Upper, IncompleteCholesky>>
      ic;
  KrylovState<Eigen::ConjugateGradient<SparseMatrixType, Eigen::Lower | Eigen::Upper, Jacobi>>
      jacobi;
  explicit Impl(const LinearSolverParams& p) : ic(p), jacobi(p) {}
};

CgSolver::CgSolver(const LinearSolverParams& params, CgPreconditioner preconditioner)
    : impl_(std::make_unique<Impl>(params)), preconditioner_(preconditioner) {}
CgSolver::~CgSolver() = default;

void CgSolver::factorize(const SparseMatrix& A) {
  if (preconditioner_ == CgPreconditioner::incomplete_cholesky)
    impl_->ic.factorize(A, stats_, "CG", true);
  else
    impl_->jacobi.factorize(A, stats_, "CG", true);
}

void CgSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (preconditioner_ == CgPreconditioner::incomplete_cholesky)
    impl_->ic.solve(b, x, stats_, "CG");
  else
    impl_->jacobi.solve(b, x, stats_, "CG");
}

}  // namespace fsci::core
