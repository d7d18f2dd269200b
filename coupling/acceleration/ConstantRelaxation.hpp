#pragma once
// Fixed relaxation: x_next = x_k + omega r_k = x_tilde - (1 - omega) r. omega = 1 is the plain
// fixed-point iteration (the config word `none`); it converges only when the spectral radius of
// H' is below one, which added mass breaks (Causin, Gerbeau & Nobile 2005). A constant
// omega < 2 / (1 - lambda_min) restores convergence for real negative eigenvalues lambda of H',
// at a rate that degrades as the spectrum spreads.
#include "coupling/acceleration/Acceleration.hpp"

namespace fsci::coupling {

class ConstantRelaxation final : public Acceleration {
 public:
  ConstantRelaxation(double omega, std::string name) : omega_(omega), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  void initialize(const Eigen::VectorXd&) override {}
  Eigen::VectorXd accelerate(const Eigen::VectorXd& x_tilde,
                             const Eigen::VectorXd& residual) override {
    return x_tilde - (1.0 - omega_) * residual;
  }
  void converged() override {}
  void save(core::Checkpoint&, const std::string&) const override {}
  void load(const core::Checkpoint&, const std::string&) override {}
  double relaxation() const override { return omega_; }

 private:
  double omega_;
  std::string name_;
};

}  // namespace fsci::coupling
