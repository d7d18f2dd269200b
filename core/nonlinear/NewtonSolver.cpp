#include "core/nonlinear/NewtonSolver.hpp"

#include <cmath>
#include <limits>

#include "core/log/Log.hpp"

namespace fsci::core {

double NewtonResult::observed_order() const {
  const size_t n = residual_norms.size();
  if (n < 3) return std::numeric_limits<double>::quiet_NaN();
  const double a = residual_norms[n - 3], b = residual_norms[n - 2], c = residual_norms[n - 1];
  if (a <= 0 || b <= 0 || c <= 0 || a == b) return std::numeric_limits<double>::quiet_NaN();
  return std::log(c / b) / std::log(b / a);
}

NewtonSolver::NewtonSolver(NewtonParams params, std::unique_ptr<LinearSolver> linear,
                           std::string log_name)
    : params_(params), linear_(std::move(linear)), log_name_(std::move(log_name)) {}

NewtonResult NewtonSolver::solve(NewtonSystem& system, SparseMatrix& J) {
  auto log = logger(log_name_);
  NewtonResult res;
  system.begin_solve();
  const auto& p = params_;
  double r0 = 0;
  for (int k = 0;; ++k) {
    const bool need_J = !p.reuse_jacobian || k == 0;
    system.evaluate(r_, need_J ? &J : nullptr);
    const double rn = r_.norm();
    res.residual_norms.push_back(rn);
    if (k == 0) r0 = rn;
    if (!std::isfinite(rn)) {
      res.failure = "residual is not finite (NaN or Inf) at iteration " + std::to_string(k);
      log->warn("{}", res.failure);
      return res;
    }
    bool inc_ok = true;
    if (p.require_increment && k > 0) {
      const double dn = res.increment_norms.back();
      inc_ok = (p.abs_increment > 0 && dn <= p.abs_increment) ||
               (p.rel_increment > 0 && dn <= p.rel_increment);
    }
    const bool res_ok =
        rn <= p.abs_residual || (k > 0 && rn <= p.rel_residual * r0) || (k == 0 && rn == 0.0);
    double order = res.observed_order();
    if (k == 0)
      log->debug("iteration {:2d}: |r| = {:.3e}", k, rn);
    else if (std::isfinite(order))
      log->debug("iteration {:2d}: |r| = {:.3e}  |dx| = {:.3e}  order {:.2f}", k, rn,
                 res.increment_norms.back(), order);
    else
      log->debug("iteration {:2d}: |r| = {:.3e}  |dx| = {:.3e}", k, rn, res.increment_norms.back());
    if (res_ok && inc_ok && (k == 0 || !system.after_iteration(k))) {
      res.converged = true;
      res.iterations = k;
      return res;
    }
    if (k >= p.max_iterations) {
      res.iterations = k;
      res.failure = "no convergence in " + std::to_string(p.max_iterations) +
                    " iterations (|r| = " + std::to_string(rn) + ", |r0| = " + std::to_string(r0) +
                    ")";
      log->warn("{}", res.failure);
      return res;
    }
    if (k > 0 && rn > p.divergence_factor * std::max(r0, p.abs_residual)) {
      res.iterations = k;
      res.failure = "diverged: |r| grew from " + std::to_string(r0) + " to " + std::to_string(rn);
      log->warn("{}", res.failure);
      return res;
    }
    try {
      if (need_J) linear_->factorize(J);
      dx_.resize(r_.size());
      linear_->solve(r_, dx_);
    } catch (const LinearSolverError& e) {
      res.iterations = k;
      res.failure = std::string("linear solver failed: ") + e.what();
      log->warn("{}", res.failure);
      return res;
    }
    dx_ = -dx_;
    res.increment_norms.push_back(dx_.norm());
    double step = p.damping;
    system.apply_increment(dx_, step);
    if (p.line_search == LineSearch::backtracking) {
      // Halve the step while the residual norm does not decrease.
      for (int ls = 0; ls < p.max_line_search_steps; ++ls) {
        system.evaluate(r_trial_, nullptr);
        const double rt = r_trial_.norm();
        if (std::isfinite(rt) && rt < rn) break;
        system.apply_increment(dx_, -0.5 * step);
        step *= 0.5;
        log->debug("  line search: step {:.4f} (|r| = {:.3e})", step, rt);
      }
    }
  }
}

}  // namespace fsci::core
