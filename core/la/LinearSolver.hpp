#pragma once
// Linear solvers behind one narrow interface, so a distributed backend (PETSc) can later sit
// behind it too.
//
// Calling order: s = make_linear_solver(params); then per Newton iteration
// s->factorize(A); s->solve(b, x). factorize() redoes the symbolic analysis only when
// A.pattern_id() differs from the last call; iterative solvers rebuild their preconditioner.
// Failures (singular matrix, no convergence) throw LinearSolverError with the reason.
#include <Eigen/Dense>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/la/SparseMatrix.hpp"

namespace fsci::core {

enum class LinearSolverKind { umfpack, cholmod, klu, sparse_lu, bicgstab, gmres, cg };

// The fill-reducing ordering of the direct solvers' symbolic analysis (CHOLMOD, UMFPACK):
//   automatic  CHOLMOD: AMD and nesdis both tried, the one with the smaller factor kept
//              (CholmodSolver.cpp says why); UMFPACK: its default, AMD (on A + A' with the
//              symmetric strategy)
//   amd        approximate minimum degree
//   metis      METIS nested dissection
//   nesdis     CHOLMOD's nested dissection (METIS bisection, the parts ordered by constrained
//              minimum degree, CAMD); UMFPACK, which has no such ordering, uses METIS's
//   best       every ordering the library has, the one with the least fill kept (the analysis
//              costs several times more; it is done once per pattern)
//   natural    none (the equations' own order)
enum class Ordering { automatic, amd, metis, nesdis, best, natural };

struct LinearSolverParams {
  LinearSolverKind kind = LinearSolverKind::umfpack;
  // Iterative solvers: relative residual tolerance, iteration limit, ILUT parameters.
  double tolerance = 1e-10;
  int max_iterations = 2000;
  double ilut_drop_tolerance = 1e-4;
  int ilut_fill_factor = 10;
  int gmres_restart = 50;
  Ordering ordering = Ordering::automatic;  // direct solvers with a symbolic analysis
};

class LinearSolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LinearSolverStats {
  int symbolic_count = 0;    // symbolic analyses done
  int numeric_count = 0;     // numeric factorizations (or preconditioner builds)
  int last_iterations = 0;   // iterative solvers
  double last_residual = 0;  // iterative solvers: relative residual reached
  // Wall time spent, summed over all calls: symbolic analyses, numeric factorizations (or
  // preconditioner builds), solves.
  double symbolic_seconds = 0, numeric_seconds = 0, solve_seconds = 0;
  // Direct solvers, the last analysis: nonzeros of the factor(s) and the flops of one numeric
  // factorization it predicts (0 where the library does not say).
  double factor_nonzeros = 0, factor_flops = 0;
  std::string ordering_used;  // the ordering the last analysis chose ("amd", "metis", ...)
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual void factorize(const SparseMatrix& A) = 0;
  virtual void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  virtual const char* name() const = 0;
  const LinearSolverStats& stats() const { return stats_; }

 protected:
  LinearSolverStats stats_;
};

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverParams& params);
// Config word <-> kind: "umfpack", "cholmod", "klu", "sparse-lu", "bicgstab", "gmres", "cg".
bool linear_solver_kind_from_name(const std::string& word, LinearSolverKind& out);
const char* linear_solver_name(LinearSolverKind kind);
// Config word <-> ordering: "auto", "amd", "metis", "nesdis", "best", "natural".
bool ordering_from_name(const std::string& word, Ordering& out);
const char* ordering_name(Ordering ordering);

}  // namespace fsci::core
