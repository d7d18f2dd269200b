#pragma once
// Interface quasi-Newton with an approximation of the inverse Jacobian from a least-squares
// model (IQN-ILS; Degroote, Bathe & Vierendeels, "Performance of a new partitioned procedure
// versus a monolithic procedure in fluid-structure interaction", Comput. Struct. 87, 2009).
//
// The secant pairs of the iterations, newest first,
//   V = [r_k - r_{k-1}, r_{k-1} - r_{k-2}, ...],  W = [x~_k - x~_{k-1}, ...],
// give c = argmin |S (V c + r_k)| (S the weights) and x_next = x~_k + W c: the residual the
// secant model predicts for x_next vanishes in the span of V. The columns of the last
// `reuse_steps` converged steps stay in V and W (they hold the interface operator's response,
// which changes slowly from step to step), so later steps start with a quasi-Newton update
// instead of a relaxation; dependent columns are filtered out (FilteredQr.hpp). An iteration
// with no column at all (the first of the run, or of every step without reuse) is relaxed with
// params.relaxation.
//
// On a linear H with an n-dimensional interface the iteration ends after at most n + 1
// evaluations (it is then a Krylov method, equivalent to GMRES on r(x) = 0).
#include <deque>

#include "coupling/acceleration/Acceleration.hpp"

namespace fsci::coupling {

class IqnIls final : public Acceleration {
 public:
  explicit IqnIls(const AccelerationParams& p);
  std::string name() const override { return "iqn-ils"; }
  void initialize(const Eigen::VectorXd& scale) override;
  Eigen::VectorXd accelerate(const Eigen::VectorXd& x_tilde,
                             const Eigen::VectorXd& residual) override;
  void converged() override;
  void save(core::Checkpoint& cp, const std::string& prefix) const override;
  void load(const core::Checkpoint& cp, const std::string& prefix) override;
  int columns() const override { return last_columns_; }

 private:
  struct Column {
    Eigen::VectorXd v, w;
    int step;  // the step counter when the column was made
  };
  AccelerationParams p_;
  std::deque<Column> columns_;  // newest first
  int step_ = 0;                // converged steps so far
  Eigen::VectorXd scale_, r_prev_, xt_prev_;
  bool has_prev_ = false;
  int last_columns_ = 0;
};

}  // namespace fsci::coupling
