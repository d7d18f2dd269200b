#include "core/nonlinear/NewtonSolver.hpp"

#include <cmath>
#include <limits>

#include "core/log/Log.hpp"
#include "core/util/StopSignal.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::core {

double NewtonResult::observed_order() const {
  const size_t n = residual_norms.size();
  if (n < 3) return std::numeric_limits<double>::quiet_NaN();
  const double a = residual_norms[n - 3], b = residual_norms[n - 2], c = residual_norms[n - 1];
  if (a <= 0 || b <= 0 || c <= 0 || a == b) return std::numeric_limits<double>::quiet_NaN();
  return std::log(c / b) / std::log(b / a);
}

NewtonTolerances NewtonParams::tolerances(const std::string& block) const {
  auto it = blocks.find(block);
  if (it != blocks.end()) return it->second;
  return {abs_residual, rel_residual, abs_increment, rel_increment};
}

NewtonSolver::NewtonSolver(NewtonParams params, std::unique_ptr<LinearSolver> linear,
                           std::string log_name)
    : params_(params), linear_(std::move(linear)), log_name_(std::move(log_name)) {}

namespace {

double block_norm(const Eigen::VectorXd& v, const NewtonBlock& b) {
  double s = 0;
  for (int e : b.equations) s += v[e] * v[e];
  return std::sqrt(s);
}

constexpr double kJumpFactor = 10.0;

// Norms in failure messages and logs: significant digits, whatever the units.
std::string g(double v) {
  return fmt::format("{:.4g}", v);
}

}  // namespace

NewtonResult NewtonSolver::solve(NewtonSystem& system, SparseMatrix& J) {
  auto log = logger(log_name_);
  NewtonResult res;
  system.begin_solve();
  const auto& p = params_;
  std::vector<NewtonBlock> blocks = system.blocks();
  if (blocks.empty()) blocks.push_back({"solution", {}, false});
  const bool single_default = blocks.size() == 1 && blocks[0].equations.empty();
  std::vector<NewtonTolerances> tol;
  for (const auto& b : blocks) {
    res.block_names.push_back(b.name);
    tol.push_back(p.tolerances(b.name));
  }
  const size_t nb = blocks.size();
  std::vector<double> rb(nb), r0b(nb), db(nb), rb_prev(nb);
  double r0 = 0;
  for (int k = 0;; ++k) {
    system.begin_iteration(k);
    const bool need_J = !p.reuse_jacobian || k == 0;
    system.evaluate(r_, need_J ? &J : nullptr);
    const bool changed = system.discrete_state_changed();
    res.state_changed.push_back(changed ? 1 : 0);
    const double rn = r_.norm();
    res.residual_norms.push_back(rn);
    for (size_t b = 0; b < nb; ++b)
      rb[b] = blocks[b].condensed ? 0.0 : (single_default ? rn : block_norm(r_, blocks[b]));
    res.block_residual_norms.push_back(rb);
    if (k == 0) {
      r0 = rn;
      r0b = rb;
      rb_prev = rb;
    }
    if (!std::isfinite(rn)) {
      res.iterations = k;
      res.failure = "residual is not finite (NaN or Inf) at iteration " + std::to_string(k);
      log->warn("{}", res.failure);
      return res;
    }
    // The convergence test, block by block.
    bool all_res = true, all_inc = k > 0, all_either = true;
    const bool logging = log->should_log(spdlog::level::debug);
    std::string line;
    for (size_t b = 0; b < nb; ++b) {
      const NewtonTolerances& t = tol[b];
      // At k = 0 the relative test would hold trivially: only the floor counts.
      const double bound =
          k == 0 ? t.abs_residual : std::max(t.rel_residual * r0b[b], t.abs_residual);
      const bool res_ok = blocks[b].condensed || rb[b] <= bound;
      bool inc_ok = false;
      if (k > 0) {
        const double xn = system.state_norm(static_cast<int>(b));
        // The increment describes the error of the previous iterate; a residual that jumped
        // since (more than tenfold) says it does not describe this one.
        const bool no_jump = rb[b] <= kJumpFactor * rb_prev[b];
        inc_ok = no_jump && db[b] <= std::max(t.rel_increment * xn, t.abs_increment);
      }
      all_res = all_res && res_ok;
      all_inc = all_inc && inc_ok;
      all_either = all_either && (res_ok || inc_ok);
      if (!logging) continue;
      if (nb > 1 || blocks[b].name != "solution") line += "  " + blocks[b].name + ":";
      if (!blocks[b].condensed) line += fmt::format(" |r| = {:.3e}", rb[b]);
      if (k > 0) line += fmt::format(" |dx| = {:.3e}", db[b]);
    }
    rb_prev = rb;
    bool ok = false;
    switch (p.test) {
      case ConvergenceTest::residual:
        ok = all_res;
        break;
      case ConvergenceTest::residual_and_increment:
        ok = all_res && (all_inc || rn == 0.0);
        break;
      case ConvergenceTest::residual_or_increment:
        ok = all_either;
        break;
    }
    const double order = res.observed_order();
    if (logging)
      log->debug("iteration {:2d}:{}{}{}", k, line,
                 std::isfinite(order) ? fmt::format("  order {:.2f}", order) : std::string(),
                 changed ? "  (discrete state changed)" : "");
    if (ok && !changed) {
      res.converged = true;
      res.iterations = k;
      return res;
    }
    // A stop request (SIGINT/SIGTERM, core/util/StopSignal.hpp) during a long step: an iterate
    // that converged was returned above; otherwise stop before the next linear solve, unconverged,
    // so that the time loop rolls the step back within one iteration (and sees the request).
    if (const int sig = stop_signal()) {
      res.iterations = k;
      res.failure = fmt::format("stopped by {} at iteration {}", signal_name(sig), k);
      log->warn("{}", res.failure);
      return res;
    }
    if (k >= p.max_iterations) {
      res.iterations = k;
      res.failure = "no convergence in " + std::to_string(p.max_iterations) +
                    " iterations (|r| = " + g(rn) + ", |r0| = " + g(r0);
      if (k > 0) res.failure += ", last |dx| = " + g(res.increment_norms.back());
      if (changed) res.failure += "; the discrete state (active set) still changes";
      res.failure += ")";
      log->warn("{}", res.failure);
      return res;
    }
    if (k > 0 && rn > p.divergence_factor * std::max(r0, p.abs_residual)) {
      res.iterations = k;
      res.failure = "diverged: |r| grew from " + g(r0) + " to " + g(rn);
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
    // Block increments of the Newton direction (condensed blocks: as recovered).
    for (size_t b = 0; b < nb; ++b)
      db[b] = blocks[b].condensed
                  ? system.condensed_increment_norm(static_cast<int>(b))
                  : (single_default ? res.increment_norms.back() : block_norm(dx_, blocks[b]));
    res.block_increment_norms.push_back(db);
  }
}

}  // namespace fsci::core
