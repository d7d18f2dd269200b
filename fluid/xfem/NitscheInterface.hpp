#pragma once
// Stateless kernel of the embedded Dirichlet condition u = g by Nitsche's method on the
// interface points of one cut cell (the second choice of embedded.method; Burman & Fernandez,
// CMAME 198, 2009; Massing, Larson, Logg & Rognes, J. Sci. Comput. 61, 2014):
//   - (t(u, p), v)_G - (t_v(v), u - g)_G + (alpha (u - g), v)_G - (q, (u - g).n)_G
// with n the outward normal of the fluid on the interface, t the flux of the viscous form
// (laplacian: mu grad u n - p n; symmetric: 2 mu eps(u) n - p n), t_v its viscous part of the
// test function (adjoint consistency), alpha = gamma mu / h + rho max(-u.n, 0) (penalty and
// inflow terms; the inflow factor is lagged in Newton). The continuity term keeps the
// skew-symmetry of the pressure coupling.
//
// The fluid's traction at a point, t_h = t(u, p) - alpha (u - g), is what the fluid receives
// from the interface; the force of the fluid on the structure is -t_h.
//
// Calling order: fill the arrays (element values gathered, g per point), then evaluate(...).
#include <Eigen/Dense>

#include "core/fem/CellType.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "fluid/FluidParams.hpp"

namespace fsci::fluid::xfem {

template <core::CellType TU, core::CellType TP>
struct NitscheInterface {
  static constexpr int D = core::cell_dim(TU);
  static constexpr int NU = core::cell_num_nodes(TU);
  static constexpr int NP = core::cell_num_nodes(TP);
  static constexpr int NV = NU * D;
  static constexpr int N = NV + NP;

  struct Point {
    Eigen::Matrix<double, D, 1> n, uq, g, t;  // outward fluid normal, u, g, flux t(u, p)
    double alpha = 0, w = 0;
  };

  // Flux and penalty at boundary point q; dN receives the physical velocity gradients.
  static Point point(const KernelParams& kp, double gamma, double h, const core::Tabulation& ub,
                     const core::Tabulation& pb, const double* X, const double* u, const double* p,
                     const double* normal_s, const double* g, double w, int q, double (*dN)[D],
                     double* P) {
    Point pt;
    core::PointGeometry<D> geo;
    core::compute_jacobian<D>(NU, X, ub.gradients(q), geo);
    core::physical_gradients<D>(NU, ub.gradients(q), geo, &dN[0][0]);
    const double* Nq = ub.values(q);
    for (int k = 0; k < NP; ++k) P[k] = pb.values(q)[k];
    Eigen::Matrix<double, D, D> gu = Eigen::Matrix<double, D, D>::Zero();
    pt.uq.setZero();
    for (int a = 0; a < NU; ++a)
      for (int i = 0; i < D; ++i) {
        pt.uq[i] += Nq[a] * u[a * D + i];
        for (int j = 0; j < D; ++j) gu(i, j) += u[a * D + i] * dN[a][j];
      }
    double pq = 0;
    for (int k = 0; k < NP; ++k) pq += P[k] * p[k];
    for (int i = 0; i < D; ++i) {
      pt.n[i] = -normal_s[i];
      pt.g[i] = g[i];
    }
    const double mu = kp.viscosity;
    const Eigen::Matrix<double, D, D> flux =
        kp.form == ViscousForm::symmetric ? Eigen::Matrix<double, D, D>(mu * (gu + gu.transpose()))
                                          : Eigen::Matrix<double, D, D>(mu * gu);
    pt.t = flux * pt.n - pq * pt.n;
    const double un = kp.convection ? pt.uq.dot(pt.n) : 0.0;
    pt.alpha = gamma * mu / h + kp.density * std::max(-un, 0.0);
    pt.w = w;
    return pt;
  }

  // Adds the terms of all boundary points of the cell to R and (if K) K (row-major N x N).
  static void evaluate(const KernelParams& kp, double gamma, double h, const core::Tabulation& ub,
                       const core::Tabulation& pb, const double* weights, const double* normals,
                       const double* X, const double* u, const double* p, const double* g,
                       double* R, double* K) {
    const double mu = kp.viscosity;
    const bool symm = kp.form == ViscousForm::symmetric;
    double dN[NU][D], P[NP];
    for (int q = 0; q < ub.num_points; ++q) {
      const Point pt =
          point(kp, gamma, h, ub, pb, X, u, p, normals + 3 * q, g + 3 * q, weights[q], q, dN, P);
      const double* Nq = ub.values(q);
      const Eigen::Matrix<double, D, 1> e = pt.uq - pt.g;
      const double w = pt.w;
      for (int a = 0; a < NU; ++a) {
        double dn_a = 0, de_a = 0;
        for (int j = 0; j < D; ++j) dn_a += dN[a][j] * pt.n[j], de_a += dN[a][j] * e[j];
        for (int i = 0; i < D; ++i) {
          double tv = mu * dn_a * e[i];
          if (symm) tv += mu * pt.n[i] * de_a;
          R[a * D + i] += w * (-pt.t[i] * Nq[a] - tv + pt.alpha * e[i] * Nq[a]);
        }
      }
      for (int k = 0; k < NP; ++k) R[NV + k] -= w * P[k] * e.dot(pt.n);
      if (!K) continue;
      for (int a = 0; a < NU; ++a) {
        double dn_a = 0;
        for (int j = 0; j < D; ++j) dn_a += dN[a][j] * pt.n[j];
        for (int b = 0; b < NU; ++b) {
          double dn_b = 0;
          for (int j = 0; j < D; ++j) dn_b += dN[b][j] * pt.n[j];
          double* Kab = K + (a * D) * N + b * D;
          const double diag =
              w * (-Nq[a] * mu * dn_b - mu * dn_a * Nq[b] + pt.alpha * Nq[a] * Nq[b]);
          for (int i = 0; i < D; ++i) Kab[i * N + i] += diag;
          if (symm)
            for (int i = 0; i < D; ++i)
              for (int m = 0; m < D; ++m)
                Kab[i * N + m] -=
                    w * mu * (Nq[a] * pt.n[m] * dN[b][i] + pt.n[i] * dN[a][m] * Nq[b]);
        }
        for (int l = 0; l < NP; ++l)
          for (int i = 0; i < D; ++i) K[(a * D + i) * N + NV + l] += w * Nq[a] * P[l] * pt.n[i];
      }
      for (int k = 0; k < NP; ++k)
        for (int b = 0; b < NU; ++b)
          for (int m = 0; m < D; ++m) K[(NV + k) * N + b * D + m] -= w * P[k] * Nq[b] * pt.n[m];
    }
  }
};

}  // namespace fsci::fluid::xfem
