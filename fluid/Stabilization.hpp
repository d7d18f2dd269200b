#pragma once
// The stabilization parameters of the residual-based SUPG / PSPG / grad-div terms, evaluated
// at one quadrature point.
//
// Element metric (Taylor, Hughes & Zarins 1998; the form used in 4C's fluid, Gravemeier et al.
// 2010):  G = s * J^{-T} J^{-1},  G_ij = sum_k (dxi_k/dx_i)(dxi_k/dx_j),
// with s = p^2 so that G measures the nodal spacing h/p of quadratic cells. The reference
// cells are those of CellType.hpp ([-1,1] tensor cells, unit simplices), as in 4C: a simplex
// therefore sees a metric about 4 times smaller than a tensor cell of the same size, i.e. a
// larger tau. On the P1/P1 tet4 Beltrami test this gives a 2.4 times smaller pressure error
// than the tensor-cell scaling (C_I = 576 instead of 36), with the same rates (u 2/1, p 1.6).
//
//   tau_M = ( (2/dt)^2 + u.G.u + C_I nu^2 G:G )^{-1/2}        [time]
//   tau_C = 1 / (tau_M tr G)                                  [length^2 / time]
//
// nu = mu / rho is the kinematic viscosity, u the convective velocity at the point, C_I = 36
// (Shakib's inverse-estimate constant; the p-scaling of G accounts for quadratic cells), and
// the (2/dt)^2 term is dropped in stationary problems (and on request in transient ones, so
// the spatial discretization does not change with dt). The derivative of tau with respect to
// u is NOT linearized (a standard simplification: Newton then converges slightly less than
// quadratically when the stabilization dominates).
#include <Eigen/Dense>
#include <cmath>

#include "core/fem/CellType.hpp"

namespace fsci::fluid {

struct Tau {
  double m = 0.0;  // momentum (SUPG, PSPG)
  double c = 0.0;  // continuity (grad-div)
};

constexpr double metric_scale(core::CellType t) {
  const double p = core::cell_order(t);
  return p * p;
}

template <int D>
inline Tau compute_tau(const Eigen::Matrix<double, D, D>& Jinv, double scale,
                       const Eigen::Matrix<double, D, 1>& u, double nu, double dt, double c_i) {
  const Eigen::Matrix<double, D, D> G = scale * (Jinv.transpose() * Jinv);
  double s = u.dot(G * u) + c_i * nu * nu * G.squaredNorm();
  if (dt > 0) s += 4.0 / (dt * dt);
  Tau t;
  t.m = 1.0 / std::sqrt(s);
  t.c = 1.0 / (t.m * G.trace());
  return t;
}

}  // namespace fsci::fluid
