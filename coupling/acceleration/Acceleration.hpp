#pragma once
// Acceleration of a fixed-point iteration x = H(x) on an interface vector: the partitioned
// coupling's H is "fluid, then structure" (serial Dirichlet-Neumann) or both fields at once
// (parallel). One small class per scheme behind this interface; make_acceleration() is the only
// code that maps a kind to a class, and nothing downcasts to a scheme.
//
// Calling order, per time step:
//   initialize(scale)                  at the step's first iteration, before accelerate(); drops
//                                      whatever an abandoned (rejected) step left behind
//   per iteration k = 0, 1, ...:
//     x_next = accelerate(x_tilde, r)  x_tilde = H(x_k), r = x_tilde - x_k
//   converged()                        the step converged at its last x_tilde: keep what later
//                                      steps reuse (Aitken's omega, IQN columns, IMVJ Jacobian)
//   save(cp, prefix) / load(cp, prefix) at checkpoints: the state kept between steps
//
// `scale` weighs the entries in every inner product a scheme forms (its size fixes the vector
// length): 1 for a single quantity (serial), 1/|block| per block when displacements and forces
// are iterated together (parallel), so that neither dominates the least-squares problems.
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "core/io/Checkpoint.hpp"

namespace fsci::coupling {

enum class AccelerationKind { none, constant, aitken, iqn_ils, iqn_imvj };

// How IQN-IMVJ bounds the memory of its Jacobian across steps (Scheufele & Mehl 2017).
enum class ImvjRestart { svd, zero };

struct AccelerationParams {
  AccelerationKind kind = AccelerationKind::aitken;
  // constant: omega. aitken: omega of the very first iteration. IQN: the relaxation of an
  // iteration without any secant information (the first iteration of the first step).
  double relaxation = 0.5;
  // aitken: later steps start from the previous step's last omega, |omega| <= max_relaxation.
  double max_relaxation = 1.0;
  // IQN-ILS: columns of the last `reuse_steps` converged steps are kept (Degroote et al. 2009).
  int reuse_steps = 8;
  // IQN: a column whose part orthogonal to the newer columns is shorter than `filter` times
  // its length is dropped (QR2 filter, Haelterman et al. 2016).
  double filter = 1e-3;
  int max_columns = 100;  // IQN: at most this many columns in one least-squares problem
  // IQN-IMVJ: every `restart_steps` converged steps the Jacobian of the past steps is compressed
  // (svd: truncated SVD keeping singular values >= restart_truncation * the largest) or dropped
  // (zero). 0: never (the low-rank history grows with the run).
  int restart_steps = 8;
  double restart_truncation = 1e-3;
  ImvjRestart restart = ImvjRestart::svd;
};

class Acceleration {
 public:
  virtual ~Acceleration() = default;
  virtual std::string name() const = 0;
  virtual void initialize(const Eigen::VectorXd& scale) = 0;
  virtual Eigen::VectorXd accelerate(const Eigen::VectorXd& x_tilde,
                                     const Eigen::VectorXd& residual) = 0;
  virtual void converged() = 0;
  virtual void save(core::Checkpoint& cp, const std::string& prefix) const = 0;
  virtual void load(const core::Checkpoint& cp, const std::string& prefix) = 0;
  // The relaxation factor of the last iteration, NaN for schemes without one (monitor).
  virtual double relaxation() const;
  // Columns of the secant least-squares problem of the last iteration (0 for relaxation).
  virtual int columns() const { return 0; }
};

std::unique_ptr<Acceleration> make_acceleration(const AccelerationParams& params);

// Config word <-> kind: "none", "constant", "aitken", "iqn-ils", "iqn-imvj".
const char* acceleration_word(AccelerationKind kind);
bool acceleration_from_word(const std::string& word, AccelerationKind& out);

}  // namespace fsci::coupling
