#pragma once
// 2D mortar segmentation and integration of one slave/master element pair (Popp, Gee & Wall
// 2009): the master element's end nodes are projected onto the slave element along the slave's
// interpolated normal n(xi) = sum_k N_k(xi) n_k; their images bound the segment in the slave
// parameter space (clipped to [-1, 1]). At each Gauss point of the segment the slave point is
// projected onto the master element along the normalized n(xi); D, M and the weighted gap
// accumulate there (MortarPair.hpp). Slave and master are line2 or line3.
//
// Templates on the element types and the scalar (double: values only; Dual: values and exact
// derivatives). Calling order: prepare_slave_2d() once per slave element, then
// integrate_pair_2d() for each master element near it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "contact/DualBasis.hpp"
#include "contact/MortarPair.hpp"
#include "contact/SurfaceElement.hpp"
#include "core/fem/Quadrature.hpp"

namespace fsci::contact {

template <core::CellType TS, class S>
struct Slave2D {
  static constexpr int n = FaceInfo<TS>::nodes;
  std::array<Vec<S, 2>, n> x, nrm;    // positions and nodal normals
  std::array<std::array<S, n>, n> A;  // dual basis coefficients
  Vec<double, 2> center_normal;       // element normal at the centre (orientation test)
};

// Gauss-Legendre points on [-1, 1] (cached per count).
inline const std::pair<std::vector<double>, std::vector<double>>& gauss_line(int n) {
  static thread_local std::vector<std::pair<std::vector<double>, std::vector<double>>> cache(16);
  auto& r = cache.at(n);
  if (r.first.empty()) core::gauss_legendre(n, r.first, r.second);
  return r;
}

template <core::CellType TS, class S>
void prepare_slave_2d(const std::array<Vec<S, 2>, FaceInfo<TS>::nodes>& x,
                      const std::array<Vec<S, 2>, FaceInfo<TS>::nodes>& nrm, Slave2D<TS, S>& s) {
  constexpr int n = FaceInfo<TS>::nodes;
  s.x = x;
  s.nrm = nrm;
  dual_basis<TS>(x, s.A);
  const double xi0 = 0.0;
  double dN[n];
  core::ShapeFunctions<TS>::gradients(&xi0, dN);
  std::array<Vec<double, 2>, n> xv;
  for (int a = 0; a < n; ++a) xv[a] = values_of(x[a]);
  s.center_normal = area_normal<n, 1>(xv, dN);
}

namespace detail {

// Newton for f(xi) = 0 with f, f' from `eval(xi, f, df)`; false if it does not converge.
// `scale`: the largest coordinate magnitude involved. f carries a round-off of about
// eps * scale, so the last step can only shrink to about eps * scale / |f'| (1e-12 and more in
// parameter space for faces of 1e-4 at coordinates near 1): the loop stops there, or below
// 1e-12, where the next step would be at round-off anyway (quadratic convergence).
template <class F>
bool newton_1d(F&& eval, double& xi, double scale) {
  for (int it = 0; it < 20; ++it) {
    double f, df;
    eval(xi, f, df);
    if (!(std::abs(df) > 0)) return false;
    const double step = f / df;
    xi -= step;
    if (!(std::abs(xi) < 1e3)) return false;
    const double floor = 64.0 * std::numeric_limits<double>::epsilon() * scale / std::abs(df);
    if (std::abs(step) < std::max(1e-12, floor)) return true;
  }
  return false;
}

}  // namespace detail

// Adds the pair's integrals to `out`; false if the elements do not overlap (or face away from
// each other).
template <core::CellType TS, core::CellType TM, class S>
bool integrate_pair_2d(const Slave2D<TS, S>& s,
                       const std::array<Vec<S, 2>, FaceInfo<TM>::nodes>& xm,
                       const MortarOptions& opt,
                       PairIntegrals<FaceInfo<TS>::nodes, FaceInfo<TM>::nodes, S>& out) {
  constexpr int ns = FaceInfo<TS>::nodes, nm = FaceInfo<TM>::nodes;
  std::array<Vec<double, 2>, ns> xs_v, ns_v;
  std::array<Vec<double, 2>, nm> xm_v;
  for (int a = 0; a < ns; ++a) {
    xs_v[a] = values_of(s.x[a]);
    ns_v[a] = values_of(s.nrm[a]);
  }
  for (int l = 0; l < nm; ++l) xm_v[l] = values_of(xm[l]);
  double scale = 0.0;  // the coordinates' magnitude (the projections' round-off)
  for (const auto& p : xs_v) scale = std::max({scale, std::abs(p[0]), std::abs(p[1])});
  for (const auto& p : xm_v) scale = std::max({scale, std::abs(p[0]), std::abs(p[1])});
  {
    const double eta0 = 0.0;
    double dN[nm];
    core::ShapeFunctions<TM>::gradients(&eta0, dN);
    if (dot(s.center_normal, area_normal<nm, 1>(xm_v, dN)) >= 0.0) return false;
  }
  // Master end node y onto the slave along n(xi): f = (x(xi) - y) x n(xi).
  auto slave_f = [&](const auto& X, const auto& Nrm, const auto& y, double xi, auto& f,
                     double* df) {
    double N[ns], dN[ns];
    core::ShapeFunctions<TS>::values(&xi, N);
    core::ShapeFunctions<TS>::gradients(&xi, dN);
    const auto xp = interpolate<ns, 2>(X, N);
    const auto nv = interpolate<ns, 2>(Nrm, N);
    f = cross2(Vec<std::decay_t<decltype(xp[0])>, 2>{xp[0] - y[0], xp[1] - y[1]}, nv);
    if (df) {
      const auto t = tangent<ns, 1, 2>(xs_v, dN, 0);
      const auto dn = tangent<ns, 1, 2>(ns_v, dN, 0);
      const Vec<double, 2> xv = values_of(xp), nvv = values_of(nv);
      *df = cross2(t, nvv) + cross2(Vec<double, 2>{xv[0] - value(y[0]), xv[1] - value(y[1])}, dn);
    }
  };
  S bound[2];
  for (int e = 0; e < 2; ++e) {
    double xi = 0.0;
    const bool ok = detail::newton_1d(
        [&](double z, double& f, double& df) { slave_f(xs_v, ns_v, xm_v[e], z, f, &df); }, xi,
        scale);
    if (!ok) return false;
    double f, df;
    slave_f(xs_v, ns_v, xm_v[e], xi, f, &df);
    S fs;
    slave_f(s.x, s.nrm, xm[e], xi, fs, nullptr);
    bound[e] = xi - fs / df;  // implicit derivative: dxi = -df/dp / f'
  }
  if (value(bound[0]) > value(bound[1])) std::swap(bound[0], bound[1]);
  const S a = value(bound[0]) > -1.0 ? bound[0] : S(-1.0);
  const S b = value(bound[1]) < 1.0 ? bound[1] : S(1.0);
  if (value(b) - value(a) <= 1e-12) return false;

  const auto& gl = gauss_line(opt.segment_gauss_points);
  bool any = false;
  for (size_t q = 0; q < gl.first.size(); ++q) {
    const S xi = 0.5 * (a + b) + (0.5 * gl.first[q]) * (b - a);
    S N[ns], dN[ns];
    shape_at<TS>(&xi, N);
    shape_gradients_at<TS>(&xi, dN);
    const Vec<S, 2> xp = interpolate<ns, 2>(s.x, N);
    const Vec<S, 2> t = tangent<ns, 1, 2>(s.x, dN, 0);
    using std::sqrt;
    const S J = sqrt(dot(t, t));
    const Vec<S, 2> nh = normalized(interpolate<ns, 2>(s.nrm, N));
    // Slave point onto the master along nh: f(eta) = (x_m(eta) - xp) x nh.
    const Vec<double, 2> xpv = values_of(xp), nhv = values_of(nh);
    double eta = 0.0;
    const bool ok = detail::newton_1d(
        [&](double z, double& f, double& df) {
          double Nm[nm], dNm[nm];
          core::ShapeFunctions<TM>::values(&z, Nm);
          core::ShapeFunctions<TM>::gradients(&z, dNm);
          const auto ym = interpolate<nm, 2>(xm_v, Nm);
          f = cross2(ym - xpv, nhv);
          df = cross2(tangent<nm, 1, 2>(xm_v, dNm, 0), nhv);
        },
        eta, scale);
    if (!ok || !FaceInfo<TM>::inside(&eta, opt.projection_tolerance)) continue;
    S eta_s;
    {
      double Nm[nm], dNm[nm];
      core::ShapeFunctions<TM>::values(&eta, Nm);
      core::ShapeFunctions<TM>::gradients(&eta, dNm);
      const double df = cross2(tangent<nm, 1, 2>(xm_v, dNm, 0), nhv);
      const auto ym = interpolate<nm, 2>(xm, Nm);
      const S f = cross2(Vec<S, 2>{ym[0] - xp[0], ym[1] - xp[1]}, nh);
      eta_s = eta - f / df;
    }
    S Nm[nm];
    shape_at<TM>(&eta_s, Nm);
    const Vec<S, 2> ym = interpolate<nm, 2>(xm, Nm);
    const S gap = dot(nh, ym - xp);
    const S W = (0.5 * gl.second[q]) * (b - a) * J;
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
  return any;
}

}  // namespace fsci::contact
