#include "core/nonlinear/NewtonSolver.hpp"

#include <algorithm>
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

void NewtonSolver::evaluate(NewtonSystem& system, Eigen::VectorXd& r, SparseMatrix& J, bool tangent,
                            NewtonResult& res) {
  system.evaluate(r, tangent ? &J : nullptr);
  ++res.evaluations;
  if (tangent) ++res.tangents;
}

void NewtonSolver::factorize(const SparseMatrix& J, NewtonResult& res) {
  factor_valid_ = false;
  linear_->factorize(J);
  ++res.factorizations;
  res.factorized_tangent = res.tangents - 1;  // J holds the latest tangent evaluation
  factor_valid_ = true;
  factor_pattern_ = J.pattern_id();
  factor_rows_ = J.rows();
}

void NewtonSolver::adopt_factorization(const SparseMatrix& J) {
  factor_valid_ = true;
  factor_pattern_ = J.pattern_id();
  factor_rows_ = J.rows();
}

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
  double r0 = 0, r_prev = 0, eta = p.forcing_max;
  // modified: whether the last increment came from a factorization older than its start
  // iterate, and the step length it was applied with (line searches change it).
  bool stale_step = false;
  double last_step = 1.0;
  const bool modified = p.method == NewtonMethod::modified && !p.reuse_jacobian;
  const bool inexact = p.method == NewtonMethod::inexact && !p.reuse_jacobian;
  // The kept factorization must be of this pattern (modified, inexact).
  const bool kept = factor_valid_ && J.pattern_id() != 0 && J.pattern_id() == factor_pattern_ &&
                    J.rows() == factor_rows_;
  if (!kept) factor_valid_ = false;
  // Whether the tangent is needed at an iterate, before its residual is known.
  auto tangent_wanted = [&](int k) {
    if (p.reuse_jacobian) return k == 0;
    if (modified) return !factor_valid_;
    return true;  // full; inexact multiplies with it
  };
  // A line search's accepted full step leaves the next iteration's evaluation in r_.
  bool evaluated = false, evaluated_tangent = false;
  for (int k = 0;; ++k) {
    if (!evaluated) {
      system.begin_iteration(k);
      evaluated_tangent = tangent_wanted(k);
      evaluate(system, r_, J, evaluated_tangent, res);
    }
    evaluated = false;
    double rn = r_.norm();
    bool refactor = false;
    // modified: a step made with a factorization older than its start that did not reduce |r|
    // (or left it not finite: an inverted element) is undone, and the start iterate's own
    // tangent is factorized. Full Newton's first step of a large-rotation load step may raise
    // |r| a hundredfold and still converge; a stale step that does so may invert elements.
    if (modified && k > 0 && stale_step && !(rn < r_prev)) {
      system.apply_increment(dx_, -last_step);
      system.begin_iteration(k);
      evaluate(system, r_, J, true, res);
      evaluated_tangent = true;
      refactor = true;
      rn = r_.norm();
      log->debug("  modified Newton: the stale step raised |r| to {}; undone, refactorizing",
                 g(rn));
    }
    // modified: a slow (or growing) iteration makes this iterate's tangent the new matrix.
    if (modified && k > 0 && !refactor && !evaluated_tangent && factor_valid_ &&
        !(rn <= p.refactor_rate * r_prev)) {
      refactor = true;
      system.begin_iteration(k);
      evaluate(system, r_, J, true, res);
      evaluated_tangent = true;
      rn = r_.norm();
    }
    const bool changed = system.discrete_state_changed();
    res.state_changed.push_back(changed ? 1 : 0);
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
    // The increment: J dx = -r, directly or (inexact) by preconditioned GMRES.
    std::string how;
    try {
      dx_.resize(r_.size());
      if (inexact && factor_valid_) {
        if (k > 0) {  // Eisenstat-Walker choice 2, safeguarded
          const double previous = eta;
          eta = 0.9 * (rn / r_prev) * (rn / r_prev);
          if (0.9 * previous * previous > 0.1) eta = std::max(eta, 0.9 * previous * previous);
        }
        // No more accuracy than the residual test asks for (a single general bound).
        const double target = std::max(p.rel_residual * r0, p.abs_residual);
        if (target > 0 && rn > 0) eta = std::max(eta, 0.5 * target / rn);
        eta = std::min(eta, p.forcing_max);
        const GmresResult gr =
            gmres_.solve(J, *linear_, r_, dx_, eta, std::max(1, p.max_krylov_iterations));
        res.krylov_iterations += gr.iterations;
        stale_step = false;  // an (inexact) step with this iterate's tangent
        how = fmt::format("  gmres {} its to {:.2e} (eta {:.2e})", gr.iterations,
                          gr.relative_residual, eta);
        if (!gr.converged) {
          factorize(J, res);
          linear_->solve(r_, dx_);
          how += ", refactorized";
        }
      } else {
        const bool fresh =
            !(modified || inexact) ? (!p.reuse_jacobian || k == 0) : (refactor || !factor_valid_);
        if (fresh) {
          factorize(J, res);
          if (modified || inexact) how = "  factorized";
        }
        stale_step = !fresh;
        try {
          linear_->solve(r_, dx_);
        } catch (const LinearSolverError&) {
          // A kept factorization that another caller replaced or failed: this iterate's own.
          if (fresh) throw;
          if (!evaluated_tangent) {
            evaluate(system, r_, J, true, res);
            evaluated_tangent = true;
          }
          factorize(J, res);
          linear_->solve(r_, dx_);
          how = "  factorized (the kept factorization was gone)";
        }
      }
    } catch (const LinearSolverError& e) {
      factor_valid_ = false;
      res.iterations = k;
      res.failure = std::string("linear solver failed: ") + e.what();
      log->warn("{}", res.failure);
      return res;
    }
    if (logging && !how.empty()) log->debug("  linear:{}", how);
    r_prev = rn;
    dx_ = -dx_;
    res.increment_norms.push_back(dx_.norm());
    double step = p.damping;
    system.apply_increment(dx_, step);
    last_step = step;
    if (p.line_search != LineSearch::none) {
      // The full step's evaluation is the next iteration's when the step is kept.
      system.begin_iteration(k + 1);
      const bool trial_tangent = tangent_wanted(k + 1);
      evaluate(system, r_trial_, J, trial_tangent, res);
      double rt = r_trial_.norm();
      const bool armijo = p.line_search == LineSearch::armijo;
      const bool energy = p.line_search == LineSearch::energy;
      // energy: the slope of the potential along dx, s(a) = dx . r(x + a dx); s(0) < 0 for a
      // descent direction (an SPD tangent). Without descent the test says nothing: full step.
      const double s0 = energy ? dx_.dot(r_) : 0.0;
      double st = energy ? dx_.dot(r_trial_) : 0.0;
      auto good = [&](double r, double alpha, double s) {
        if (!std::isfinite(r)) return false;
        if (energy) return !(s0 < 0) || s <= 0.8 * std::abs(s0);
        return armijo ? r <= (1.0 - 1e-4 * alpha) * rn : r < rn;
      };
      if (good(rt, step, st)) {
        std::swap(r_, r_trial_);
        evaluated = true;
        evaluated_tangent = trial_tangent;
      } else {
        for (int ls = 0; ls < p.max_line_search_steps && !good(rt, step, st); ++ls) {
          double next = 0.5 * step;
          if (energy && std::isfinite(rt) && st > s0) {
            // The root of s interpolated linearly between 0 and the step (regula falsi).
            next = std::clamp(step * s0 / (s0 - st), 0.1 * step, 0.9 * step);
          } else if (armijo && std::isfinite(rt)) {
            // Minimizer of the quadratic through phi(0) = |r|^2 / 2 (slope -|r|^2 along the
            // Newton direction) and phi(step) = |rt|^2 / 2, within [0.1, 0.5] step.
            const double phi0 = 0.5 * rn * rn, dphi0 = -rn * rn, phi1 = 0.5 * rt * rt;
            const double denom = 2.0 * (phi1 - phi0 - dphi0 * step);
            const double a = denom > 0 ? -dphi0 * step * step / denom : 0.5 * step;
            next = std::clamp(a, 0.1 * step, 0.5 * step);
          }
          system.apply_increment(dx_, next - step);
          step = next;
          evaluate(system, r_trial_, J, false, res);
          rt = r_trial_.norm();
          if (energy) st = dx_.dot(r_trial_);
          log->debug("  line search: step {:.4f} (|r| = {:.3e})", step, rt);
        }
        // The next iteration evaluates again (with its tangent) at the accepted point.
      }
    }
    last_step = step;
    // Block increments of the Newton direction (condensed blocks: as recovered).
    for (size_t b = 0; b < nb; ++b)
      db[b] = blocks[b].condensed
                  ? system.condensed_increment_norm(static_cast<int>(b))
                  : (single_default ? res.increment_norms.back() : block_norm(dx_, blocks[b]));
    res.block_increment_norms.push_back(db);
  }
}

}  // namespace fsci::core
