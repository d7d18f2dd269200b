#pragma once
// Stateless kernel of the face-oriented ghost penalty (fluid/xfem/XfemParams.hpp) on one
// interior face F between cells K0 and K1 of the same type: with the jumps
// [grad w] = grad w|K0 - grad w|K1 at the face points,
//   s_u ([grad u], [grad v])_F + s_p ([grad p], [grad q])_F,
//   s_u = g_u (mu h + rho |u| h^2 + rho alpha0 h^3),   s_p = g_p h tau_M / rho,
// h = |K0|^(1/d), tau_M from the volume stabilization at the face point (metric of K0), |u|
// lagged. The element vector is [K0 DOFs, K1 DOFs] (a node shared by both appears twice).
//
// Calling order: gather both cells (coordinates, values), the face points in both cells'
// reference coordinates, then evaluate(...).
#include <Eigen/Dense>
#include <cmath>

#include "core/fem/CellType.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "fluid/FluidParams.hpp"
#include "fluid/Stabilization.hpp"
#include "fluid/xfem/XfemParams.hpp"

namespace fsci::fluid::xfem {

template <core::CellType TU, core::CellType TP>
struct GhostPenaltyFace {
  static constexpr int D = core::cell_dim(TU);
  static constexpr int NU = core::cell_num_nodes(TU);
  static constexpr int NP = core::cell_num_nodes(TP);
  static constexpr int NV = NU * D;
  static constexpr int N = NV + NP;  // per cell; the face system has 2N

  // xi0, xi1: reference coordinates of the face points in K0 and K1 (D per point); ds: face
  // measure weights. X0, X1: cell coordinates; v0, v1: element values (velocity then pressure).
  static void evaluate(const KernelParams& kp, const GhostPenaltyParams& gp, double h, int nq,
                       const double* xi0, const double* xi1, const double* ds, const double* X0,
                       const double* X1, const double* v0, const double* v1, double* R, double* K) {
    using Vec = Eigen::Matrix<double, D, 1>;
    constexpr int M = 2 * N;
    const double rho = kp.density, mu = kp.viscosity;
    double N0[NU], dN0r[NU * D], N1[NU], dN1r[NU * D];
    double G[2 * NU][D], GP[2 * NP][D];
    for (int q = 0; q < nq; ++q) {
      core::ShapeFunctions<TU>::values(xi0 + q * D, N0);
      core::ShapeFunctions<TU>::gradients(xi0 + q * D, dN0r);
      core::ShapeFunctions<TU>::values(xi1 + q * D, N1);
      core::ShapeFunctions<TU>::gradients(xi1 + q * D, dN1r);
      core::PointGeometry<D> g0, g1;
      core::compute_jacobian<D>(NU, X0, dN0r, g0);
      core::compute_jacobian<D>(NU, X1, dN1r, g1);
      core::physical_gradients<D>(NU, dN0r, g0, &G[0][0]);
      core::physical_gradients<D>(NU, dN1r, g1, &G[NU][0]);
      for (int a = NU; a < 2 * NU; ++a)
        for (int j = 0; j < D; ++j) G[a][j] = -G[a][j];
      if constexpr (TP == TU) {
        std::copy(&G[0][0], &G[0][0] + 2 * NU * D, &GP[0][0]);
      } else {
        double dP0r[NP * D], dP1r[NP * D];
        core::ShapeFunctions<TP>::gradients(xi0 + q * D, dP0r);
        core::ShapeFunctions<TP>::gradients(xi1 + q * D, dP1r);
        core::physical_gradients<D>(NP, dP0r, g0, &GP[0][0]);
        core::physical_gradients<D>(NP, dP1r, g1, &GP[NP][0]);
        for (int a = NP; a < 2 * NP; ++a)
          for (int j = 0; j < D; ++j) GP[a][j] = -GP[a][j];
      }
      Vec uq = Vec::Zero();
      for (int a = 0; a < NU; ++a)
        for (int i = 0; i < D; ++i) uq[i] += N0[a] * v0[a * D + i];
      const double speed = kp.convection ? uq.norm() : 0.0;
      const double su = gp.velocity * (mu * h + rho * speed * h * h + rho * kp.alpha0 * h * h * h);
      const Tau tau = compute_tau<D>(g0.Jinv, metric_scale(TU), kp.convection ? uq : Vec::Zero(),
                                     mu / rho, kp.tau_dt, kp.stab.c_i);
      const double sp = gp.pressure * h * tau.m / rho;
      // Jumps at the point.
      Eigen::Matrix<double, D, D> ju = Eigen::Matrix<double, D, D>::Zero();  // ju(i, j)
      Vec jp = Vec::Zero();
      for (int a = 0; a < 2 * NU; ++a) {
        const double* va = a < NU ? v0 + a * D : v1 + (a - NU) * D;
        for (int i = 0; i < D; ++i)
          for (int j = 0; j < D; ++j) ju(i, j) += va[i] * G[a][j];
      }
      for (int k = 0; k < 2 * NP; ++k) {
        const double pk = k < NP ? v0[NV + k] : v1[NV + (k - NP)];
        for (int j = 0; j < D; ++j) jp[j] += pk * GP[k][j];
      }
      // Element-vector index of (velocity node a in 0..2NU, component i) and pressure k.
      auto iu = [](int a, int i) { return a < NU ? a * D + i : N + (a - NU) * D + i; };
      auto ip = [](int k) { return k < NP ? NV + k : N + NV + (k - NP); };
      const double w = ds[q];
      for (int a = 0; a < 2 * NU; ++a)
        for (int i = 0; i < D; ++i) {
          double s = 0;
          for (int j = 0; j < D; ++j) s += G[a][j] * ju(i, j);
          R[iu(a, i)] += w * su * s;
        }
      for (int k = 0; k < 2 * NP; ++k) {
        double s = 0;
        for (int j = 0; j < D; ++j) s += GP[k][j] * jp[j];
        R[ip(k)] += w * sp * s;
      }
      if (!K) continue;
      for (int a = 0; a < 2 * NU; ++a)
        for (int b = 0; b < 2 * NU; ++b) {
          double gg = 0;
          for (int j = 0; j < D; ++j) gg += G[a][j] * G[b][j];
          for (int i = 0; i < D; ++i) K[iu(a, i) * M + iu(b, i)] += w * su * gg;
        }
      for (int k = 0; k < 2 * NP; ++k)
        for (int l = 0; l < 2 * NP; ++l) {
          double gg = 0;
          for (int j = 0; j < D; ++j) gg += GP[k][j] * GP[l][j];
          K[ip(k) * M + ip(l)] += w * sp * gg;
        }
    }
  }
};

}  // namespace fsci::fluid::xfem
