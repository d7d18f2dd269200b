#pragma once
// Interface quasi-Newton with a multi-vector update of the inverse Jacobian (IQN-IMVJ; Lindner,
// Mehl, Scheufele & Uekermann, "A comparison of various quasi-Newton schemes for partitioned
// fluid-structure interaction", ECCOMAS Coupled Problems 2015), with restart (Scheufele & Mehl,
// "Robust multisecant quasi-Newton variants for parallel fluid-structure simulations - and
// other multiphysics applications", SIAM J. Sci. Comput. 39, 2017).
//
// Where IQN-ILS keeps past steps' columns, IMVJ keeps the past steps' Jacobian J_prev (of x~
// with respect to r) and, within a step, takes the Jacobian closest to it in the Frobenius
// norm that satisfies the step's secant equations J V = W:
//   J = J_prev + (W - J_prev V) (V^T S^2 V)^-1 V^T S^2,     x_next = x~_k - J r_k.
// With J_prev = 0 this is IQN-ILS without reuse. J_prev is never formed: it is a sum of
// low-rank terms A_c B_c^T, one per converged step (A = W - J_prev V, B = S Q R^-T from the
// weighted QR of V), so memory and work grow with the steps, not with n^2. Every
// `restart_steps` steps the sum is compressed to one truncated SVD (restart: svd) or dropped
// (restart: zero).
#include <vector>

#include "coupling/acceleration/Acceleration.hpp"

namespace fsci::coupling {

class IqnImvj final : public Acceleration {
 public:
  explicit IqnImvj(const AccelerationParams& p);
  std::string name() const override { return "iqn-imvj"; }
  void initialize(const Eigen::VectorXd& scale) override;
  Eigen::VectorXd accelerate(const Eigen::VectorXd& x_tilde,
                             const Eigen::VectorXd& residual) override;
  void converged() override;
  void save(core::Checkpoint& cp, const std::string& prefix) const override;
  void load(const core::Checkpoint& cp, const std::string& prefix) override;
  int columns() const override { return last_columns_; }
  // Rank of the stored past-steps Jacobian (sum of the chunks' ranks).
  int history_rank() const;

 private:
  struct Chunk {
    Eigen::MatrixXd A, B;  // J_prev contribution A B^T
  };
  AccelerationParams p_;
  std::vector<Chunk> chunks_;
  int steps_since_restart_ = 0;
  Eigen::MatrixXd V_, W_;  // this step's secant columns, newest first
  Chunk current_;          // the step's update of the last iteration
  Eigen::VectorXd scale_, r_prev_, xt_prev_;
  bool has_prev_ = false;
  int last_columns_ = 0;

  Eigen::VectorXd apply_previous(const Eigen::VectorXd& y) const;  // J_prev y
  void restart();
};

}  // namespace fsci::coupling
