#pragma once
// Stateless element kernel of the incompressible Navier-Stokes equations (paper eq. 1-7, 23,
// 28-32), templated on the velocity cell type TU and the pressure cell type TP (TP == TU:
// stabilized equal order; TP = linear_cell_type(TU): Taylor-Hood).
//
// It integrates over the quadrature points it is GIVEN: a core::Tabulation of the parent
// element at arbitrary reference points with weights (tu for velocity and geometry, tp for
// pressure, at the same points). A whole element passes its Gauss rule; a cut element later
// passes the points of its fluid integration cells, one call per cell or all at once, and the
// kernel ADDS to R and K, so contributions accumulate.
//
// Calling order: fill Data (gathered element values), then evaluate(params, tu, tp, data, R, K).
//
// Strong momentum residual (force per volume), discrete in time through alpha0 and h:
//   r_M = rho (alpha0 u - h) + rho (c.grad) u + grad p - mu div(grad u [+ grad u^T]) - b
// with the convective velocity c = u on a fixed mesh and c = u - w on an ALE mesh moving with
// the grid velocity w (the ALE convective form; alpha0 u - h is then the time derivative at a
// fixed grid point and all integrals are over the current configuration, whose coordinates
// the assembler passes as X).
// (stationary: alpha0 = 0, h = 0; one-step-theta: alpha0 = 1/(theta dt),
//  h = u_n/(theta dt) + (1-theta)/theta du_n/dt; BDF2: alpha0 = 3/(2dt), h = (4u_n - u_n-1)/(2dt)).
// Weak form, per element (v, q test functions; tau from Stabilization.hpp):
//   (v, rho(alpha0 u - h) + rho (u.grad)u - b) + (grad v, mu grad u)   [or (grad v, 2 mu eps(u))]
//   - (div v, p) + (q, div u)                                          Galerkin
//   + (tau_M (u.grad) v, r_M)                                          SUPG
//   + (tau_M / rho grad q, r_M)                                        PSPG
//   + (rho tau_C div v, div u)                                         grad-div
// The second derivatives in r_M use the physical Hessians of the shape functions (including
// the curvature of non-affine cells); they vanish for tri3/tet4 and are skipped there.
//
// Jacobian: consistent Newton linearization of the convective term, of the convective velocity
// in the SUPG test function (tau_M (du.grad) v . r_M) and of r_M; the derivative of tau with
// respect to u is dropped. Picard drops du.grad u and the SUPG test-function variation.
//
// Element-local DOF order (core::DofMap): velocity node-major (a*D + i), then pressure nodes.
// K is row-major N x N, row = test function.
#include <Eigen/Dense>
#include <algorithm>

#include "core/fem/CellType.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "fluid/FluidParams.hpp"
#include "fluid/Stabilization.hpp"

namespace fsci::fluid {

template <core::CellType TU, core::CellType TP>
struct NavierStokesElement {
  static constexpr int D = core::cell_dim(TU);
  static constexpr int NU = core::cell_num_nodes(TU);
  static constexpr int NP = core::cell_num_nodes(TP);
  static constexpr int NV = NU * D;
  static constexpr int N = NV + NP;
  // Linear simplices have zero second derivatives.
  static constexpr bool has_hessians = !(core::cell_order(TU) == 1 && core::is_simplex(TU));
  static_assert(core::cell_shape(TU) == core::cell_shape(TP), "one reference cell");

  struct Data {
    const double* X = nullptr;     // NU*D node coordinates
    const double* u = nullptr;     // NV velocity
    const double* p = nullptr;     // NP pressure
    const double* hist = nullptr;  // NV history h of the time derivative (nullptr: zero)
    const double* w = nullptr;     // NV grid velocity of an ALE mesh (nullptr: fixed mesh)
    const double* body = nullptr;  // body force at the points, D per point (nullptr: zero)
  };

  static void evaluate(const KernelParams& kp, const core::Tabulation& tu,
                       const core::Tabulation& tp, const Data& d, double* R, double* K) {
    using Vec = Eigen::Matrix<double, D, 1>;
    using Mat = Eigen::Matrix<double, D, D>;
    const double rho = kp.density, mu = kp.viscosity, nu = mu / rho, a0 = kp.alpha0;
    const bool conv = kp.convection;
    const bool newton = kp.newton && conv;
    const bool symm = kp.form == ViscousForm::symmetric;
    const bool supg = kp.stab.supg && conv;
    const bool pspg = kp.stab.pspg;
    const bool graddiv = kp.stab.grad_div;
    const bool need_tau = supg || pspg || graddiv;
    const bool hess = has_hessians && (supg || pspg) && !tu.d2N.empty();
    constexpr double scale = metric_scale(TU);

    double dN[NU][D], dP[NP][D], lap[NU];
    double H[has_hessians ? NU : 1][D][D];
    double convN[NU], supgw[NU], drs[NU];

    for (int q = 0; q < tu.num_points; ++q) {
      const double* Nq = tu.values(q);
      core::PointGeometry<D> g;
      core::compute_jacobian<D>(NU, d.X, tu.gradients(q), g);
      const double wJ = tu.weights[q] * g.detJ;
      core::physical_gradients<D>(NU, tu.gradients(q), g, &dN[0][0]);
      const double* Pq = tp.values(q);
      if constexpr (TP == TU) {
        std::copy(&dN[0][0], &dN[0][0] + NU * D, &dP[0][0]);
      } else {
        core::physical_gradients<D>(NP, tp.gradients(q), g, &dP[0][0]);
      }

      // Values at the point.
      Vec uq = Vec::Zero(), hq = Vec::Zero(), gp = Vec::Zero(), wq = Vec::Zero();
      Mat gu = Mat::Zero();  // gu(i, j) = du_i/dx_j
      double pq = 0;
      for (int a = 0; a < NU; ++a)
        for (int i = 0; i < D; ++i) {
          const double ua = d.u[a * D + i];
          uq[i] += Nq[a] * ua;
          for (int j = 0; j < D; ++j) gu(i, j) += ua * dN[a][j];
          if (d.hist) hq[i] += Nq[a] * d.hist[a * D + i];
          if (d.w) wq[i] += Nq[a] * d.w[a * D + i];
        }
      for (int k = 0; k < NP; ++k) {
        pq += Pq[k] * d.p[k];
        for (int i = 0; i < D; ++i) gp[i] += dP[k][i] * d.p[k];
      }

      // Physical Hessians: Hx = J^{-T} (Hxi - sum_k dN/dx_k Hxi(x_k)) J^{-1}.
      Vec lapu = Vec::Zero(), gdivu = Vec::Zero();
      if (hess) {
        const double* d2 = tu.hessians(q);
        Mat Hx[D];
        for (int k = 0; k < D; ++k) Hx[k].setZero();
        for (int a = 0; a < NU; ++a)
          for (int k = 0; k < D; ++k)
            for (int m = 0; m < D; ++m)
              for (int n = 0; n < D; ++n) Hx[k](m, n) += d.X[a * D + k] * d2[(a * D + m) * D + n];
        for (int a = 0; a < NU; ++a) {
          Mat A;
          for (int m = 0; m < D; ++m)
            for (int n = 0; n < D; ++n) A(m, n) = d2[(a * D + m) * D + n];
          for (int k = 0; k < D; ++k) A -= dN[a][k] * Hx[k];
          const Mat Ha = g.Jinv.transpose() * A * g.Jinv;
          lap[a] = Ha.trace();
          for (int i = 0; i < D; ++i)
            for (int j = 0; j < D; ++j) H[a][i][j] = Ha(i, j);
          for (int i = 0; i < D; ++i) {
            lapu[i] += lap[a] * d.u[a * D + i];
            for (int j = 0; j < D; ++j) gdivu[i] += Ha(i, j) * d.u[a * D + j];
          }
        }
      } else {
        std::fill(lap, lap + NU, 0.0);
      }

      // Convective velocity: relative to the grid on an ALE mesh (the time derivative is the
      // one at a fixed grid point, the coordinates X those of the current configuration).
      const Vec c = conv ? Vec(uq - wq) : Vec::Zero();
      const Tau tau = need_tau ? compute_tau<D>(g.Jinv, scale, kp.tau_convective ? c : Vec::Zero(),
                                                nu, kp.tau_dt, kp.stab.c_i)
                               : Tau{};
      Vec bq = Vec::Zero();
      if (d.body)
        for (int i = 0; i < D; ++i) bq[i] = d.body[q * D + i];
      const double divu = gu.trace();
      const Vec cgu = gu * c;
      const Vec gal = rho * (a0 * uq - hq) + rho * cgu - bq;
      Vec rM = gal + gp - mu * lapu;
      if (symm) rM -= mu * gdivu;
      const Mat flux = symm ? Mat(mu * (gu + gu.transpose())) : Mat(mu * gu);
      const double tm_r = tau.m / rho;
      const double gd = graddiv ? rho * tau.c : 0.0;

      for (int a = 0; a < NU; ++a) {
        double s = 0;
        for (int i = 0; i < D; ++i) s += c[i] * dN[a][i];
        convN[a] = s;
        supgw[a] = supg ? tau.m * s : 0.0;
        drs[a] = rho * a0 * Nq[a] + rho * s - mu * lap[a];
      }

      // Residual.
      for (int a = 0; a < NU; ++a)
        for (int i = 0; i < D; ++i) {
          double s = Nq[a] * gal[i] - dN[a][i] * pq + supgw[a] * rM[i] + gd * dN[a][i] * divu;
          for (int j = 0; j < D; ++j) s += dN[a][j] * flux(i, j);
          R[a * D + i] += wJ * s;
        }
      for (int k = 0; k < NP; ++k) {
        double s = Pq[k] * divu;
        if (pspg)
          for (int i = 0; i < D; ++i) s += tm_r * dP[k][i] * rM[i];
        R[NV + k] += wJ * s;
      }
      if (!K) continue;

      // K_uu and K_up.
      for (int a = 0; a < NU; ++a) {
        const double ta = Nq[a] + supgw[a];
        for (int b = 0; b < NU; ++b) {
          double gg = 0;
          for (int i = 0; i < D; ++i) gg += dN[a][i] * dN[b][i];
          const double s =
              wJ * (ta * (rho * a0 * Nq[b] + rho * convN[b]) - supgw[a] * mu * lap[b] + mu * gg);
          double* Kab = K + (a * D) * N + b * D;
          for (int i = 0; i < D; ++i) Kab[i * N + i] += s;
          if (newton) {
            const double w1 = wJ * ta * rho * Nq[b];
            const double w2 = supg ? wJ * tau.m * Nq[b] : 0.0;
            for (int i = 0; i < D; ++i)
              for (int j = 0; j < D; ++j) Kab[i * N + j] += w1 * gu(i, j) + w2 * dN[a][j] * rM[i];
          }
          if (symm) {
            for (int i = 0; i < D; ++i)
              for (int j = 0; j < D; ++j) Kab[i * N + j] += wJ * mu * dN[a][j] * dN[b][i];
            if (hess && supg)
              for (int i = 0; i < D; ++i)
                for (int j = 0; j < D; ++j) Kab[i * N + j] -= wJ * supgw[a] * mu * H[b][i][j];
          }
          if (graddiv)
            for (int i = 0; i < D; ++i)
              for (int j = 0; j < D; ++j) Kab[i * N + j] += wJ * gd * dN[a][i] * dN[b][j];
        }
        for (int l = 0; l < NP; ++l)
          for (int i = 0; i < D; ++i)
            K[(a * D + i) * N + NV + l] += wJ * (-dN[a][i] * Pq[l] + supgw[a] * dP[l][i]);
      }
      // K_pu and K_pp.
      for (int k = 0; k < NP; ++k) {
        double* Kk = K + (NV + k) * N;
        for (int b = 0; b < NU; ++b)
          for (int j = 0; j < D; ++j) {
            double s = Pq[k] * dN[b][j];
            if (pspg) {
              double t = dP[k][j] * drs[b];
              if (newton)
                for (int i = 0; i < D; ++i) t += dP[k][i] * rho * Nq[b] * gu(i, j);
              if (symm && hess)
                for (int i = 0; i < D; ++i) t -= dP[k][i] * mu * H[b][i][j];
              s += tm_r * t;
            }
            Kk[b * D + j] += wJ * s;
          }
        if (pspg)
          for (int l = 0; l < NP; ++l) {
            double gg = 0;
            for (int i = 0; i < D; ++i) gg += dP[k][i] * dP[l][i];
            Kk[NV + l] += wJ * tm_r * gg;
          }
      }
    }
  }
};

// Boundary kernel: the traction h of a Neumann boundary, -(v, h)_Gamma, on a face cell TF
// embedded in D dimensions, integrated over the given face points (tf) with the traction at
// the points (D values per point). Adds to R (face-node-major, a*D + i).
template <core::CellType TF, int D>
struct TractionFace {
  static constexpr int NF = core::cell_num_nodes(TF);
  static void evaluate(const core::Tabulation& tf, const double* X, const double* traction,
                       double* R) {
    for (int q = 0; q < tf.num_points; ++q) {
      Eigen::Matrix<double, D, 1> n;
      const double ds =
          tf.weights[q] * core::surface_measure_and_normal<D>(NF, X, tf.gradients(q), n);
      const double* Nq = tf.values(q);
      for (int a = 0; a < NF; ++a)
        for (int i = 0; i < D; ++i) R[a * D + i] -= ds * Nq[a] * traction[q * D + i];
    }
  }
};

}  // namespace fsci::fluid
