#pragma once
// Newton's method on a system R(x) = 0 that a field assembles over its free equations.
//
// The system is an interface with three verbs: evaluate the residual (and, when asked, the
// Jacobian) at the current state, apply an increment, and a norm. The solver owns nothing but
// its workspace and the linear solver, so the pattern and symbolic factorization persist
// across iterations and steps.
//
// Convergence: ||r|| <= abs_residual, or ||r|| <= rel_residual * ||r_0||, together with
// ||dx|| <= abs_increment or ||dx|| <= rel_increment * ||x-scale|| when `require_increment`.
// Each iteration logs ||r||, ||dx|| and the observed order log(r_k+1/r_k)/log(r_k/r_k-1).
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "core/la/LinearSolver.hpp"

namespace fsci::core {

class NewtonSystem {
 public:
  virtual ~NewtonSystem() = default;
  // Residual r (size = number of equations) at the current state; Jacobian dR/dx if J != null.
  virtual void evaluate(Eigen::VectorXd& r, SparseMatrix* J) = 0;
  // x <- x + scale * dx (dx over equations).
  virtual void apply_increment(const Eigen::VectorXd& dx, double scale) = 0;
  // Called before the first iteration (e.g. to refresh a pattern); default: nothing.
  virtual void begin_solve() {}
  // Called after every accepted iteration (e.g. semi-smooth active-set updates); return true
  // if the system changed in a way that forbids declaring convergence now.
  virtual bool after_iteration(int /*iteration*/) { return false; }
};

enum class LineSearch { none, backtracking };

struct NewtonParams {
  int max_iterations = 25;
  double abs_residual = 1e-10;
  double rel_residual = 1e-10;
  double abs_increment = 0.0;  // 0 = not used
  double rel_increment = 0.0;
  bool require_increment = false;
  double damping = 1.0;  // fixed step length (1 = full Newton)
  LineSearch line_search = LineSearch::none;
  int max_line_search_steps = 8;
  double divergence_factor = 1e8;  // ||r|| > factor * ||r0|| -> diverged
  bool reuse_jacobian = false;     // modified Newton: factorize only in the first iteration
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  std::vector<double> residual_norms;   // ||r_k||, k = 0..iterations
  std::vector<double> increment_norms;  // ||dx_k||
  std::string failure;                  // why it stopped without converging
  // Estimated order of convergence from the last three residual norms (NaN if unknown).
  double observed_order() const;
};

class NewtonSolver {
 public:
  NewtonSolver(NewtonParams params, std::unique_ptr<LinearSolver> linear,
               std::string log_name = "core.newton");
  NewtonResult solve(NewtonSystem& system, SparseMatrix& J);
  LinearSolver& linear_solver() { return *linear_; }
  const NewtonParams& params() const { return params_; }
  NewtonParams& params() { return params_; }

 private:
  NewtonParams params_;
  std::unique_ptr<LinearSolver> linear_;
  std::string log_name_;
  Eigen::VectorXd r_, dx_, r_trial_;
};

}  // namespace fsci::core
