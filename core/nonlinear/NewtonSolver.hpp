#pragma once
// Newton's method on a system R(x) = 0 that a field assembles over its free equations.
//
// The system is an interface: evaluate the residual (and, when asked, the Jacobian) at the
// current iterate, apply an increment, and describe its blocks for the convergence test. The
// solver owns nothing but its workspace and the linear solver, so the pattern and symbolic
// factorization persist across iterations and steps.
//
// Calling order inside solve(): begin_solve(); then per iteration k = 0, 1, ...:
//   begin_iteration(k); evaluate(r, J or nullptr: see NewtonMethod); discrete_state_changed();
//   [convergence test]; factorize + solve J dx = -r (or GMRES); apply_increment(dx, step)
//   (line search: begin_iteration(k + 1) and the evaluation at the full step, which is
//   iteration k + 1's when the step is kept; else further apply_increment calls with partial
//   steps and evaluate(r, nullptr) trials). adopt_factorization(J) between solves tells
//   modified and inexact Newton that the caller factorized J itself.
//
// Convergence test, per block b (displacement, or velocity and pressure, and the condensed
// multipliers of contributions; blocks() names them), with the tolerances of the block
// (NewtonParams::blocks[name], else the general ones):
//   residual test:   |r_b| <= max(rel_residual * |r_b,0|, abs_residual)   (r_b,0: iteration 0)
//   increment test:  |dx_b| <= max(rel_increment * |x_b|, abs_increment)  (dx: the last Newton
//                    direction, x: the iterate after it; k >= 1), and |r_b| did not grow more
//                    than tenfold over that increment (else dx does not describe the iterate)
// A condensed block has no residual of its own (it is condensed into the others' rows): it
// passes the residual test and takes the increment its system reports.
//   test = residual:                 every block passes its residual test
//   test = residual-and-increment:   every block passes both
//   test = residual-or-increment:    every block passes one of the two (the default, as
//                                    PETSc's SNES: the residual of a step that starts near
//                                    equilibrium stalls at round-off above rel * |r_0|, the
//                                    increment does not)
// and never while the system reports a changed discrete state (active set). At k = 0 (no
// increment yet, the relative residual test trivially true) only the absolute floors count. Each
// iteration logs the norms of every block and the observed order log(r_k+1/r_k)/log(r_k/r_k-1) of
// the total residual.
#include <Eigen/Dense>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/la/LinearSolver.hpp"
#include "core/la/PreconditionedGmres.hpp"

namespace fsci::core {

// A block of the convergence test.
struct NewtonBlock {
  std::string name;            // "displacement", "velocity", "pressure", "multipliers", ...
  std::vector<int> equations;  // indices into r and dx (empty for a condensed block)
  bool condensed = false;      // unknowns eliminated from the system (multipliers)
};

class NewtonSystem {
 public:
  virtual ~NewtonSystem() = default;
  // Residual r (size = number of equations) at the current state; Jacobian dR/dx if J != null.
  virtual void evaluate(Eigen::VectorXd& r, SparseMatrix* J) = 0;
  // x <- x + scale * dx (dx over equations).
  virtual void apply_increment(const Eigen::VectorXd& dx, double scale) = 0;
  // Before the first iteration, and before each iteration's first evaluate().
  virtual void begin_solve() {}
  virtual void begin_iteration(int /*k*/) {}
  // After each evaluate(): true while a discrete state (an active set) changed in that
  // evaluation; the solver does not declare convergence then.
  virtual bool discrete_state_changed() const { return false; }
  // The blocks of the convergence test, fixed during one solve (asked after begin_solve()).
  // Empty: one block "solution" over all equations.
  virtual std::vector<NewtonBlock> blocks() const { return {}; }
  // |x_b| at the current iterate, for the relative increment test (0: only the absolute one).
  virtual double state_norm(int /*block*/) const { return 0.0; }
  // Condensed blocks: |dz_b| of the unknowns' last recovered increment.
  virtual double condensed_increment_norm(int /*block*/) const { return 0.0; }
};

// How each iteration gets its increment (NewtonParams::method):
//   full      assemble and factorize the tangent every iteration (quadratic convergence)
//   modified  keep the last factorization, over iterations and over solves while the pattern
//             holds, as long as each iteration cuts |r| to at most refactor_rate times the
//             previous |r|; an iteration that does not (or a growing residual) makes the solver
//             assemble and factorize the tangent at that iterate. Iterations between assemble
//             only the residual.
//   inexact   assemble the tangent every iteration but solve J dx = -r by GMRES preconditioned
//             with the last factorization, to |J dx + r| <= eta_k |r| (the forcing term of
//             Eisenstat and Walker's choice 2: eta_k = 0.9 (|r_k| / |r_k-1|)^2, safeguarded,
//             at most forcing_max, and no smaller than needed to reach the tolerance); when
//             GMRES needs more than max_krylov_iterations, the tangent is factorized and that
//             iteration solves directly.
// All three stop on the same convergence test, so they end within the Newton tolerance of each
// other (tests/core/nonlinear/newton_methods_test.cpp, tests/structure/.../newton_methods_test).
enum class NewtonMethod { full, modified, inexact };
// After the increment (NewtonParams::line_search):
//   none          take damping * dx
//   backtracking  halve the step while |r| does not decrease
//   armijo        keep the full step when |r(x + dx)| <= (1 - 1e-4) |r(x)|, else backtrack by
//                 the minimizer of the quadratic through |r|^2 at 0 and at the rejected step,
//                 kept within [0.1, 0.5] of it
// Both line searches evaluate the system at the full step with the tangent the next iteration
// needs, and an accepted full step's evaluation is that iteration's: a line search costs
// nothing while the full steps are good.
//   energy        for potentials (hyperelastic structures): keep the full step when the slope
//                 of the energy along dx, s(a) = dx . r(x + a dx), is at most 0.8 |s(0)| there;
//                 else regula falsi on s between 0 and the step (Crisfield's line search). A
//                 residual-norm test rejects the first full step of a large-rotation load step
//                 that Newton recovers from (|r| 0.05 -> 25 -> 1e-12 on the 3D cantilever) and
//                 then crawls; the energy test does not depend on |r|.
enum class LineSearch { none, backtracking, armijo, energy };
enum class ConvergenceTest { residual, residual_and_increment, residual_or_increment };

struct NewtonTolerances {
  double abs_residual = 0.0;
  double rel_residual = 1e-8;
  double abs_increment = 0.0;
  double rel_increment = 1e-10;
};

struct NewtonParams {
  int max_iterations = 25;
  // The tolerances of every block without an entry in `blocks` (see the header comment).
  double abs_residual = 0.0;
  double rel_residual = 1e-8;
  double abs_increment = 0.0;
  double rel_increment = 1e-10;
  ConvergenceTest test = ConvergenceTest::residual_or_increment;
  std::map<std::string, NewtonTolerances> blocks;  // per block name
  double damping = 1.0;                            // fixed step length (1 = full Newton)
  LineSearch line_search = LineSearch::none;
  int max_line_search_steps = 8;
  double divergence_factor = 1e8;  // ||r|| > factor * ||r0|| -> diverged
  bool reuse_jacobian = false;     // factorize only in the first iteration of every solve
  NewtonMethod method = NewtonMethod::full;
  double refactor_rate = 0.5;      // modified: refactorize when |r_k+1| > rate |r_k|
  double forcing_max = 0.1;        // inexact: the largest forcing term
  int max_krylov_iterations = 20;  // inexact: GMRES iterations before a factorization

  NewtonTolerances tolerances(const std::string& block) const;
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  std::vector<double> residual_norms;   // ||r_k||, k = 0..iterations
  std::vector<double> increment_norms;  // ||dx_k|| over all equations
  std::vector<std::string> block_names;
  // Per iteration k, per block: |r_b| (k = 0..iterations) and |dx_b| (one per increment).
  std::vector<std::vector<double>> block_residual_norms, block_increment_norms;
  std::vector<char> state_changed;  // per evaluation k: the discrete state changed
  std::string failure;              // why it stopped without converging
  int evaluations = 0;              // system evaluations (residual, with or without the tangent)
  int tangents = 0;                 // of which with the tangent
  int factorizations = 0;           // numeric factorizations
  int krylov_iterations = 0;        // inexact: GMRES iterations over all iterations
  // Which of this solve's tangent evaluations (0-based, in order) the linear solver holds
  // factorized at the end; -1: none (modified and inexact may end with an earlier solve's).
  int factorized_tangent = -1;
  // Estimated order of convergence from the last three residual norms (NaN if unknown).
  double observed_order() const;
};

class NewtonSolver {
 public:
  NewtonSolver(NewtonParams params, std::unique_ptr<LinearSolver> linear,
               std::string log_name = "core.newton");
  NewtonResult solve(NewtonSystem& system, SparseMatrix& J);
  LinearSolver& linear_solver() { return *linear_; }
  // The caller factorized J itself (a predictor, a restart): modified and inexact Newton may
  // use that factorization from the next solve on.
  void adopt_factorization(const SparseMatrix& J);
  const NewtonParams& params() const { return params_; }
  NewtonParams& params() { return params_; }

 private:
  // Evaluates the system into r (with the tangent into J when `tangent`), counting it.
  void evaluate(NewtonSystem& system, Eigen::VectorXd& r, SparseMatrix& J, bool tangent,
                NewtonResult& res);
  void factorize(const SparseMatrix& J, NewtonResult& res);

  NewtonParams params_;
  std::unique_ptr<LinearSolver> linear_;
  std::string log_name_;
  Eigen::VectorXd r_, dx_, r_trial_, rhs_;
  PreconditionedGmres gmres_;
  // modified and inexact: the linear solver holds a factorization of a matrix with this pattern
  // (kept across solves; a new pattern or a failed factorization drops it).
  bool factor_valid_ = false;
  std::uint64_t factor_pattern_ = 0;
  Eigen::Index factor_rows_ = 0;
};

}  // namespace fsci::core
