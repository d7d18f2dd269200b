#pragma once
// The time discretization of the fluid's u_t (and of the ALE mesh displacement, whose discrete
// time derivative is the grid velocity): one-step theta (backward Euler with theta = 1) and
// variable-step BDF2. Each writes u_t at the new level as alpha0 u_{n+1} - h with the history
// h of the past levels; the same function gives alpha0 and h to the fluid (FluidField) and the
// XFEM fluid (XfemFluidField):
//
//   const TimeHistory th = time_history(scheme, theta, backward_euler, dt, dt_prev);
//   kp.alpha0 = th.alpha0;  hist = th.history(x_n, x_nm1, udot_n);
//
// theta:  alpha0 = 1 / (theta dt),   h = alpha0 x_n + (1 - theta) / theta udot_n
// bdf2:   w = dt / dt_prev,  alpha0 = (1 + 2w) / ((1 + w) dt),
//         h = ((1 + w) x_n - w^2 / (1 + w) x_{n-1}) / dt
// backward_euler (the first step of a BDF2 run, or a theta run started with backward Euler)
// takes the theta formulas with theta = 1.
#include <Eigen/Dense>
#include <stdexcept>

#include "fluid/FluidParams.hpp"

namespace fsci::fluid {

struct TimeHistory {
  bool bdf2 = false;
  double theta = 1.0, w = 0.0, dt = 0.0, alpha0 = 0.0;

  // h for states x_n, x_{n-1} and the derivative udot_n at the last level (any Eigen vectors
  // of one size; the unused one is not read).
  template <class V>
  Eigen::VectorXd history(const V& x_n, const V& x_nm1, const V& udot_n) const {
    if (bdf2) return ((1 + w) * x_n - w * w / (1 + w) * x_nm1) / dt;
    return x_n * alpha0 + (1 - theta) / theta * udot_n;
  }
};

// backward_euler: this step takes backward Euler (theta = 1) whatever the scheme.
inline TimeHistory time_history(TimeScheme scheme, double theta, bool backward_euler, double dt,
                                double dt_prev) {
  if (scheme != TimeScheme::theta && scheme != TimeScheme::bdf2)
    throw std::logic_error("time_history: a stationary scheme has no history");
  if (!(dt > 0)) throw std::invalid_argument("fluid: transient step needs dt > 0");
  TimeHistory th;
  th.dt = dt;
  if (scheme == TimeScheme::theta || backward_euler) {
    th.theta = (scheme == TimeScheme::theta && !backward_euler) ? theta : 1.0;
    th.alpha0 = 1.0 / (th.theta * dt);
  } else {
    th.bdf2 = true;
    th.w = dt / dt_prev;
    th.alpha0 = (1 + 2 * th.w) / ((1 + th.w) * dt);
  }
  return th;
}

}  // namespace fsci::fluid
