#include "coupling/acceleration/AitkenRelaxation.hpp"

#include <algorithm>
#include <cmath>

#include "coupling/CheckpointData.hpp"

namespace fsci::coupling {

AitkenRelaxation::AitkenRelaxation(const AccelerationParams& p)
    : max_omega_(p.max_relaxation), omega_(p.relaxation), omega_start_(p.relaxation) {}

void AitkenRelaxation::initialize(const Eigen::VectorXd& scale) {
  scale_ = scale;
  has_prev_ = false;
  omega_ = omega_start_;
}

Eigen::VectorXd AitkenRelaxation::accelerate(const Eigen::VectorXd& x_tilde,
                                             const Eigen::VectorXd& r) {
  if (scale_.size() != r.size()) scale_ = Eigen::VectorXd::Ones(r.size());
  if (has_prev_) {
    const Eigen::VectorXd dr = scale_.cwiseProduct(r - r_prev_);
    const double den = dr.squaredNorm();
    // r_k == r_{k-1}: no new information, keep omega.
    if (den > 0) omega_ = -omega_ * scale_.cwiseProduct(r_prev_).dot(dr) / den;
  }
  r_prev_ = r;
  has_prev_ = true;
  return x_tilde - (1.0 - omega_) * r;
}

void AitkenRelaxation::converged() {
  omega_start_ = std::clamp(omega_, -max_omega_, max_omega_);
  has_prev_ = false;
}

void AitkenRelaxation::save(core::Checkpoint& cp, const std::string& prefix) const {
  cp.scalars[prefix + "omega_start"] = omega_start_;
}

void AitkenRelaxation::load(const core::Checkpoint& cp, const std::string& prefix) {
  omega_start_ = load_scalar(cp, prefix + "omega_start");
  omega_ = omega_start_;
  has_prev_ = false;
}

}  // namespace fsci::coupling
