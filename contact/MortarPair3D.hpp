#pragma once
// 3D mortar segmentation and integration of one slave/master element pair (Puso & Laursen 2004;
// Popp, Gitterle, Gee & Wall 2010): an auxiliary plane through the slave element's centre x0,
// normal to its unit normal n0 there; both elements' vertices projected onto it; the master
// polygon clipped against the slave polygon (PolygonClipping.hpp, exact predicates); the
// intersection split into triangles about its vertex centroid; on each triangle a Gauss rule
// whose points are projected back along n0 onto the slave (xi_s, distance alpha) and the master
// (xi_m, beta). There x_m - x_s = (beta - alpha) n0, the gap is g = (beta - alpha) n . n0 with n
// the normalized interpolated nodal normal, and D, M and the weighted gap accumulate
// (MortarPair.hpp). Slave and master are tri3 or quad4.
//
// Calling order: prepare_slave_3d() once per slave element, then integrate_pair_3d() for each
// master element near it.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/DualBasis.hpp"
#include "contact/MortarPair.hpp"
#include "contact/PolygonClipping.hpp"
#include "contact/SurfaceElement.hpp"
#include "core/fem/Quadrature.hpp"

namespace fsci::contact {

template <core::CellType TS, class S>
struct Slave3D {
  static constexpr int n = FaceInfo<TS>::nodes, nv = FaceInfo<TS>::vertices;
  std::array<Vec<S, 3>, n> x, nrm;
  std::array<std::array<S, n>, n> A;
  Vec<S, 3> x0, n0, e1, e2;            // auxiliary plane: point, normal, in-plane basis
  std::array<std::array<S, 2>, nv> p;  // projected vertices (counter-clockwise)
  double pv[nv][2];                    // their values
  double area = 0;                     // of the projected slave polygon
};

template <core::CellType TS, class S>
void prepare_slave_3d(const std::array<Vec<S, 3>, FaceInfo<TS>::nodes>& x,
                      const std::array<Vec<S, 3>, FaceInfo<TS>::nodes>& nrm, Slave3D<TS, S>& s) {
  constexpr int n = FaceInfo<TS>::nodes, nv = FaceInfo<TS>::vertices;
  s.x = x;
  s.nrm = nrm;
  dual_basis<TS>(x, s.A);
  const auto c = FaceInfo<TS>::center();
  double N[n], dN[2 * n];
  core::ShapeFunctions<TS>::values(c.data(), N);
  core::ShapeFunctions<TS>::gradients(c.data(), dN);
  s.x0 = interpolate<n, 3>(x, N);
  const Vec<S, 3> t1 = tangent<n, 2, 3>(x, dN, 0);
  s.n0 = normalized(cross(t1, tangent<n, 2, 3>(x, dN, 1)));
  s.e1 = normalized(t1 - scaled(s.n0, dot(t1, s.n0)));
  s.e2 = cross(s.n0, s.e1);
  for (int a = 0; a < nv; ++a) {
    const Vec<S, 3> d = x[a] - s.x0;
    s.p[a] = {dot(d, s.e1), dot(d, s.e2)};
    s.pv[a][0] = value(s.p[a][0]);
    s.pv[a][1] = value(s.p[a][1]);
  }
  s.area = polygon_area(s.pv, nv);
}

namespace detail {

// Projects the plane point y along n onto element T (positions X): x_T(xi) = y + alpha n.
// Newton on (xi, alpha) in double; then, for Dual scalars, one step with the Dual residual at
// the converged point (the implicit function theorem: exact first derivatives). For double
// scalars `Ji`, if given, receives the inverse of d(x_T(xi) - alpha n)/d(xi, alpha) there.
template <core::CellType T, class S>
bool project_along(const std::array<Vec<S, 3>, FaceInfo<T>::nodes>& X,
                   const std::array<Vec<double, 3>, FaceInfo<T>::nodes>& Xv, const Vec<S, 3>& y,
                   const Vec<S, 3>& n, S xi[2], S& alpha, Eigen::Matrix3d* Ji = nullptr) {
  constexpr int nn = FaceInfo<T>::nodes;
  const Vec<double, 3> yv = values_of(y), nv = values_of(n);
  const auto c = FaceInfo<T>::center();
  double z[3] = {c[0], c[1], 0.0};
  Eigen::Matrix3d J;
  double N[nn], dN[2 * nn];
  double scale = std::max({std::abs(yv[0]), std::abs(yv[1]), std::abs(yv[2])});
  for (const auto& p : Xv)
    scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  for (int it = 0;; ++it) {
    core::ShapeFunctions<T>::values(z, N);
    core::ShapeFunctions<T>::gradients(z, dN);
    const Vec<double, 3> xp = interpolate<nn, 3>(Xv, N);
    const Vec<double, 3> t1 = tangent<nn, 2, 3>(Xv, dN, 0), t2 = tangent<nn, 2, 3>(Xv, dN, 1);
    for (int i = 0; i < 3; ++i) J.col(0)[i] = t1[i], J.col(1)[i] = t2[i], J.col(2)[i] = -nv[i];
    const Eigen::Vector3d F(xp[0] - yv[0] - z[2] * nv[0], xp[1] - yv[1] - z[2] * nv[1],
                            xp[2] - yv[2] - z[2] * nv[2]);
    if (FaceInfo<T>::simplex && it == 1) break;  // affine: exact after one step
    const Eigen::Vector3d step = J.inverse() * F;
    if (!step.allFinite()) return false;
    for (int i = 0; i < 3; ++i) z[i] -= step[i];
    // Converged below 1e-12 or at the round-off floor of F (about eps * scale), which the
    // tangents' length turns into eps * scale / |t| in parameter space (see newton_1d, 2D).
    const double floor = 64.0 * std::numeric_limits<double>::epsilon() * scale /
                         std::sqrt(std::min(dot(t1, t1), dot(t2, t2)));
    if (step.head<2>().lpNorm<Eigen::Infinity>() < std::max(1e-12, floor)) {
      core::ShapeFunctions<T>::values(z, N);
      core::ShapeFunctions<T>::gradients(z, dN);
      const Vec<double, 3> s1 = tangent<nn, 2, 3>(Xv, dN, 0), s2 = tangent<nn, 2, 3>(Xv, dN, 1);
      for (int i = 0; i < 3; ++i) J.col(0)[i] = s1[i], J.col(1)[i] = s2[i];
      break;
    }
    if (it > 25 || std::abs(z[0]) > 1e3 || std::abs(z[1]) > 1e3) return false;
  }
  if constexpr (std::is_same_v<S, double>) {
    xi[0] = z[0];
    xi[1] = z[1];
    alpha = z[2];
    if (Ji) *Ji = J.inverse();
  } else {
    // Residual with Dual data at the converged (double) point; its value is ~0.
    const auto xp = interpolate<nn, 3>(X, N);
    Vec<S, 3> F;
    for (int i = 0; i < 3; ++i) F[i] = xp[i] - y[i] - z[2] * n[i];
    const Eigen::Matrix3d Ji = J.inverse();
    for (int r = 0; r < 3; ++r) {
      S v = Ji(r, 0) * F[0];
      v += Ji(r, 1) * F[1];
      v += Ji(r, 2) * F[2];
      if (r < 2)
        xi[r] = z[r] - v;
      else
        alpha = z[2] - v;
    }
  }
  return true;
}

}  // namespace detail

// The segmentation of one pair in the slave's auxiliary plane: the clip polygon P[0..m) and
// its vertex centroid c, in scalar S (the topology is decided on values).
template <class S>
struct Segment3D {
  int m = 0;
  std::array<std::array<S, 2>, max_clip_vertices> P;
  std::array<S, 2> c;
};

// Fills `seg`; false if the projections do not overlap or the elements face away from each
// other. xm_v: the master positions' values.
template <core::CellType TS, core::CellType TM, class S>
bool segment_pair_3d(const Slave3D<TS, S>& s, const std::array<Vec<S, 3>, FaceInfo<TM>::nodes>& xm,
                     const std::array<Vec<double, 3>, FaceInfo<TM>::nodes>& xm_v,
                     const MortarOptions& opt, Segment3D<S>& seg) {
  constexpr int nm = FaceInfo<TM>::nodes;
  constexpr int vs = FaceInfo<TS>::vertices, vm = FaceInfo<TM>::vertices;
  const Vec<double, 3> n0v = values_of(s.n0);
  {
    const auto c = FaceInfo<TM>::center();
    double dN[2 * nm];
    core::ShapeFunctions<TM>::gradients(c.data(), dN);
    const auto nmc = cross(tangent<nm, 2, 3>(xm_v, dN, 0), tangent<nm, 2, 3>(xm_v, dN, 1));
    if (dot(nmc, n0v) >= 0.0) return false;
  }
  // Master vertices in the plane, made counter-clockwise (the master faces the other way).
  std::array<std::array<S, 2>, vm> pm;
  double pmv[vm][2];
  for (int k = 0; k < vm; ++k) {
    const Vec<S, 3> d = xm[k] - s.x0;
    pm[k] = {dot(d, s.e1), dot(d, s.e2)};
  }
  {
    for (int k = 0; k < vm; ++k) pmv[k][0] = value(pm[k][0]), pmv[k][1] = value(pm[k][1]);
    if (polygon_area(pmv, vm) < 0) {
      std::reverse(pm.begin(), pm.end());
      for (int k = 0; k < vm; ++k) pmv[k][0] = value(pm[k][0]), pmv[k][1] = value(pm[k][1]);
    }
  }
  // Master vertices on slave vertices (to round-off) are put exactly there.
  const double eps = opt.clip_tolerance * std::sqrt(s.area);
  for (int k = 0; k < vm; ++k)
    for (int a = 0; a < vs; ++a)
      if (std::abs(pmv[k][0] - s.pv[a][0]) <= eps && std::abs(pmv[k][1] - s.pv[a][1]) <= eps) {
        pmv[k][0] = s.pv[a][0];
        pmv[k][1] = s.pv[a][1];
      }
  std::array<ClipVertex, max_clip_vertices> cv;
  double cxy[max_clip_vertices][2];
  const int m = clip_convex_polygons(s.pv, vs, pmv, vm, eps, 1e-12 * s.area, cv, cxy);
  seg.m = m;
  if (m == 0) return false;
  seg.c = {S(0.0), S(0.0)};
  for (int i = 0; i < m; ++i) {
    seg.P[i] = clip_vertex_position<S>(cv[i], s.p.data(), vs, pm.data(), vm);
    seg.c[0] += seg.P[i][0];
    seg.c[1] += seg.P[i][1];
  }
  seg.c[0] /= static_cast<double>(m);
  seg.c[1] /= static_cast<double>(m);
  return true;
}

// Adds the pair's integrals to `out`; false if the projections do not overlap or the elements
// face away from each other.
template <core::CellType TS, core::CellType TM, class S>
bool integrate_pair_3d(const Slave3D<TS, S>& s,
                       const std::array<Vec<S, 3>, FaceInfo<TM>::nodes>& xm,
                       const MortarOptions& opt,
                       PairIntegrals<FaceInfo<TS>::nodes, FaceInfo<TM>::nodes, S>& out) {
  constexpr int ns = FaceInfo<TS>::nodes, nm = FaceInfo<TM>::nodes;
  std::array<Vec<double, 3>, ns> xs_v;
  std::array<Vec<double, 3>, nm> xm_v;
  for (int a = 0; a < ns; ++a) xs_v[a] = values_of(s.x[a]);
  for (int l = 0; l < nm; ++l) xm_v[l] = values_of(xm[l]);
  Segment3D<S> seg;
  if (!segment_pair_3d<TS, TM>(s, xm, xm_v, opt, seg)) return false;
  const int m = seg.m;
  const auto& P = seg.P;
  const auto& c = seg.c;

  const core::QuadratureRule& rule = core::quadrature(core::Shape::triangle, opt.triangle_degree);
  bool any = false;
  for (int i = 0; i < m; ++i) {
    const std::array<S, 2>& A = P[i];
    const std::array<S, 2>& B = P[(i + 1) % m];
    const S ax = A[0] - c[0], ay = A[1] - c[1], bx = B[0] - c[0], by = B[1] - c[1];
    // Twice the signed area: a spike a degenerate clip leaves (a vertex doubling back along an
    // edge) gives triangles of opposite signs that cancel.
    const S area2 = ax * by - ay * bx;
    if (std::abs(value(area2)) <= 1e-14 * s.area) continue;
    for (int q = 0; q < rule.size(); ++q) {
      const double r = rule.point(q)[0], t = rule.point(q)[1];
      const S u = c[0] + r * ax + t * bx, v = c[1] + r * ay + t * by;
      Vec<S, 3> y;
      for (int k = 0; k < 3; ++k) y[k] = s.x0[k] + u * s.e1[k] + v * s.e2[k];
      S xi[2], alpha, eta[2], beta;
      if (!detail::project_along<TS>(s.x, xs_v, y, s.n0, xi, alpha)) continue;
      if (!detail::project_along<TM>(xm, xm_v, y, s.n0, eta, beta)) continue;
      const double xiv[2] = {value(xi[0]), value(xi[1])}, etav[2] = {value(eta[0]), value(eta[1])};
      if (!FaceInfo<TS>::inside(xiv, opt.projection_tolerance) ||
          !FaceInfo<TM>::inside(etav, opt.projection_tolerance))
        continue;
      S N[ns], Nm[nm];
      shape_at<TS>(xi, N);
      shape_at<TM>(eta, Nm);
      const Vec<S, 3> nh = normalized(interpolate<ns, 3>(s.nrm, N));
      const S gap = (beta - alpha) * dot(nh, s.n0);
      const S W = rule.weights[q] * area2;
      for (int j = 0; j < ns; ++j) {
        S phi = s.A[j][0] * N[0];
        for (int k = 1; k < ns; ++k) phi += s.A[j][k] * N[k];
        const S pw = phi * W;
        out.D[j] += pw;
        out.G[j] += pw * gap;
        for (int l = 0; l < nm; ++l) out.M[j][l] += pw * Nm[l];
      }
      any = true;
    }
  }
  return any;
}

}  // namespace fsci::contact
