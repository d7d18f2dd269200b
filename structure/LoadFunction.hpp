#pragma once
// Scalar and vector functions of the reference position X and time t, as loads, prescribed
// displacements and initial fields are given: a number, an expression string in x, y, z, t
// (core::Expression), or, for programmatic use (tests, manufactured solutions), a callable.
//
// They are evaluated when a load vector is (re)assembled or a boundary value is set, i.e. once
// per time step, never inside the Newton loop, except the follower pressure, which is an
// expression (byte code, no std::function) evaluated at its quadrature points per iteration.
#include <Eigen/Dense>
#include <array>
#include <functional>

#include "core/expr/Expression.hpp"

namespace fsci::structure {

class ScalarFunction {
 public:
  using Callable = std::function<double(const Eigen::Vector3d& X, double t)>;
  ScalarFunction() = default;
  explicit ScalarFunction(double c) : constant_(c) {}
  explicit ScalarFunction(core::Expression e) : expr_(std::move(e)), use_expr_(true) {}
  explicit ScalarFunction(Callable f) : fn_(std::move(f)) {}

  double operator()(const double* X, double t) const {
    if (fn_) return fn_(Eigen::Vector3d(X[0], X[1], X[2]), t);
    if (use_expr_) return expr_(X, t);
    return constant_;
  }
  bool is_constant() const { return !fn_ && (!use_expr_ || expr_.is_constant()); }
  // Callables are assumed to depend on time (they are re-evaluated every step).
  bool depends_on_time() const { return fn_ ? true : (use_expr_ && expr_.depends_on_time()); }
  bool is_zero() const { return !fn_ && !use_expr_ && constant_ == 0.0; }
  const core::Expression* expression() const { return use_expr_ ? &expr_ : nullptr; }

 private:
  double constant_ = 0.0;
  core::Expression expr_;
  bool use_expr_ = false;
  Callable fn_;
};

class VectorFunction {
 public:
  using Callable = std::function<Eigen::Vector3d(const Eigen::Vector3d& X, double t)>;
  VectorFunction() = default;
  explicit VectorFunction(std::array<ScalarFunction, 3> c) : comp_(std::move(c)) {}
  explicit VectorFunction(Callable f) : fn_(std::move(f)) {}
  static VectorFunction constant(const Eigen::Vector3d& v) {
    return VectorFunction(std::array<ScalarFunction, 3>{ScalarFunction(v[0]), ScalarFunction(v[1]),
                                                        ScalarFunction(v[2])});
  }

  Eigen::Vector3d operator()(const double* X, double t) const {
    if (fn_) return fn_(Eigen::Vector3d(X[0], X[1], X[2]), t);
    return {comp_[0](X, t), comp_[1](X, t), comp_[2](X, t)};
  }
  bool depends_on_time() const {
    return fn_ || comp_[0].depends_on_time() || comp_[1].depends_on_time() ||
           comp_[2].depends_on_time();
  }
  bool is_zero() const {
    return !fn_ && comp_[0].is_zero() && comp_[1].is_zero() && comp_[2].is_zero();
  }

 private:
  std::array<ScalarFunction, 3> comp_;
  Callable fn_;
};

}  // namespace fsci::structure
