#pragma once
// The consistent linearization of the 3D mortar integrals of one slave/master element pair
// (MortarPair3D.hpp) without Dual numbers at the quadrature points.
//
// Forward-mode Dual<N> arithmetic through every quadrature point costs about 250 operations on
// 36-wide gradients per point (quad4 against quad4), most of them on gradients that are known
// to be unit vectors (the nodal positions) or to depend on the slave element only. Here the
// quantities made once per slave element (x0, n0, e1, e2 of the auxiliary plane, the dual
// coefficients A) and once per pair (the clip polygon's vertices P_i) stay Dual; everything at
// a quadrature point is double, and each output o (D_j, G_j, M_jl) collects the partial
// derivatives of its integrand with respect to those few Dual quantities and the nodal
// variables (reverse accumulation). The Dual gradients are combined once per pair:
//   d out_o = sum_i c_oi . dP_i + c_o,x0 . dx0 + c_o,e1 . de1 + c_o,e2 . de2 + c_o,n0 . dn0
//             + sum_k S_ok dA_jk + (direct terms in the slave/master positions and normals).
// The partials at a point follow from the implicit function theorem for the projections
// x_T(xi) = y + alpha n0 (d(xi, alpha) = J^-1 (dy + alpha dn0 - sum_a N_a(xi) dX_a)), with
// y = x0 + u e1 + v e2 and (u, v) = c + r (A - c) + t (B - c) on the integration triangle
// (c, A, B), W = w_q (A - c) x (B - c), and the gap g = (beta - alpha) n.n0, n = nt / |nt|,
// nt = sum_a N_a n_a. The result is the same derivative as the Dual pass (to round-off; tested
// in tests/contact/mortar_pair_3d_test.cpp), for the same branch decisions.
//
// Calling order: prepare_slave_3d<Dual<N>>() once per slave element (seeded in the pair
// layout), then linearize_pair_3d() for each master element near it.
#include <Eigen/Core>

#include "contact/MortarPair3D.hpp"

namespace fsci::contact {

// The gradients of one pair's integrals in the pair layout (PairLayout): row D(j), G(j), M(j, l).
template <int NS, int NM>
struct PairGradients {
  static constexpr int size = PairLayout<NS, NM, 3>::size;
  static constexpr int rows = NS * (2 + NM);
  using Grad = Eigen::Matrix<double, size, 1>;
  std::array<Grad, rows> g;
  static constexpr int D(int j) { return j; }
  static constexpr int G(int j) { return NS + j; }
  static constexpr int M(int j, int l) { return 2 * NS + j * NM + l; }
};

// Fills `out` (overwritten) with d(D_j, G_j, M_jl)/d(pair variables) of integrate_pair_3d; false
// where integrate_pair_3d adds nothing. `s` and `xm` carry Dual<N> seeds over the positions
// only, N = 3 (ns + nm): slave node a component i at 3 a + i, master node l at 3 (ns + l) + i;
// the slave normals in `s` are constants (their derivatives are formed here).
template <core::CellType TS, core::CellType TM, int N>
bool linearize_pair_3d(const Slave3D<TS, Dual<N>>& s,
                       const std::array<Vec<Dual<N>, 3>, FaceInfo<TM>::nodes>& xm,
                       const MortarOptions& opt,
                       PairGradients<FaceInfo<TS>::nodes, FaceInfo<TM>::nodes>& out) {
  constexpr int ns = FaceInfo<TS>::nodes, nm = FaceInfo<TM>::nodes;
  using L = PairLayout<ns, nm, 3>;
  using PG = PairGradients<ns, nm>;
  static_assert(N == 3 * (ns + nm));
  constexpr int R = PG::rows;
  constexpr int nsx = ns * 3;  // slave-only Dual quantities have no other nonzero slots
  std::array<Vec<double, 3>, ns> xs_v, nrm_v;
  std::array<Vec<double, 3>, nm> xm_v;
  for (int a = 0; a < ns; ++a) xs_v[a] = values_of(s.x[a]), nrm_v[a] = values_of(s.nrm[a]);
  for (int l = 0; l < nm; ++l) xm_v[l] = values_of(xm[l]);
  Segment3D<Dual<N>> seg;
  if (!segment_pair_3d<TS, TM>(s, xm, xm_v, opt, seg)) return false;
  const int m = seg.m;
  const Vec<double, 3> x0 = values_of(s.x0), n0 = values_of(s.n0), e1 = values_of(s.e1),
                       e2 = values_of(s.e2);
  double A[ns][ns];
  for (int j = 0; j < ns; ++j)
    for (int k = 0; k < ns; ++k) A[j][k] = s.A[j][k].v;
  double P[max_clip_vertices][2];
  for (int i = 0; i < m; ++i) P[i][0] = seg.P[i][0].v, P[i][1] = seg.P[i][1].v;
  const double c[2] = {seg.c[0].v, seg.c[1].v};

  // Per output: coefficients of the Dual quantities (reverse accumulation).
  double cP[R][max_clip_vertices][2] = {};
  double cc[R][2] = {};
  double cx0[R][3] = {}, ce1[R][3] = {}, ce2[R][3] = {}, cn0[R][3] = {};
  double S2[ns] = {}, S3[ns][nm] = {};  // moments multiplying dA_jk (G_j, M_jl)
  for (auto& g : out.g) g.setZero();

  const core::QuadratureRule& rule = core::quadrature(core::Shape::triangle, opt.triangle_degree);
  bool any = false;
  for (int i = 0; i < m; ++i) {
    const int i1 = (i + 1) % m;
    const double ax = P[i][0] - c[0], ay = P[i][1] - c[1], bx = P[i1][0] - c[0],
                 by = P[i1][1] - c[1];
    const double area2 = ax * by - ay * bx;
    if (std::abs(area2) <= 1e-14 * s.area) continue;
    // Per output: coefficients of c0, c1, ax, ay, bx, by and area2 on this triangle.
    double ct[R][7] = {};
    bool tri_any = false;
    for (int q = 0; q < rule.size(); ++q) {
      const double r = rule.point(q)[0], t = rule.point(q)[1];
      const double u = c[0] + r * ax + t * bx, v = c[1] + r * ay + t * by;
      Vec<double, 3> y;
      for (int k = 0; k < 3; ++k) y[k] = x0[k] + u * e1[k] + v * e2[k];
      double xi[2], alpha, eta[2], beta;
      Eigen::Matrix3d Js, Jm;
      if (!detail::project_along<TS>(xs_v, xs_v, y, n0, xi, alpha, &Js)) continue;
      if (!detail::project_along<TM>(xm_v, xm_v, y, n0, eta, beta, &Jm)) continue;
      if (!FaceInfo<TS>::inside(xi, opt.projection_tolerance) ||
          !FaceInfo<TM>::inside(eta, opt.projection_tolerance))
        continue;
      double Ns[ns], dNs[2 * ns], Nm[nm], dNm[2 * nm];
      core::ShapeFunctions<TS>::values(xi, Ns);
      core::ShapeFunctions<TS>::gradients(xi, dNs);
      core::ShapeFunctions<TM>::values(eta, Nm);
      core::ShapeFunctions<TM>::gradients(eta, dNm);
      // The gap and its partials.
      const Vec<double, 3> nt = interpolate<ns, 3>(nrm_v, Ns);
      const double inv_len = 1.0 / std::sqrt(dot(nt, nt));
      const Vec<double, 3> nh = scaled(nt, inv_len);
      const double kn = dot(nh, n0), ba = beta - alpha, gap = ba * kn;
      Vec<double, 3> qv;  // d(nh . n0)/d nt
      for (int k = 0; k < 3; ++k) qv[k] = (n0[k] - nh[k] * kn) * inv_len;
      double qn[ns];
      for (int a = 0; a < ns; ++a) qn[a] = dot(qv, nrm_v[a]);
      double gxi[2] = {0.0, 0.0};  // dg/dxi
      for (int a = 0; a < ns; ++a)
        for (int d = 0; d < 2; ++d) gxi[d] += ba * qn[a] * dNs[2 * a + d];
      const double W = rule.weights[q] * area2;
      double phi[ns], gphi[ns][2];
      for (int j = 0; j < ns; ++j) {
        phi[j] = 0.0;
        gphi[j][0] = gphi[j][1] = 0.0;
        for (int k = 0; k < ns; ++k) {
          phi[j] += A[j][k] * Ns[k];
          gphi[j][0] += A[j][k] * dNs[2 * k];
          gphi[j][1] += A[j][k] * dNs[2 * k + 1];
        }
      }
      for (int k = 0; k < ns; ++k) {
        S2[k] += W * Ns[k] * gap;
        for (int l = 0; l < nm; ++l) S3[k][l] += W * Ns[k] * Nm[l];
      }
      // Pulls the partials of output o back: ws = Js^-T (d/dxi, d/dalpha), wm = Jm^-T (d/deta,
      // d/dbeta), cW = d/dW.
      auto pull = [&](int o, const double ws[3], const double wm[3], double cW) {
        double cy[3];
        for (int k = 0; k < 3; ++k) cy[k] = ws[k] + wm[k];
        auto& g = out.g[o];
        for (int a = 0; a < ns; ++a)
          for (int k = 0; k < 3; ++k) g[L::slave_x + 3 * a + k] -= Ns[a] * ws[k];
        for (int l = 0; l < nm; ++l)
          for (int k = 0; k < 3; ++k) g[L::master_x + 3 * l + k] -= Nm[l] * wm[k];
        double cu = 0.0, cv = 0.0;
        for (int k = 0; k < 3; ++k) {
          cn0[o][k] += alpha * ws[k] + beta * wm[k];
          cx0[o][k] += cy[k];
          ce1[o][k] += u * cy[k];
          ce2[o][k] += v * cy[k];
          cu += cy[k] * e1[k];
          cv += cy[k] * e2[k];
        }
        double* tc = ct[o];
        tc[0] += cu;
        tc[1] += cv;
        tc[2] += r * cu;
        tc[3] += r * cv;
        tc[4] += t * cu;
        tc[5] += t * cv;
        tc[6] += rule.weights[q] * cW;
      };
      // J^-T z for z = (z0, z1, z2).
      auto back = [](const Eigen::Matrix3d& Ji, double z0, double z1, double z2, double* w) {
        for (int k = 0; k < 3; ++k) w[k] = z0 * Ji(0, k) + z1 * Ji(1, k) + z2 * Ji(2, k);
      };
      double wsD[ns][3], wmN[nm][3], wa[3], wb[3];  // of W dphi_j/dxi, dN_l/deta, alpha, beta
      for (int j = 0; j < ns; ++j) back(Js, W * gphi[j][0], W * gphi[j][1], 0.0, wsD[j]);
      for (int l = 0; l < nm; ++l) back(Jm, dNm[2 * l], dNm[2 * l + 1], 0.0, wmN[l]);
      back(Js, gxi[0], gxi[1], -kn, wa);  // dg/d(xi, alpha)
      back(Jm, 0.0, 0.0, kn, wb);         // dg/d(eta, beta)
      for (int j = 0; j < ns; ++j) {
        const double pw = phi[j] * W;
        {  // G_j = sum phi_j W g
          double ws[3], wm[3];
          for (int k = 0; k < 3; ++k) ws[k] = gap * wsD[j][k] + pw * wa[k], wm[k] = pw * wb[k];
          pull(PG::G(j), ws, wm, gap * phi[j]);
          auto& g = out.g[PG::G(j)];
          for (int k = 0; k < 3; ++k) cn0[PG::G(j)][k] += pw * ba * nh[k];
          for (int a = 0; a < ns; ++a)
            for (int k = 0; k < 3; ++k) g[L::slave_n + 3 * a + k] += pw * ba * Ns[a] * qv[k];
        }
        // M_jl = sum phi_j W N_l (D_j = sum_l M_jl follows after the loops).
        for (int l = 0; l < nm; ++l) {
          double ws[3], wm[3];
          for (int k = 0; k < 3; ++k) ws[k] = Nm[l] * wsD[j][k], wm[k] = pw * wmN[l][k];
          pull(PG::M(j, l), ws, wm, Nm[l] * phi[j]);
        }
      }
      tri_any = true;
    }
    if (!tri_any) continue;
    any = true;
    // (c0, c1, ax, ay, bx, by, area2) -> the polygon's vertices A = P_i, B = P_i1 and c.
    for (int o = PG::G(0); o < R; ++o) {  // D rows: from the M rows at the end
      double* tc = ct[o];
      tc[2] += by * tc[6];
      tc[5] += ax * tc[6];
      tc[4] -= ay * tc[6];
      tc[3] -= bx * tc[6];
      cP[o][i][0] += tc[2];
      cP[o][i][1] += tc[3];
      cP[o][i1][0] += tc[4];
      cP[o][i1][1] += tc[5];
      cc[o][0] += tc[0] - tc[2] - tc[4];
      cc[o][1] += tc[1] - tc[3] - tc[5];
    }
  }
  if (!any) return false;
  // The centroid is the vertices' mean; then the Dual quantities' gradients.
  for (int o = PG::G(0); o < R; ++o) {
    auto& g = out.g[o];
    Eigen::Matrix<double, N, 1> gp = Eigen::Matrix<double, N, 1>::Zero();
    for (int i = 0; i < m; ++i) {
      const double p0 = cP[o][i][0] + cc[o][0] / m, p1 = cP[o][i][1] + cc[o][1] / m;
      gp.noalias() += p0 * seg.P[i][0].d + p1 * seg.P[i][1].d;
    }
    g.template head<nsx>() += gp.template head<nsx>();
    g.template segment<3 * nm>(L::master_x) += gp.template tail<3 * nm>();
    auto h = g.template head<nsx>();
    for (int k = 0; k < 3; ++k)
      h.noalias() +=
          cx0[o][k] * s.x0[k].d.template head<nsx>() + ce1[o][k] * s.e1[k].d.template head<nsx>() +
          ce2[o][k] * s.e2[k].d.template head<nsx>() + cn0[o][k] * s.n0[k].d.template head<nsx>();
  }
  for (int j = 0; j < ns; ++j)
    for (int k = 0; k < ns; ++k) {
      const auto dA = s.A[j][k].d.template head<nsx>();
      out.g[PG::G(j)].template head<nsx>().noalias() += S2[k] * dA;
      for (int l = 0; l < nm; ++l)
        out.g[PG::M(j, l)].template head<nsx>().noalias() += S3[k][l] * dA;
    }
  // The integrand of D_j is sum_l that of M_jl (the master shape functions sum to one).
  for (int j = 0; j < ns; ++j) {
    out.g[PG::D(j)] = out.g[PG::M(j, 0)];
    for (int l = 1; l < nm; ++l) out.g[PG::D(j)] += out.g[PG::M(j, l)];
  }
  return true;
}

}  // namespace fsci::contact
