#pragma once
// The first iterate of a step's coupling iteration, extrapolated in time from the converged
// interface values of the last steps: constant (x_n), linear (through x_n, x_n-1) or quadratic
// (through x_n, x_n-1, x_n-2) Lagrange extrapolation to t_n+1 (for a constant dt: x_n,
// 2 x_n - x_n-1, 3 x_n - 3 x_n-1 + x_n-2). With fewer values stored than the order needs (the
// first steps) it extrapolates with what it has. A good predictor saves coupling iterations
// (Kuettler & Wall 2008 use the linear one) and, for IQN, keeps the first secant pair small.
//
// Calling order: converged(t_0, x_0) once with the initial state; per step predict(t_new), then
// converged(t_new, x) when the step is accepted; save/load with the checkpoint.
#include <Eigen/Dense>
#include <deque>
#include <string>

#include "core/io/Checkpoint.hpp"

namespace fsci::coupling {

enum class PredictorKind { constant, linear, quadratic };

class Predictor {
 public:
  explicit Predictor(PredictorKind kind = PredictorKind::linear) : kind_(kind) {}
  Eigen::VectorXd predict(double t_new) const;
  void converged(double t, const Eigen::VectorXd& x);
  bool empty() const { return history_.empty(); }
  void save(core::Checkpoint& cp, const std::string& prefix) const;
  void load(const core::Checkpoint& cp, const std::string& prefix);
  PredictorKind kind() const { return kind_; }

 private:
  PredictorKind kind_;
  std::deque<std::pair<double, Eigen::VectorXd>> history_;  // newest first
  int order() const { return static_cast<int>(kind_); }
};

// Config word <-> kind: "constant", "linear", "quadratic".
const char* predictor_word(PredictorKind kind);
bool predictor_from_word(const std::string& word, PredictorKind& out);

}  // namespace fsci::coupling
