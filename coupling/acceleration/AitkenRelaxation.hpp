#pragma once
// Aitken's Delta^2 dynamic relaxation in the vector form of Irons & Tuck, as Kuettler & Wall,
// "Fixed-point fluid-structure interaction solvers with dynamic relaxation", Comput. Mech. 43
// (2008) use it:
//   omega_k = -omega_{k-1} (r_{k-1} . (r_k - r_{k-1})) / |r_k - r_{k-1}|^2,   x_next = x_k +
//   omega_k r_k
// (inner products weighted by the scale). The first iteration of the run uses
// params.relaxation; every later step starts from the previous step's last omega, bounded to
// |omega| <= params.max_relaxation (Kuettler & Wall's choice: the last omega is a good estimate
// of the next step's, which has nearly the same interface operator).
#include "coupling/acceleration/Acceleration.hpp"

namespace fsci::coupling {

class AitkenRelaxation final : public Acceleration {
 public:
  explicit AitkenRelaxation(const AccelerationParams& p);
  std::string name() const override { return "aitken"; }
  void initialize(const Eigen::VectorXd& scale) override;
  Eigen::VectorXd accelerate(const Eigen::VectorXd& x_tilde,
                             const Eigen::VectorXd& residual) override;
  void converged() override;
  void save(core::Checkpoint& cp, const std::string& prefix) const override;
  void load(const core::Checkpoint& cp, const std::string& prefix) override;
  double relaxation() const override { return omega_; }

 private:
  double max_omega_;
  double omega_;        // of the last iteration
  double omega_start_;  // of the next step's first iteration
  Eigen::VectorXd scale_, r_prev_;
  bool has_prev_ = false;
};

}  // namespace fsci::coupling
