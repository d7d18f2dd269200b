#pragma once
// Generalized-alpha time integration (Chung & Hulbert 1993, J. Appl. Mech. 60) for
//   M a + f(d) = f_ext:
// the balance is enforced at generalized mid-points,
//   M [(1 - alpha_m) a_{n+1} + alpha_m a_n] + (1 - alpha_f) f(d_{n+1}) + alpha_f f(d_n)
//     = (1 - alpha_f) f_ext,{n+1} + alpha_f f_ext,n,
// with the Newmark relations
//   a_{n+1} = (d_{n+1} - d_n - dt v_n) / (beta dt^2) - (1 - 2 beta) / (2 beta) a_n,
//   v_{n+1} = v_n + dt [(1 - gamma) a_n + gamma a_{n+1}].
// The state-dependent forces are averaged ("TR-like", Kuhl & Crisfield 1999) rather than
// evaluated at the averaged displacement; for linear f both are the same scheme. From the
// spectral radius at infinite frequency rho_inf in [0, 1]:
//   alpha_m = (2 rho_inf - 1)/(rho_inf + 1), alpha_f = rho_inf/(rho_inf + 1),
//   beta = (1 - alpha_m + alpha_f)^2 / 4,   gamma = 1/2 - alpha_m + alpha_f,
// second-order accurate, unconditionally stable for linear problems; rho_inf = 1 is the
// trapezoidal rule (no dissipation). Newmark is the special case alpha_m = alpha_f = 0.
// The effective tangent is (1 - alpha_m)/(beta dt^2) M + (1 - alpha_f) K_T.
#include <Eigen/Dense>

namespace fsci::structure {

struct GeneralizedAlpha {
  double alpha_m = 0.0, alpha_f = 0.0, beta = 0.25, gamma = 0.5;

  static GeneralizedAlpha chung_hulbert(double rho_inf) {
    GeneralizedAlpha g;
    g.alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
    g.alpha_f = rho_inf / (rho_inf + 1.0);
    g.beta = 0.25 * (1.0 - g.alpha_m + g.alpha_f) * (1.0 - g.alpha_m + g.alpha_f);
    g.gamma = 0.5 - g.alpha_m + g.alpha_f;
    return g;
  }
  static GeneralizedAlpha newmark(double beta, double gamma) { return {0.0, 0.0, beta, gamma}; }

  double mass_weight(double dt) const { return (1.0 - alpha_m) / (beta * dt * dt); }
  double stiffness_weight() const { return 1.0 - alpha_f; }

  // a_{n+1}, v_{n+1} from d_{n+1} and the step-start state.
  void update(double dt, const Eigen::VectorXd& d, const Eigen::VectorXd& dn,
              const Eigen::VectorXd& vn, const Eigen::VectorXd& an, Eigen::VectorXd& v,
              Eigen::VectorXd& a) const {
    a = (d - dn - dt * vn) / (beta * dt * dt) - ((1.0 - 2.0 * beta) / (2.0 * beta)) * an;
    v = vn + dt * ((1.0 - gamma) * an + gamma * a);
  }
};

}  // namespace fsci::structure
